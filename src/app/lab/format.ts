/**
 * How the lab page names, formats and colours things: numbers, time steps, each method's colour
 * and point shape, and each failure's colour, letter and plain-language name. DOM-free.
 */
import type { PointStyle } from 'chart.js';
import type { MethodName } from '../../lab/methods';
import type { RowFailure } from '../../lab/run';

/**
 * Colours and point shapes per method: shape and colour both differ, for colour-blind readers.
 * `rotation` (degrees) turns a shape: Rapier's ▶, Box2D's ◈ (planck's ▣, turned: the same
 * engine's family).
 */
export const METHOD_STYLE: Record<
  MethodName,
  { color: string; point: PointStyle; rotation?: number }
> = {
  discrete: { color: '#ef476f', point: 'circle' },
  pushout: { color: '#f78c6b', point: 'rect' },
  'substep-2': { color: '#d0bfff', point: 'triangle' },
  'substep-4': { color: '#b197fc', point: 'triangle' },
  'substep-8': { color: '#9775fa', point: 'triangle' },
  'substep-16': { color: '#7950f2', point: 'triangle' },
  swept: { color: '#06d6a0', point: 'star' },
  auto: { color: '#4cc9f0', point: 'rectRot' },
  'matter-js': { color: '#f1f3f5', point: 'cross' },
  'matter-js-substep': { color: '#adb5bd', point: 'crossRot' },
  planck: { color: '#ff922b', point: 'rectRounded' },
  'planck-bullet': { color: '#ffc078', point: 'rectRounded' },
  rapier: { color: '#339af0', point: 'triangle', rotation: 90 },
  'rapier-ccd': { color: '#a5d8ff', point: 'triangle', rotation: 90 },
  box2d: { color: '#f76707', point: 'rectRounded', rotation: 45 },
  'box2d-bullet': { color: '#ffd8a8', point: 'rectRounded', rotation: 45 },
};

/** The student's method's series name on the chart, its legend and its tables. */
export const YOUR_CODE = 'your code';

/** A series on the cost-against-error chart: one of the lab's methods, or the student's. */
export type Series = MethodName | typeof YOUR_CODE;

/**
 * Every series' style. "Your code" takes a colour no method uses and the one shape turned
 * upside down (▼, `rotation` in degrees), so a student finds their points at a glance.
 */
export const SERIES_STYLE: Record<Series, { color: string; point: PointStyle; rotation?: number }> =
  { ...METHOD_STYLE, [YOUR_CODE]: { color: '#ff5cd6', point: 'triangle', rotation: 180 } };

export type FailureKind = RowFailure;

/** Okabe–Ito colours (safe for colour-blind readers) plus a letter, so no cell relies on colour. */
export const FAILURE_STYLE: Record<
  FailureKind,
  { color: string; mark: string; label: string; plain: string }
> = {
  tunnel: {
    color: '#D55E00',
    mark: 'T',
    label: 'tunnel (crossed a wall)',
    plain: 'went through a wall',
  },
  escape: {
    color: '#E69F00',
    mark: 'O',
    label: 'escape (left the table)',
    plain: 'left the table',
  },
  sticking: {
    color: '#CC79A7',
    mark: 'S',
    label: 'sticking (same wall again)',
    plain: 'stuck to a wall',
  },
  energy: {
    color: '#F0E442',
    mark: 'E',
    label: 'energy error (> 1e-6)',
    plain: 'gained or lost energy',
  },
  capped: {
    color: '#56B4E9',
    mark: 'C',
    label: 'capped (a step hit the bounce cap)',
    plain: 'ran out of bounces within a step',
  },
  fine: { color: '#009E73', mark: '✓', label: 'fine', plain: 'no failure' },
  error: {
    color: '#6c757d',
    mark: '!',
    label: 'method threw',
    plain: 'the method stopped with an error',
  },
};

/** Three significant figures; exponents for very large or small numbers. */
export function fmt(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-2 ? x.toExponential(1) : String(Number(x.toPrecision(3)));
}

/** A time step as "1/60 s" when it is one over a whole number, else in seconds. */
export function dtLabel(dt: number): string {
  const inv = 1 / dt;
  return Math.abs(inv - Math.round(inv)) < 1e-9 ? `1/${Math.round(inv)} s` : `${fmt(dt)} s`;
}

/** A duration in words: "8 s", "about 1 min", "about 12 min", "about 2 h". */
export function durationLabel(seconds: number): string {
  if (!Number.isFinite(seconds) || seconds < 0) return 'unknown';
  if (seconds < 1) return 'under a second';
  if (seconds < 55) return `${Math.round(seconds)} s`;
  const min = seconds / 60;
  if (min < 90) return `about ${Math.max(1, Math.round(min))} min`;
  return `about ${Math.round(min / 6) / 10} h`;
}

/**
 * A cost in nanoseconds of computer time as a student reads a duration: "25 µs", "1.5 ms",
 * "3 s". Three significant figures, the largest unit that keeps the number at 1 or more.
 */
export function timeLabel(ns: number): string {
  if (!Number.isFinite(ns) || ns < 0) return String(ns);
  const units: ReadonlyArray<readonly [number, string]> = [
    [1e9, 's'],
    [1e6, 'ms'],
    [1e3, 'µs'],
    [1, 'ns'],
  ];
  for (const [scale, unit] of units) {
    if (ns >= scale) return `${Number((ns / scale).toPrecision(3))} ${unit}`;
  }
  return ns === 0 ? '0 ns' : `${Number(ns.toPrecision(3))} ns`;
}

const SUPERSCRIPT: Record<string, string> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/** 10 to the power `k` as a student writes it: 1000, 1, 0.01, 10⁻⁶. */
export function powerText(k: number): string {
  if (k >= 0 && k <= 4) return String(10 ** k);
  if (k < 0 && k >= -3) return (10 ** k).toFixed(-k);
  return `10${String(k)
    .split('')
    .map((c) => SUPERSCRIPT[c] ?? c)
    .join('')}`;
}
