/**
 * The shared pieces of the hints: the tolerance, how numbers are printed, and the comparisons
 * every vector hint starts from. Tolerance: 1e-6 relative (an equivalent formula may round
 * differently; a real mistake is far larger).
 */
import { type Vec2, dot, length } from '../physics';

export const TOL = 1e-6;

export function near(a: number, b: number, scale = 1): boolean {
  return Math.abs(a - b) <= TOL * Math.max(1, Math.abs(scale));
}

/** a ≈ b, component-wise, relative to the larger length. */
export function sameVec(a: Vec2, b: Vec2): boolean {
  const s = Math.max(length(a), length(b));
  return near(a.x, b.x, s) && near(a.y, b.y, s);
}

/** Numbers as the hints print them: three decimals, large and tiny ones as they are. */
export function fmt(x: number): string {
  if (Object.is(x, -0) || x === 0) return '0';
  if (!Number.isFinite(x)) return String(x);
  if (Math.abs(x) >= 1e6 || Math.abs(x) < 1e-3) return x.toPrecision(4);
  const r = Math.round(x * 1000) / 1000;
  return String(r === 0 ? 0 : r);
}

export function fmtVec(v: Vec2): string {
  return `(${fmt(v.x)}, ${fmt(v.y)})`;
}

export const neg = (v: Vec2): Vec2 => ({ x: -v.x, y: -v.y });
export const swap = (v: Vec2): Vec2 => ({ x: v.y, y: v.x });
export const plus = (a: Vec2, b: Vec2): Vec2 => ({ x: a.x + b.x, y: a.y + b.y });
export const times = (v: Vec2, k: number): Vec2 => ({ x: v.x * k, y: v.y * k });

/** Same direction, different length: the ratio |got| / |expected|, else null. */
export function parallelRatio(got: Vec2, expected: Vec2): number | null {
  const lg = length(got);
  const le = length(expected);
  if (lg === 0 || le === 0) return null;
  const cos = dot(got, expected) / (lg * le);
  return cos > 1 - 1e-9 ? lg / le : null;
}

/** The hints every vector answer shares, tried in order; null when none fits. */
export function commonVectorHint(got: Vec2, expected: Vec2, unit: boolean): string | null {
  if (length(expected) > 0 && sameVec(got, neg(expected))) {
    return `Sign: your vector ${fmtVec(got)} points the opposite way to ${fmtVec(expected)}.`;
  }
  if (expected.x !== expected.y && sameVec(got, swap(expected))) {
    return `x and y swapped: you returned ${fmtVec(got)}, the answer is ${fmtVec(expected)}.`;
  }
  const ratio = parallelRatio(got, expected);
  if (ratio !== null) {
    if (unit) {
      return `Not normalised: right direction, but |n| = ${fmt(length(got))}; a normal has length 1 (use .normalized).`;
    }
    return `Right direction, wrong length: ${fmt(ratio)} × the answer ${fmtVec(expected)}.`;
  }
  const lg = length(got);
  if (
    lg > 0 &&
    length(expected) > 0 &&
    Math.abs(dot(got, expected)) <= 1e-9 * lg * length(expected)
  ) {
    return `Wrong axis: your vector ${fmtVec(got)} is at 90° to the answer ${fmtVec(expected)}.`;
  }
  return null;
}

export function differs(got: Vec2, expected: Vec2): string {
  const s = Math.max(length(got), length(expected));
  const part = near(got.x, expected.x, s)
    ? ' (x is right, y is not)'
    : near(got.y, expected.y, s)
      ? ' (y is right, x is not)'
      : '';
  return `Expected ${fmtVec(expected)}, got ${fmtVec(got)}${part}.`;
}
