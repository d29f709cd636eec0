/**
 * The side-by-side cost ratios and the issue's targets, computed from one run's rows (so every
 * ratio compares cases measured in the same run, on the same machine). Shared by the bench and
 * the lab page.
 */
import { LAB_MAX_BOUNCES_VALUE } from './plans';
import type { MethodName } from './methods';
import type { Row } from './run';
import type { SceneId } from './scenes';

export type Ratio = Readonly<{
  scene: SceneId;
  a: MethodName;
  b: MethodName;
  /** Geometric mean of cost(a) / cost(b) over the (speed, dt) cells both ran. */
  mean: number;
  /** The largest cell ratio. */
  worst: number;
  cells: number;
}>;

export type Target = Readonly<{ name: string; holds: boolean; detail: string }>;

export type Summary = Readonly<{ ratios: Ratio[]; targets: Target[] }>;

/** Cases whose sensitivity is above this are chaotic: round-off alone grows past 1e-6 of the path. */
export const CHAOTIC_SENSITIVITY = 1e6;

const PAIRS: readonly [MethodName, MethodName][] = [
  ['swept', 'discrete'],
  ['auto', 'discrete'],
  ['swept', 'substep-8'],
  ['swept', 'matter-js-substep'],
  ['swept', 'planck-bullet'],
  ['matter-js', 'discrete'],
  ['planck', 'discrete'],
];

function cellKey(r: Row): string {
  return `${r.scene}|${r.speed}|${r.dt}`;
}

/** cost(a) / cost(b) per cell of `scene` where both have a finite cost. */
export function cellRatios(
  rows: readonly Row[],
  scene: SceneId,
  a: MethodName,
  b: MethodName,
): number[] {
  const bs = new Map<string, Row>();
  for (const r of rows) if (r.scene === scene && r.method === b) bs.set(cellKey(r), r);
  const out: number[] = [];
  for (const r of rows) {
    if (r.scene !== scene || r.method !== a) continue;
    const other = bs.get(cellKey(r));
    if (!other) continue;
    const q = r.nsPerSimSecond / other.nsPerSimSecond;
    if (Number.isFinite(q) && q > 0) out.push(q);
  }
  return out;
}

function geomean(xs: readonly number[]): number {
  return Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
}

function ratio(rows: readonly Row[], scene: SceneId, a: MethodName, b: MethodName): Ratio | null {
  const qs = cellRatios(rows, scene, a, b);
  if (qs.length === 0) return null;
  return { scene, a, b, mean: geomean(qs), worst: Math.max(...qs), cells: qs.length };
}

function fmt(x: number): string {
  return Number.isFinite(x)
    ? Math.abs(x) >= 100 || Math.abs(x) < 0.01
      ? x.toExponential(1)
      : x.toFixed(2)
    : String(x);
}

