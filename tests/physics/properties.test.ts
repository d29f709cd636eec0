/**
 * Property tests (fast-check, fixed seed printed on failure — see tests/matchers.ts).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type Method,
  type Segment,
  type Vec2,
  METHODS,
  advanceBall,
  distanceToSegment,
  dot,
  length,
  reflect,
  sub,
  sweepCircleSegment,
  sweepCircles,
  vec2,
  wallNormal,
  wallVector,
} from '../../src/physics';
import { checkProperty } from '../matchers';

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const point = fc.tuple(coord, coord).map(([x, y]) => vec2(x, y));
const nonZero = point.filter((p) => length(p) > 1e-3);
const radius = fc.double({ min: 0.01, max: 5, noNaN: true });
const speed = fc.double({ min: 1e-6, max: 1e6, noNaN: true });
const unitDir = fc
  .double({ min: 0, max: 2 * Math.PI, noNaN: true })
  .map((a) => vec2(Math.cos(a), Math.sin(a)));
const segmentArb = fc.tuple(point, point).map(([a, b]): Segment => ({ a, b }));
const dtArb = fc.double({ min: 1e-4, max: 0.5, noNaN: true });

describe('vector properties', () => {
  it('a reflection keeps speed', () => {
    checkProperty(
      fc.property(point, nonZero, (v, n) => {
        expect(length(reflect(v, n))).toBeCloseTo(length(v), 6);
      }),
    );
  });

  it('reflecting twice gives the original velocity back', () => {
    checkProperty(
      fc.property(point, nonZero, (v, n) => {
        const back = reflect(reflect(v, n), n);
        expect(length(sub(back, v))).toBeLessThan(1e-9 * (1 + length(v)));
      }),
    );
  });

  it('wall normals are unit and perpendicular to the wall', () => {
    checkProperty(
      fc.property(
        segmentArb.filter((s) => length(wallVector(s)) > 1e-6),
        (s) => {
          const n = wallNormal(s);
          expect(length(n)).toBeCloseTo(1, 12);
          expect(Math.abs(dot(n, wallVector(s))) / length(wallVector(s))).toBeLessThan(1e-9);
        },
      ),
    );
  });
});

describe('sweep properties', () => {
  it('a hit is a real touch: unit normal, point on the wall, distance = radius, nothing earlier', () => {
    checkProperty(
      fc.property(point, radius, point, segmentArb, (c, r, m, s) => {
        const hit = sweepCircleSegment({ center: c, radius: r }, m, s);
        const at = (t: number): Vec2 => vec2(c.x + m.x * t, c.y + m.y * t);
        const startsTouching = distanceToSegment(c, s) <= r;
        if (hit === null) {
          if (startsTouching) return;
          // no sampled moment along the path overlaps by more than the sampling spacing
          const step = length(m) / 256;
          for (let i = 0; i <= 256; i++) {
            expect(distanceToSegment(at(i / 256), s)).toBeGreaterThan(r - step - 1e-9);
          }
          return;
        }
        expect(hit.t).toBeGreaterThanOrEqual(0);
        expect(hit.t).toBeLessThanOrEqual(1);
        expect(length(hit.normal)).toBeCloseTo(1, 9);
        expect(distanceToSegment(hit.point, s)).toBeLessThan(
          1e-9 * (1 + length(s.a) + length(s.b)),
        );
        expect(dot(m, hit.normal)).toBeLessThan(0); // approaching
        if (!startsTouching) {
          const tol = 1e-7 * (1 + length(m) + r + length(c));
          expect(Math.abs(distanceToSegment(at(hit.t), s) - r)).toBeLessThan(tol);
          for (let i = 0; i < 64; i++) {
            expect(distanceToSegment(at((hit.t * i) / 64), s)).toBeGreaterThan(r - tol);
          }
        }
      }),
      1000,
    );
  });

  it('sweepCircles is symmetric: same t, opposite normal', () => {
    checkProperty(
      fc.property(point, radius, point, point, radius, point, (ca, ra, ma, cb, rb, mb) => {
        const ab = sweepCircles({ center: ca, radius: ra }, ma, { center: cb, radius: rb }, mb);
        const ba = sweepCircles({ center: cb, radius: rb }, mb, { center: ca, radius: ra }, ma);
        expect(ab === null).toBe(ba === null);
        if (ab && ba) {
          expect(ab.t).toBeCloseTo(ba.t, 9);
          expect(ab.normal.x).toBeCloseTo(-ba.normal.x, 6);
          expect(ab.normal.y).toBeCloseTo(-ba.normal.y, 6);
        }
      }),
    );
  });
});

describe('advanceBall properties', () => {
  it('swept never tunnels a wall, at any speed from 1e-6 to 1e6', () => {
    // A long wall through the origin; the ball starts clear of it on the normal side.
    checkProperty(
      fc.property(
        unitDir,
        radius,
        fc.double({ min: 0, max: 50, noNaN: true }),
        unitDir,
        speed,
        dtArb,
        (along, r, gap, dir, s, dt) => {
          const wall: Segment = {
            a: vec2(-1e7 * along.x, -1e7 * along.y),
            b: vec2(1e7 * along.x, 1e7 * along.y),
          };
          const n = wallNormal(wall);
          const start = vec2(n.x * (r + gap + 1e-6), n.y * (r + gap + 1e-6));
          const ball = { position: start, velocity: vec2(dir.x * s, dir.y * s), radius: r };
          const after = advanceBall(ball, [wall], dt, { method: 'swept' }).ball;
          const side = dot(after.position, n);
          expect(side).toBeGreaterThan(r - 1e-9 * (1 + s * dt));
        },
      ),
    );
  });

  it('swept never ends a step overlapping a wall it approached (random wall sets)', () => {
    checkProperty(
      fc.property(
        fc.array(segmentArb, { minLength: 1, maxLength: 8 }),
        point,
        radius,
        unitDir,
        speed,
        dtArb,
        (walls, p, r, dir, s, dt) => {
          fc.pre(walls.every((w) => distanceToSegment(p, w) > r * 1.001));
          const ball = { position: p, velocity: vec2(dir.x * s, dir.y * s), radius: r };
          const after = advanceBall(ball, walls, dt, { method: 'swept', maxBounces: 64 }).ball;
          const tol = 1e-8 * (1 + s * dt + length(p));
          for (const w of walls)
            expect(distanceToSegment(after.position, w)).toBeGreaterThan(r - tol);
          expect(Number.isFinite(after.position.x) && Number.isFinite(after.velocity.y)).toBe(true);
        },
      ),
      1000,
    );
  });

  it('a ball in a closed box stays inside under swept for 200 steps at any speed', () => {
    const box: Segment[] = [
      { a: vec2(-10, -5), b: vec2(10, -5) },
      { a: vec2(10, -5), b: vec2(10, 5) },
      { a: vec2(10, 5), b: vec2(-10, 5) },
      { a: vec2(-10, 5), b: vec2(-10, -5) },
    ];
    checkProperty(
      fc.property(
        unitDir,
        speed,
        dtArb,
        fc.double({ min: 0.05, max: 2, noNaN: true }),
        (dir, s, dt, r) => {
          let ball = { position: vec2(0, 0), velocity: vec2(dir.x * s, dir.y * s), radius: r };
          for (let i = 0; i < 200; i++) {
            ball = advanceBall(ball, box, dt, { method: 'swept', maxBounces: 1000 }).ball;
            expect(Math.abs(ball.position.x)).toBeLessThan(10 - r + 1e-6);
            expect(Math.abs(ball.position.y)).toBeLessThan(5 - r + 1e-6);
          }
          expect(length(ball.velocity)).toBeCloseTo(s, 3);
        },
      ),
      100,
    );
  }, 30_000); // a property over 200 steps per case: slow on a loaded shared machine

  it('restitution ≤ 1 never adds energy, with every method', () => {
    checkProperty(
      fc.property(
        fc.array(segmentArb, { minLength: 1, maxLength: 6 }),
        point,
        radius,
        point,
        dtArb,
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.constantFrom<Method>(...METHODS),
        (walls, p, r, v, dt, e, method) => {
          const ball = { position: p, velocity: v, radius: r };
          const after = advanceBall(ball, walls, dt, { method, restitution: e, substeps: 3 }).ball;
          expect(length(after.velocity)).toBeLessThanOrEqual(length(v) * (1 + 1e-12) + 1e-12);
        },
      ),
      1000,
    );
  });
});
