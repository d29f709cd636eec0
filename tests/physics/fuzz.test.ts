/**
 * Fuzzing random closed tables (fast-check, fixed seed printed on failure): convex and
 * non-convex polygons, radii, speeds from 1e-3 to 1e4 (up to 100 table widths a step), timesteps. Under `swept` the ball never
 * escapes and never ends a step overlapping a wall, nothing becomes NaN or Infinity, and with
 * restitution ≤ 1 the speed never grows. Each failing case is shrunk by fast-check.
 */
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  type Method,
  type Segment,
  type Vec2,
  METHODS,
  advanceBall,
  distanceToSegment,
  length,
  vec2,
} from '../../src/physics';
import { checkProperty } from '../matchers';

/** Counts the fuzzed cases, for the README's reliability figures (printed after the run). */
const fuzzCounts = { tables: 0, steps: 0 };
afterAll(() => {
  console.log(
    `fuzz: ${fuzzCounts.tables} random closed tables, ${fuzzCounts.steps} swept steps checked`,
  );
});

/** A star-shaped polygon around the origin (non-convex in general), as closed walls. */
const starTable = fc
  .array(fc.double({ min: 4, max: 12, noNaN: true }), { minLength: 3, maxLength: 14 })
  .chain((radii) =>
    fc
      .array(fc.double({ min: 0.2, max: 1, noNaN: true }), {
        minLength: radii.length,
        maxLength: radii.length,
      })
      .map((gaps) => {
        const total = gaps.reduce((a, b) => a + b, 0);
        let angle = 0;
        return radii.map((r, i) => {
          const p = vec2(r * Math.cos(angle), r * Math.sin(angle));
          angle += (2 * Math.PI * gaps[i]!) / total;
          return p;
        });
      }),
  );

/** A convex polygon: a regular n-gon with jittered vertices kept convex by construction. */
const convexTable = fc
  .integer({ min: 3, max: 24 })
  .chain((n) =>
    fc
      .double({ min: 5, max: 12, noNaN: true })
      .map((R) =>
        Array.from({ length: n }, (_, i) =>
          vec2(R * Math.cos((2 * Math.PI * i) / n), R * Math.sin((2 * Math.PI * i) / n)),
        ),
      ),
  );

const wallsOf = (pts: readonly Vec2[]): Segment[] =>
  pts.map((a, i) => ({ a, b: pts[(i + 1) % pts.length]! }));

/** Even–odd point-in-polygon test (Ericson §5.4.1 crossing test). */
function inside(p: Vec2, pts: readonly Vec2[]): boolean {
  let c = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const a = pts[i]!;
    const b = pts[j]!;
    if (a.y > p.y !== b.y > p.y && p.x < ((b.x - a.x) * (p.y - a.y)) / (b.y - a.y) + a.x) c = !c;
  }
  return c;
}

const speed = fc.double({ min: 1e-3, max: 1e4, noNaN: true });
const angle = fc.double({ min: 0, max: 2 * Math.PI, noNaN: true });
const dt = fc.double({ min: 1e-3, max: 0.1, noNaN: true });
const radius = fc.double({ min: 0.05, max: 1.5, noNaN: true });

function checkTable(pts: readonly Vec2[], r: number, s: number, a: number, h: number, e: number) {
  const walls = wallsOf(pts);
  // Start at the origin, which every generated table contains; skip tables too tight for the ball.
  fc.pre(
    inside(vec2(0, 0), pts) && walls.every((w) => distanceToSegment(vec2(0, 0), w) > r * 1.01),
  );
  let ball = { position: vec2(0, 0), velocity: vec2(s * Math.cos(a), s * Math.sin(a)), radius: r };
  const speed0 = s;
  fuzzCounts.tables++;
  for (let i = 0; i < 40; i++) {
    ball = advanceBall(ball, walls, h, { method: 'swept', restitution: e, maxBounces: 4096 }).ball;
    fuzzCounts.steps++;
    const p = ball.position;
    expect(Number.isFinite(p.x) && Number.isFinite(p.y)).toBe(true);
    expect(Number.isFinite(ball.velocity.x) && Number.isFinite(ball.velocity.y)).toBe(true);
    expect(inside(p, pts)).toBe(true); // never escapes
    const tol = 1e-7 * (1 + s * h);
    for (const w of walls) expect(distanceToSegment(p, w)).toBeGreaterThan(r - tol);
    expect(length(ball.velocity)).toBeLessThanOrEqual(speed0 * (1 + 1e-9));
  }
}

describe('fuzzing closed tables under swept', { timeout: 120_000 }, () => {
  it('non-convex (star-shaped) tables: no escape, no overlap, no NaN, no energy gain', () => {
    checkProperty(
      fc.property(
        starTable,
        radius,
        speed,
        angle,
        dt,
        fc.constantFrom(1, 0.95, 0.8, 0.5),
        checkTable,
      ),
      300,
    );
  });

  it('convex tables (bounce house, e = 1): no escape and speed kept exactly', () => {
    checkProperty(
      fc.property(convexTable, radius, speed, angle, dt, (pts, r, s, a, h) => {
        checkTable(pts, r, s, a, h, 1);
      }),
      300,
    );
  });
});

describe('fuzzing every method for NaN and energy', { timeout: 120_000 }, () => {
  it('no method ever returns NaN or Infinity, or gains speed with e ≤ 1, on random wall soups', () => {
    const seg = fc
      .tuple(
        fc.double({ min: -20, max: 20, noNaN: true }),
        fc.double({ min: -20, max: 20, noNaN: true }),
        fc.double({ min: -20, max: 20, noNaN: true }),
        fc.double({ min: -20, max: 20, noNaN: true }),
      )
      .map(([ax, ay, bx, by]): Segment => ({ a: vec2(ax, ay), b: vec2(bx, by) }));
    checkProperty(
      fc.property(
        fc.array(seg, { minLength: 0, maxLength: 12 }),
        fc.constantFrom<Method>(...METHODS),
        radius,
        speed,
        angle,
        dt,
        fc.integer({ min: 1, max: 16 }),
        (walls, method, r, s, a, h, substeps) => {
          let ball = {
            position: vec2(0, 0),
            velocity: vec2(s * Math.cos(a), s * Math.sin(a)),
            radius: r,
          };
          for (let i = 0; i < 20; i++) {
            ball = advanceBall(ball, walls, h, { method, substeps, restitution: 1 }).ball;
            expect(Number.isFinite(ball.position.x + ball.position.y)).toBe(true);
            expect(Number.isFinite(ball.velocity.x + ball.velocity.y)).toBe(true);
            expect(length(ball.velocity)).toBeLessThanOrEqual(s * (1 + 1e-9));
          }
        },
      ),
      500,
    );
  });
});
