/**
 * advanceBallsFlat: advanceBalls' step with the balls returned as numbers. It must be the same
 * step to the bit for every method (the pool table's states, its determinism hashes and its
 * saved links all go through it), its arrays exactly 2n long whatever n came before, and the
 * scene it shares between calls must never carry one call's options into the next.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Segment,
  METHODS,
  advanceBalls,
  advanceBallsFlat,
  createWallIndex,
} from '../../src/physics';

const box: Segment[] = [
  { a: { x: -4, y: -3 }, b: { x: 4, y: -3 } },
  { a: { x: 4, y: -3 }, b: { x: 4, y: 3 } },
  { a: { x: 4, y: 3 }, b: { x: -4, y: 3 } },
  { a: { x: -4, y: 3 }, b: { x: -4, y: -3 } },
];
const index = createWallIndex(box);
/** A mouth across the right side: a centre leaving the box there is captured. */
const sensors: Segment[] = [{ a: { x: 3.5, y: -3 }, b: { x: 3.5, y: 3 } }];

const coord = (m: number) => fc.double({ min: -m, max: m, noNaN: true, noDefaultInfinity: true });
const ballArb = fc.record({
  position: fc.record({ x: coord(3), y: coord(2.5) }),
  velocity: fc.record({ x: coord(40), y: coord(40) }),
  radius: fc.double({ min: 0, max: 0.6, noNaN: true }),
});

/** advanceBalls' balls as the flat layout, every double as its bits (−0 kept). */
function flatOf(balls: readonly Ball[]): { p: number[]; v: number[] } {
  return {
    p: balls.flatMap((b) => [b.position.x, b.position.y]),
    v: balls.flatMap((b) => [b.velocity.x, b.velocity.y]),
  };
}

describe('advanceBallsFlat', () => {
  it('is advanceBalls to the bit, for every method, with the same hits and captures', () => {
    fc.assert(
      fc.property(
        fc.array(ballArb, { minLength: 1, maxLength: 9 }),
        fc.constantFrom(...METHODS),
        fc.double({ min: 0, max: 0.2, noNaN: true }),
        (balls, method, dt) => {
          const options = { method, sensors, restitution: 0.9, ballRestitution: 0.8 };
          const objects = advanceBalls(balls, index, dt, options);
          const flat = advanceBallsFlat(balls, index, dt, options);
          const want = flatOf(objects.balls);
          expect(Array.from(flat.positions)).toEqual(want.p);
          expect(Array.from(flat.velocities)).toEqual(want.v);
          expect(flat.hits).toEqual(objects.hits);
          expect(flat.captured).toEqual(objects.captured);
          expect([flat.capped, flat.timeLeft]).toEqual([objects.capped, objects.timeLeft]);
        },
      ),
      { numRuns: 300, seed: 22 },
    );
  });

  it('returns exactly 2n numbers, also after a call with more balls', () => {
    const one: Ball = { position: { x: 0, y: 0 }, velocity: { x: 1, y: 0 }, radius: 0.1 };
    const five = [-2, -1, 0, 1, 2].map((x) => ({ ...one, position: { x, y: 0 } }));
    expect(advanceBallsFlat(five, index, 0.1, { method: 'swept' }).positions).toHaveLength(10);
    const r = advanceBallsFlat([one], index, 0.1, { method: 'swept' });
    expect(Array.from(r.positions)).toEqual([0.1, 0]);
    expect(Array.from(r.velocities)).toEqual([1, 0]);
  });

  it('a call with other restitutions on the same walls and sensors uses them', () => {
    // The scene of the last call is reused while walls, sensors and restitutions match: a
    // change of any of them must not be served the old scene.
    const toWall: Ball[] = [{ position: { x: 3, y: 0 }, velocity: { x: 0, y: -10 }, radius: 0.5 }];
    const speedAfter = (restitution: number) =>
      advanceBallsFlat(toWall, index, 0.5, { method: 'swept', sensors, restitution })
        .velocities[1]!;
    expect(speedAfter(1)).toBeCloseTo(10, 12);
    expect(speedAfter(0.5)).toBeCloseTo(5, 12);
    expect(speedAfter(1)).toBeCloseTo(10, 12);
  });
});
