/**
 * Smooth joints (issue 13 item 2): where walls share an end point, its cap counts only where it
 * is exposed (src/physics/joints.ts). The bug: a ball sliding at exactly r above the joint of two
 * collinear segments got a cap hit with normal (−1.1e-8, 1), so vy became 8.4e-7 (exact: no hit).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Segment,
  METHODS,
  advanceBall,
  advanceBalls,
  chain,
  createBallWorld,
  createWallIndex,
} from '../../src/physics';
import { SEED, checkProperty } from '../matchers';

const ball = (x: number, y: number, vx: number, vy: number, radius = 1): Ball => ({
  position: { x, y },
  velocity: { x: vx, y: vy },
  radius,
});

/** A floor from x = −L to L at y = 0, cut into `pieces` collinear segments sharing end points. */
function floor(pieces: number, L = 10): Segment[] {
  const xs = Array.from({ length: pieces + 1 }, (_, k) => -L + (2 * L * k) / pieces);
  return chain(xs.map((x) => ({ x, y: 0 })));
}

describe('collinear joints never deflect', () => {
  it("the issue's case: ball (−0.6, 1), v (37, 0), dt 0.05 over (−10,0)–(0,0)–(10,0): vy is exactly 0", () => {
    const walls: Segment[] = [
      { a: { x: -10, y: 0 }, b: { x: 0, y: 0 } },
      { a: { x: 0, y: 0 }, b: { x: 10, y: 0 } },
    ];
    const r = advanceBall(ball(-0.6, 1, 37, 0), createWallIndex(walls), 0.05, {
      method: 'swept',
    });
    expect(r.ball.velocity.y).toBe(0);
    expect(r.hits).toHaveLength(0);
    expect(r.ball.position.x).toBeCloseTo(-0.6 + 37 * 0.05, 12);
    const many = advanceBalls([ball(-0.6, 1, 37, 0)], walls, 0.05, { method: 'swept' });
    expect(many.balls[0]!.velocity.y).toBe(0);
    expect(many.hits).toHaveLength(0);
  });

  const heights = [-1e-6, -1e-9, -1e-12, 0, 1e-12, 1e-9, 1e-6];
  for (const pieces of [2, 3, 10, 100, 1000]) {
    it(`a floor of ${pieces} pieces, sliding at r − 1e-6 … r + 1e-6: swept and advanceBalls keep vy = 0`, () => {
      const index = createWallIndex(floor(pieces));
      for (const dh of heights) {
        let b = ball(-9.5, 1 + dh, 37, 0);
        for (let step = 0; step < 10; step++) {
          const r = advanceBall(b, index, 0.05, { method: 'swept' });
          expect(r.hits).toHaveLength(0);
          b = r.ball;
        }
        expect(b.velocity.y).toBe(0);
        expect(b.position.y).toBe(1 + dh);
        const many = advanceBalls([ball(-9.5, 1 + dh, 37, 0)], index, 0.5, { method: 'swept' });
        expect(many.balls[0]!.velocity.y).toBe(0);
      }
    });
  }

  it('every method over a 100-piece floor at r − 1e-6 and r: no joint deflects the ball', () => {
    const index = createWallIndex(floor(100));
    for (const method of METHODS) {
      for (const dh of [-1e-6, 0]) {
        let b = ball(-9.5, 1 + dh, 37, 0);
        for (let step = 0; step < 10; step++) b = advanceBall(b, index, 0.05, { method }).ball;
        expect(b.velocity.y).toBe(0);
      }
    }
  });
});

