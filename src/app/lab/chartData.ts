/**
 * The cost-against-error chart's data, without Chart.js (so the page can show every result
 * before, or without, the chart module): the points per series (each lab method, and "your
 * code": the student's functions measured in the code worker, src/app/lab/yourCode.ts), the
 * Pareto front, log-axis bounds and labels, each point's description, and the points as an HTML
 * table. DOM-light: only drawPointsTable touches the page.
 */
import type { Row } from '../../lab/run';
import type { YourCodeRow } from '../../student/protocol';
import {
  dtLabel,
  FAILURE_STYLE,
  fmt,
  powerText,
  type Series,
  timeLabel,
  YOUR_CODE,
} from './format';

/**
 * What a point needs of a measured case: a lab row, or a "your code" row (yourCodePointRow);
 * `href` is the pool.html link that opens the case (a click on the point follows it).
 */
export type PointRow = Readonly<
  Pick<Row, 'speed' | 'dt' | 'nsPerSimSecond' | 'positionError' | 'failure' | 'outcome'> & {
    method: Series;
    href?: string;
  }
>;

/** A "your code" measurement as a chart row: the same fields, under the series YOUR_CODE. */
export function yourCodePointRow(r: YourCodeRow): PointRow {
  return {
    method: YOUR_CODE,
    speed: r.speed,
    dt: r.dt,
    nsPerSimSecond: r.nsPerSimSecond,
    positionError: r.positionError,
    failure: r.failure,
  };
}

/** Errors of 0 cannot sit on a log axis: they are drawn at this floor. */
export const ERROR_FLOOR = 1e-16;

export type ChartPoint = { x: number; y: number; row: PointRow };

/** The power of ten `value` is, or null when it is not one (a log axis's minor tick). */
function decade(value: number | string): number | null {
  const l = Math.log10(Number(value));
  return Math.abs(l - Math.round(l)) < 1e-9 ? Math.round(l) : null;
}

/** Log-axis labels at powers of ten only, as 1e-12 … 1e6; other ticks stay unlabelled. */
export function powerOfTen(value: number | string): string {
  const k = decade(value);
  return k === null ? '' : `1e${k}`;
}

/** The cost axis's labels, in units a student knows: 1 µs, 10 µs, …, 1 s (powers of ten only). */
export function costTick(value: number | string): string {
  return decade(value) === null ? '' : timeLabel(Number(value));
}

/** The error axis's labels: 10⁻⁶, 0.001, 1 (radii), and "exact" at the floor of exact cases. */
export function errorTick(value: number | string): string {
  const k = decade(value);
  if (k === null) return '';
  return Number(value) <= ERROR_FLOOR ? 'exact' : powerText(k);
}

/**
 * Log-axis bounds that hold every value with at least half a decade to spare on each side, at
 * powers of ten (so the end ticks are labelled).
 */
export function logBounds(values: readonly number[]): { min: number; max: number } | null {
  const v = values.filter((x) => x > 0 && Number.isFinite(x));
  if (v.length === 0) return null;
  const lo = Math.log10(Math.min(...v));
  const hi = Math.log10(Math.max(...v));
  return { min: 10 ** Math.floor(lo - 0.5), max: 10 ** Math.ceil(hi + 0.5) };
}

/** The cases no other case beats on both cost and error, sorted by error. */
export function paretoFront<T extends { x: number; y: number }>(points: readonly T[]): T[] {
  const sorted = points.slice().sort((a, b) => a.x - b.x || a.y - b.y);
  const front: T[] = [];
  let best = Infinity;
  for (const p of sorted) {
    if (p.y < best) {
      front.push(p);
      best = p.y;
    }
  }
  return front;
}

/** The case's failure as the chart marks it (a hollow point when it is not `fine`). */
export function failureOf(row: PointRow): NonNullable<Row['outcome']> {
  return row.outcome ?? row.failure;
}

/** The lines a point's tooltip shows (also the points table's cells). */
export function describePoint(row: PointRow): { title: string; lines: string[] } {
  const f = FAILURE_STYLE[failureOf(row)];
  return {
    title: row.method,
    lines: [
      `speed ${fmt(row.speed)} r/s`,
      `step ${dtLabel(row.dt)} (${fmt(row.speed * row.dt)} radii per step)`,
      `failure: ${failureOf(row) === 'fine' ? 'none' : f.plain}`,
      `computer time: ${timeLabel(row.nsPerSimSecond)} per second of play`,
      `off by up to ${fmt(row.positionError)} radii`,
    ],
  };
}

/** The drawable points of `rows` per series: a positive cost and a finite error (0 → the floor). */
export function chartPoints(rows: readonly PointRow[]): Map<Series, ChartPoint[]> {
  const out = new Map<Series, ChartPoint[]>();
  for (const r of rows) {
    if (!(r.nsPerSimSecond > 0) || !Number.isFinite(r.positionError)) continue;
    let pts = out.get(r.method);
    if (!pts) out.set(r.method, (pts = []));
    pts.push({ x: Math.max(ERROR_FLOOR, r.positionError), y: r.nsPerSimSecond, row: r });
  }
  return out;
}

/** Fills `table` with one row per point, cheapest first. */
export function drawPointsTable(
  table: HTMLTableSectionElement,
  points: readonly ChartPoint[],
): void {
  table.replaceChildren();
  for (const p of points.slice().sort((a, b) => a.y - b.y)) {
    const r = p.row;
    const tr = table.insertRow();
    for (const text of [
      r.method,
      `${fmt(r.speed)} r/s`,
      dtLabel(r.dt),
      fmt(r.speed * r.dt),
      failureOf(r) === 'fine' ? 'none' : FAILURE_STYLE[failureOf(r)].plain,
      timeLabel(r.nsPerSimSecond),
      fmt(r.positionError),
    ]) {
      tr.insertCell().textContent = text;
    }
    const open = tr.insertCell();
    if (r.href) {
      const a = open.appendChild(document.createElement('a'));
      a.href = r.href;
      a.textContent = 'open';
      a.setAttribute('aria-label', `Open ${r.method} at ${fmt(r.speed)} r/s, ${dtLabel(r.dt)}`);
    }
  }
}
