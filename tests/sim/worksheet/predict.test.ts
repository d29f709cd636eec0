/**
 * Predict, then reveal (issue 14, item 4): the checker accepts the worksheet's answer typed to
 * two decimals and rejects each usual mistake with the hint that names it. The expected numbers
 * are worked by hand here, not taken from the code under test.
 */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { checkPrediction, expectedPrediction } from '../../../src/sim/worksheet';

// The worksheet's wall: a = bottom (3, −3), b = top (5, 3); the guide's shot vi = (6, −1).
const wall = { a: { x: 3, y: -3 }, b: { x: 5, y: 3 } };
const vi = { x: 6, y: -1 };
// By hand: wallVec = (2, 6); perp = (−6, 2); |perp| = √40, so n = (−0.9487, 0.3162).
// −vi = (−6, 1); −vi·perp = 36 + 2 = 38, so P = (38 / 40)·(−6, 2) = (−5.7, 1.9).
// vf = vi + 2P = (6 − 11.4, −1 + 3.8) = (−5.4, 2.8); |vf| = √(29.16 + 7.84) = √37 = |vi|.
const right = { n: { x: -0.95, y: 0.32 }, P: { x: -5.7, y: 1.9 }, vf: { x: -5.4, y: 2.8 } };

describe('checkPrediction', () => {
  it('expects the hand-worked n, P and vf', () => {
    const e = expectedPrediction(vi, wall);
    expect(e.n.x).toBeCloseTo(-6 / Math.sqrt(40), 12);
    expect(e.n.y).toBeCloseTo(2 / Math.sqrt(40), 12);
    expect(e.P.x).toBeCloseTo(-5.7, 12);
    expect(e.P.y).toBeCloseTo(1.9, 12);
    expect(e.vf.x).toBeCloseTo(-5.4, 12);
    expect(e.vf.y).toBeCloseTo(2.8, 12);
  });

  it('accepts the right answer typed to two decimals', () => {
    const v = checkPrediction(vi, wall, right);
    expect(v.ok).toBe(true);
    expect([v.n.hint, v.P.hint, v.vf.hint]).toEqual([null, null, null]);
  });

  it('rejects n that is not unit length (perp itself) with its hint', () => {
    const v = checkPrediction(vi, wall, { ...right, n: { x: -6, y: 2 } });
    expect(v.ok).toBe(false);
    expect(v.n.ok).toBe(false);
    expect(v.n.hint).toMatch(/n is not unit length/);
    expect(v.P.ok && v.vf.ok).toBe(true);
  });

  it('rejects P projected from +vi with its hint', () => {
    const v = checkPrediction(vi, wall, { ...right, P: { x: 5.7, y: -1.9 } });
    expect(v.ok).toBe(false);
    expect(v.P.hint).toMatch(/P points along \+vi: you projected vi, not −vi/);
  });

  it('rejects vf = vi + P with its hint', () => {
    // vi + P = (6 − 5.7, −1 + 1.9) = (0.3, 0.9)
    const v = checkPrediction(vi, wall, { ...right, vf: { x: 0.3, y: 0.9 } });
    expect(v.ok).toBe(false);
    expect(v.vf.hint).toMatch(/vf = vi \+ P: you added P once/);
  });

  it('rejects a flipped n with its hint', () => {
    const v = checkPrediction(vi, wall, { ...right, n: { x: 0.95, y: -0.32 } });
    expect(v.ok).toBe(false);
    expect(v.n.hint).toMatch(/Sign of n flipped/);
  });

  it('rejects a value just outside the tolerance, and a box that is not a number', () => {
    expect(checkPrediction(vi, wall, { ...right, n: { x: -0.9, y: 0.32 } }).n.ok).toBe(false);
    const v = checkPrediction(vi, wall, { ...right, vf: { x: NaN, y: 2.8 } });
    expect(v.vf.ok).toBe(false);
    expect(v.vf.hint).toMatch(/Type two numbers/);
  });

  it('accepts its own answer and keeps the speed, for any wall and velocity', () => {
    const coord = fc.double({ min: -50, max: 50, noNaN: true });
    fc.assert(
      fc.property(coord, coord, coord, coord, coord, coord, (ax, ay, bx, by, vx, vy) => {
        fc.pre(Math.hypot(bx - ax, by - ay) > 0.5 && Math.hypot(vx, vy) > 0.1);
        const w = { a: { x: ax, y: ay }, b: { x: bx, y: by } };
        const v0 = { x: vx, y: vy };
        const e = expectedPrediction(v0, w);
        expect(Math.hypot(e.vf.x, e.vf.y)).toBeCloseTo(Math.hypot(vx, vy), 9);
        expect(Math.hypot(e.n.x, e.n.y)).toBeCloseTo(1, 12);
        expect(checkPrediction(v0, w, e).ok).toBe(true);
      }),
    );
  });
});
