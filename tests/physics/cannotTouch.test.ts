/**
 * cannotTouch (src/physics/circleContact.ts): the event loop's cheap reject before
 * circlesContact. It may skip a pair only when circlesContact would find no contact, or the
 * solver would lose a collision (and the pool hash would move): checked on random pairs at every
 * scale, on grazes built to touch exactly at t = 1, and on the cases it must skip.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cannotTouch, circlesContact, newCircleContact } from '../../src/physics/circleContact';

const io = newCircleContact();

/** Both functions on one pair, with f, u and R formed as the event loop forms them. */
function both(a: number[], b: number[]) {
  const [ax, ay, ra, max, may] = a as [number, number, number, number, number];
  const [bx, by, rb, mbx, mby] = b as [number, number, number, number, number];
  const skip = cannotTouch(ax - bx, ay - by, max - mbx, may - mby, ra + rb);
  Object.assign(io, { ax, ay, ra, max, may, bx, by, rb, mbx, mby });
  const t = circlesContact(io) ? io.t : -1;
  return { skip, t };
}

describe('cannotTouch', () => {
  it('never skips a pair circlesContact finds touching, from 1e-140 to 1e70', () => {
    // (Past about 1e77, |u|²·R² in circlesContact's discriminant overflows and it reports t = 0
    // for pairs that never meet; the bound this replaced skipped those as well.)
    const coord = fc.double({ min: -10, max: 10, noNaN: true });
    const pair = fc.record({
      scale: fc.constantFrom(1e-140, 1e-9, 1, 1e6, 1e70),
      a: fc.tuple(coord, coord, fc.double({ min: 0, max: 3, noNaN: true }), coord, coord),
      b: fc.tuple(coord, coord, fc.double({ min: 0, max: 3, noNaN: true }), coord, coord),
    });
    fc.assert(
      fc.property(pair, ({ scale, a, b }) => {
        const { skip, t } = both(
          a.map((x) => x * scale),
          b.map((x) => x * scale),
        );
        return !(skip && t >= 0);
      }),
      { numRuns: 20000, seed: 12 },
    );
  });

  it('keeps grazes that touch just before the end of the motion', () => {
    // a at (−d, y) moving by (d − √(R² − y²), 0)·(1 + δ) reaches b (at rest, R = 2) just before
    // t = 1. Head-on (y = 0) with δ of a few ulp, |f| = R + |u| up to round-off: the reject's
    // own bound, met with equality; off-centre, a graze.
    for (const d of [2.5, 3, 10, 1e5]) {
      for (const [y, delta] of [
        [0, 4e-16],
        [0, 1e-12],
        [0.5, 1e-9],
        [1.999999, 1e-9],
      ] as const) {
        const u = (d - Math.sqrt(4 - y * y)) * (1 + delta);
        const { skip, t } = both([-d, y, 1, u, 0], [0, 0, 1, 0, 0]);
        expect(t).toBeGreaterThanOrEqual(0);
        expect(skip).toBe(false);
      }
    }
  });

  it('skips pairs moving apart and pairs too far apart to meet', () => {
    expect(cannotTouch(5, 0, 1, 0, 2)).toBe(true); // apart, moving apart
    expect(cannotTouch(5, 0, 0, 3, 2)).toBe(true); // sideways: f·u = 0
    expect(cannotTouch(5, 0, -2.9, 0, 2)).toBe(true); // closes 2.9 of a 3 gap
    expect(cannotTouch(5, 0, -3, 0, 2)).toBe(false); // closes all of it
    expect(cannotTouch(1, 0, 1, 0, 2)).toBe(false); // overlapping: circlesContact decides
    expect(cannotTouch(Number.NaN, 0, -1, 0, 2)).toBe(false); // never skips on NaN
  });
});
