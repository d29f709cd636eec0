/**
 * Answers computed in float (a language whose program says `precision: 'single'`: C# as in
 * Unity, every float operation rounded with Math.fround) against the double-precision reference.
 *
 * A float carries 24 bits: one rounding is off by at most 2^-24 ≈ 6e-8 of the value, and the
 * worksheet's formulas (a difference, a perpendicular, a normalisation, a projection, 2P + vi)
 * take a handful of roundings, so a right float answer lies within about 1e-6 of the double one
 * on the checks' numbers (at most 20 or so). The judge's own tolerance (1e-6 relative, hints.ts)
 * is made for equivalent double formulas; a float answer within SINGLE_TOL of the reference is
 * taken as the reference itself before it is judged. No mistake a check names comes anywhere
 * near: the smallest is a wrong sign or a missing factor, at least 1e-2 of the answer.
 */
import type { Vec2 } from '../physics';
import type { Returned } from './shape';

/** Relative to max(1, the vector's length): 1e-5, about 170 float roundings of 1. */
export const SINGLE_TOL = 1e-5;

function closeVec(got: Vec2, expected: Vec2): boolean {
  const scale = Math.max(1, Math.hypot(expected.x, expected.y), Math.hypot(got.x, got.y));
  return (
    Math.abs(got.x - expected.x) <= SINGLE_TOL * scale &&
    Math.abs(got.y - expected.y) <= SINGLE_TOL * scale
  );
}

const isVec = (v: Returned): v is Vec2 => typeof v === 'object' && 'x' in v;

/**
 * `got` as the judge should read it from a float program: the reference where it is the
 * reference up to float round-off (a vector, or a ball's position and velocity each), else
 * unchanged (so a wrong answer keeps its own numbers for its hint). Booleans are never changed.
 */
export function forgiveRounding(got: Returned, expected: Returned): Returned {
  if (typeof got === 'boolean' || typeof expected === 'boolean') return got;
  if (isVec(got) && isVec(expected)) return closeVec(got, expected) ? expected : got;
  if (!isVec(got) && !isVec(expected)) {
    const same =
      closeVec(got.position, expected.position) && closeVec(got.velocity, expected.velocity);
    return same ? expected : got;
  }
  return got;
}