export function summarise(rows: readonly Row[]): Summary {
  const scenes = [...new Set(rows.map((r) => r.scene))];
  const ratios: Ratio[] = [];
  for (const scene of scenes) {
    for (const [a, b] of PAIRS) {
      const q = ratio(rows, scene, a, b);
      if (q) ratios.push(q);
    }
  }
  const find = (scene: SceneId, a: MethodName, b: MethodName) =>
    ratios.find((q) => q.scene === scene && q.a === a && q.b === b);
  const targets: Target[] = [];
  const exact = rows.filter((r) => r.method === 'swept' || r.method === 'auto');
  if (exact.length > 0) {
    const bad = exact.filter((r) => r.tunnels > 0 || r.escapes > 0 || r.failure === 'error');
    targets.push({
      name: 'swept and auto: zero tunnels and escapes',
      holds: bad.length === 0,
      detail: `${exact.length - bad.length}/${exact.length} cases clean`,
    });
    const posBad = exact.filter((r) => !(r.positionError <= 1e-6 * r.pathLength));
    const chaotic = posBad.filter((r) => r.sensitivity > CHAOTIC_SENSITIVITY);
    const capped = posBad.filter(
      (r) =>
        !(r.sensitivity > CHAOTIC_SENSITIVITY) && r.maxContactsPerStep >= LAB_MAX_BOUNCES_VALUE,
    );
    const other = posBad.filter((r) => !chaotic.includes(r) && !capped.includes(r));
    targets.push({
      name: 'swept and auto: position error ≤ 1e-6 of path length',
      holds: posBad.length === 0,
      detail:
        `${exact.length - posBad.length}/${exact.length} cases within; of the ${posBad.length} misses, ` +
        `${chaotic.length} are chaotic (a 1e-12 r nudge of the exact solution grows by more than ` +
        `${CHAOTIC_SENSITIVITY.toExponential(0)}×), ${capped.length} have ${LAB_MAX_BOUNCES_VALUE} or more ` +
        `exact bounces in one step (the bounce cap binds), ${other.length} other` +
        (other.length > 0
          ? ` (${other
              .slice(0, 4)
              .map((r) => `${r.method} ${r.scene} ${r.speed} r/s dt ${r.dt.toPrecision(3)}`)
              .join('; ')})`
          : ''),
    });
    const energyBad = exact.filter((r) => !(r.energyDrift <= 1e-9 * Math.max(1, r.bounces)));
    targets.push({
      name: 'swept and auto: energy drift ≤ 1e-9 per bounce',
      holds: energyBad.length === 0,
      detail: `${exact.length - energyBad.length}/${exact.length} cases within; worst drift ${fmt(Math.max(...exact.map((r) => r.energyDrift)))}`,
    });
    const stickBad = exact.filter((r) => r.sticks > 0);
    targets.push({
      name: 'swept and auto: zero sticking',
      holds: stickBad.length === 0,
      detail: `${exact.length - stickBad.length}/${exact.length} cases without a stick`,
    });
  }
  for (const [scene, limit] of [
    ['pong', 2],
    ['pool-break', 3],
  ] as const) {
    const q = find(scene, 'swept', 'discrete');
    if (q) {
      targets.push({
        name: `swept costs ≤ ${limit}× discrete on ${scene}`,
        holds: q.mean <= limit,
        detail: `swept/discrete = ${fmt(q.mean)}× (geometric mean of ${q.cells} cells; worst ${fmt(q.worst)}×)`,
      });
    }
  }
  const vs8 = ratios.filter((q) => q.a === 'swept' && q.b === 'substep-8');
  if (vs8.length > 0) {
    const worse = vs8.filter((q) => !(q.mean < 1));
    targets.push({
      name: 'swept cheaper than substep-8 everywhere',
      holds: worse.length === 0,
      detail: vs8.map((q) => `${q.scene} ${fmt(q.mean)}×`).join(', '),
    });
  }
  for (const scene of ['bounce-house', 'paper-wall'] as const) {
    for (const engine of ['matter-js-substep', 'planck-bullet'] as const) {
      const q = find(scene, 'swept', engine);
      if (!q) continue;
      // Errors compared cell by cell: in how many cells is swept's error the lower one.
      const theirs = new Map<string, number>();
      for (const r of rows) {
        if (r.scene === scene && r.method === engine) theirs.set(cellKey(r), r.positionError);
      }
      let lower = 0;
      let cells = 0;
      for (const r of rows) {
        if (r.scene !== scene || r.method !== 'swept') continue;
        const other = theirs.get(cellKey(r));
        if (other === undefined) continue;
        cells++;
        if (r.positionError <= other) lower++;
      }
      targets.push({
        name: `swept faster than ${engine} on ${scene}, at lower error`,
        holds: q.mean < 1 && lower === cells,
        detail: `swept/${engine} = ${fmt(q.mean)}× (worst cell ${fmt(q.worst)}×); swept's position error is no higher in ${lower}/${cells} cells`,
      });
    }
  }
  return { ratios, targets };
}
