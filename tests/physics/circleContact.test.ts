/**
 * circlesContact (src/physics/circleContact.ts) normalises its contact normal with
 * √(sx² + sy²) after scaling by the larger component, where sweepCircles' unitOrNull used
 * Math.hypot: the same bits is what keeps the pool determinism hash, and is checked here on
 * random vectors at every scale, subnormal to huge.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { circlesContact, newCircleContact } from '../../src/physics/circleContact';
import { unitOrNull } from '../../src/physics/vec2';

describe('circlesContact normal', () => {
  it('scaled by its larger component, √(sx² + sy²) is Math.hypot(sx, sy) to the bit', () => {
    const v = fc.double({ noNaN: true, noDefaultInfinity: true });
    fc.assert(
      fc.property(v, v, (x, y) => {
        const m = Math.max(Math.abs(x), Math.abs(y));
        if (m === 0) return true;
        const sx = x / m;
        const sy = y / m;
        return Object.is(Math.sqrt(sx * sx + sy * sy), Math.hypot(sx, sy));
      }),
      { numRuns: 50000, seed: 7 },
    );
  });

  it('gives the normal unitOrNull gives, for a head-on and an oblique hit', () => {
    const io = newCircleContact();
    for (const [ay, bx] of [
      [0, 5],
      [0.7, 5],
      [1.3, 3e-7],
    ] as const) {
      Object.assign(io, { ax: -3, ay, ra: 1, max: 8, may: 0, bx, by: 0, rb: 1, mbx: 0, mby: 0 });
      expect(circlesContact(io)).toBe(true);
      const ux = -3 - bx + io.t * 8; // f + t·m, as circlesContact forms it
      const uy = ay;
      const n = unitOrNull(ux, uy)!;
      expect(io.nx).toBe(n.x);
      expect(io.ny).toBe(n.y);
    }
  });
});