describe('corners', () => {
  it('a convex corner still bounces off its cap, exactly as a lone corner does', () => {
    // Walls meet at (0, 0) turning away from the ball's side: the cap is exposed.
    const walls: Segment[] = [
      { a: { x: -10, y: 0 }, b: { x: 0, y: 0 } },
      { a: { x: 0, y: 0 }, b: { x: 0, y: -10 } },
    ];
    const start = ball(3, 3, -1, -1);
    const joined = advanceBall(start, createWallIndex(walls), 10, { method: 'swept' });
    const plain = advanceBall(start, walls, 10, { method: 'swept' });
    expect(joined).toEqual(plain);
    expect(joined.hits).toHaveLength(1);
    // The cap normal is the diagonal (1, 1)/√2, so v = (−1, −1) comes straight back.
    expect(joined.hits[0]!.normal).toBeVec(Math.SQRT1_2, Math.SQRT1_2, 1e-12);
    expect(joined.ball.velocity).toBeVec(1, 1, 1e-12);
  });

  it('a concave joint: sliding along the floor into a wall, only the wall face is hit', () => {
    const walls = chain([
      { x: -10, y: 0 },
      { x: 0, y: 0 },
      { x: 0, y: 10 },
    ]);
    const r = advanceBall(ball(-5, 1, 10, 0), createWallIndex(walls), 1, { method: 'swept' });
    expect(r.hits).toHaveLength(1);
    expect(r.hits[0]!.normal).toEqual({ x: -1, y: 0 });
    expect(r.ball.velocity).toEqual({ x: -10, y: 0 });
    expect(r.ball.position.y).toBe(1);
  });

  it('a ball dropped into a concave corner bounces off the two faces, never the cap', () => {
    const walls = chain([
      { x: -10, y: 0 },
      { x: 0, y: 0 },
      { x: 0, y: 10 },
    ]);
    const r = advanceBall(ball(-3, 3, 1, -1), createWallIndex(walls), 10, { method: 'swept' });
    for (const h of r.hits) {
      const axis =
        (h.normal.x === -1 && h.normal.y === 0) || (h.normal.x === 0 && h.normal.y === 1);
      expect(axis).toBe(true);
    }
  });
});

describe('chain', () => {
  it('open: n − 1 segments sharing ends; closed: n, the last back to the first', () => {
    const pts = [
      { x: 0, y: 0 },
      { x: 1, y: 0 },
      { x: 1, y: 1 },
    ];
    const open = chain(pts);
    expect(open).toEqual([
      { a: pts[0], b: pts[1] },
      { a: pts[1], b: pts[2] },
    ]);
    const closed = chain(pts, { closed: true });
    expect(closed).toHaveLength(3);
    expect(closed[2]).toEqual({ a: pts[2], b: pts[0] });
    const index = createWallIndex(closed);
    expect(index.jointsA[0]).toEqual([pts[2]]);
    expect(index.jointsB[0]).toEqual([pts[2]]);
  });
});

describe(`chain() as a plain array slides as smoothly as its index (fast-check seed ${SEED})`, () => {
  it('any angle, 2 … 40 pieces, any start within 1e-6 r of contact: |v_n| / |v| < 1e-12 at every step', () => {
    checkProperty(
      fc.property(
        fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
        fc.integer({ min: 2, max: 40 }),
        fc.double({ min: 0.05, max: 3, noNaN: true }),
        fc.double({ min: -1e-6, max: 1e-6, noNaN: true }),
        fc.double({ min: 0.5, max: 50, noNaN: true }),
        (theta, pieces, r, delta, speed) => {
          const L = 10;
          const c = Math.cos(theta);
          const s = Math.sin(theta);
          const walls = chain(
            Array.from({ length: pieces + 1 }, (_, k) => {
              const t = -L + (2 * L * k) / pieces;
              return { x: t * c, y: t * s };
            }),
          );
          const n = { x: -s, y: c };
          const h = r * (1 + delta);
          const start: Ball = {
            position: { x: -(L - r - 0.5) * c + h * n.x, y: -(L - r - 0.5) * s + h * n.y },
            velocity: { x: speed * c, y: speed * s },
            radius: r,
          };
          const dt = (2 * L - 2 * r - 2) / speed / 10; // ten steps stay on the floor
          const gain = (b: Ball) =>
            Math.abs(b.velocity.x * n.x + b.velocity.y * n.y) /
            Math.hypot(b.velocity.x, b.velocity.y);
          const worlds = [createBallWorld([start], walls)];
          let one = start;
          let withMover = start;
          let many = start;
          for (let k = 0; k < 10; k++) {
            one = advanceBall(one, walls, dt, { method: 'swept' }).ball;
            withMover = advanceBall(withMover, walls, dt, {
              method: 'swept',
              movers: [
                {
                  box: { min: { x: 1e9, y: 1e9 }, max: { x: 1e9, y: 1e9 } },
                  velocity: { x: 0, y: 0 },
                },
              ],
            }).ball;
            many = advanceBalls([many], walls, dt, { method: 'swept' }).balls[0]!;
            for (const w of worlds) w.step(dt);
            for (const b of [one, withMover, many, worlds[0]!.balls()[0]!]) {
              expect(gain(b), `step ${k}`).toBeLessThan(1e-12);
            }
          }
        },
      ),
      300,
    );
  });
});
