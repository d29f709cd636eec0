/**
 * The sweeps against exact answers. The exact answer is computed from the very same doubles in
 * 50-digit decimal arithmetic by src/lab/truth/toi.ts, which shares no code with src/physics
 * (its own tests check it against closed forms). Each double is taken at its exact binary value
 * (truth/decimal.ts `exactly`), so the reference decides a graze the way real numbers would.
 *
 * The rule, as issue 13 states it: where a graze's exact depth exceeds 4 ulp of the coordinates
 * and travel involved (4ε·S, S the largest magnitude among centre, motion, wall ends and radius),
 * the sweep must agree with the exact answer on hit or miss, and on t to 1e-12 relative.
 * Shallower grazes are decided by round-off either way and are only checked for sanity.
 */
import { describe, expect, it } from 'vitest';
import Decimal from 'decimal.js';
import { sweepCircleAabb, sweepCircleSegment, sweepCircles, vec2 } from '../../src/physics';
import type { Aabb, Circle, Segment, Vec2 } from '../../src/physics';
import { decimalAt, exactly, exactVec, exactWall } from '../../src/lab/truth/decimal';
import { discEntry, wallEntry } from '../../src/lab/truth/toi';
import { mulberry32 } from '../../src/sim/random';
import '../matchers';

const D = decimalAt(50);
const ONE = new D(1);
const EPS = Number.EPSILON;

/** The exact first touch of circle c moving by m with segment s, as a double t, or null. */
function exactSegment(c: Circle, m: Vec2, s: Segment): number | null {
  const hit = wallEntry(
    exactVec(D, c.center),
    exactVec(D, m),
    exactly(D, c.radius),
    exactWall(D, s),
    ONE,
  );
  return hit === null ? null : hit.t.toNumber();
}

function exactCircles(a: Circle, ma: Vec2, b: Circle, mb: Vec2): number | null {
  const f = {
    x: exactly(D, a.center.x).minus(exactly(D, b.center.x)),
    y: exactly(D, a.center.y).minus(exactly(D, b.center.y)),
  };
  const w = {
    x: exactly(D, ma.x).minus(exactly(D, mb.x)),
    y: exactly(D, ma.y).minus(exactly(D, mb.y)),
  };
  const hit = discEntry(f, w, exactly(D, a.radius).plus(exactly(D, b.radius)), ONE);
  return hit === null ? null : hit.t.toNumber();
}

function boxEdges(box: Aabb): Segment[] {
  const c = [box.min, vec2(box.max.x, box.min.y), box.max, vec2(box.min.x, box.max.y)];
  return c.map((a, i) => ({ a, b: c[(i + 1) % 4]! }));
}

function exactBox(c: Circle, m: Vec2, box: Aabb): number | null {
  let best: number | null = null;
  for (const e of boxEdges(box)) {
    const t = exactSegment(c, m, e);
    if (t !== null && (best === null || t < best)) best = t;
  }
  return best;
}

/** The exact depth R − dist(q, line of p + t·m) of a graze of centre q, in Decimal then double. */
function exactDepth(p: Vec2, m: Vec2, q: Vec2, R: Decimal): number {
  const fx = exactly(D, p.x).minus(exactly(D, q.x));
  const fy = exactly(D, p.y).minus(exactly(D, q.y));
  const mx = exactly(D, m.x);
  const my = exactly(D, m.y);
  const cross = fx.times(my).minus(fy.times(mx)).abs();
  return R.minus(cross.div(mx.times(mx).plus(my.times(my)).sqrt())).toNumber();
}

/** 4 ulp of the largest magnitude involved: below this a graze is round-off's call. */
function ulpFloor(...xs: number[]): number {
  return 4 * EPS * Math.max(...xs.map(Math.abs));
}

type Verdict = { checked: boolean; ok: boolean; why: string };

function judge(got: number | null, want: number | null, depth: number, floor: number): Verdict {
  if (Math.abs(depth) <= floor) return { checked: false, ok: true, why: 'below the rule' };
  if ((got === null) !== (want === null)) {
    return { checked: true, ok: false, why: `hit/miss: got ${got}, exact ${want}` };
  }
  if (got === null || want === null) return { checked: true, ok: true, why: '' };
  const rel = Math.abs(got - want) / Math.max(Math.abs(want), 1e-300);
  return {
    checked: true,
    ok: rel <= 1e-12 || Math.abs(got - want) <= 1e-15,
    why: `t ${got} vs ${want} (rel ${rel})`,
  };
}

describe("issue 13's cases", () => {
  it('a graze 1e-10 r deep from 1e4 r away hits at t ≈ 0.4999999993 (the textbook discriminant said null)', () => {
    // Regression: h² − |m|²(|f|² − r²) cancelled, since |f|² = 1e8 + 1 − 2e-10 keeps no trace
    // of the 1e-10 depth; |m|²r² − cross(f, m)² keeps it.
    const c = { center: vec2(-1e4, -1 + 1e-10), radius: 1 };
    const m = vec2(2e4, 0);
    const s = { a: vec2(0, 0), b: vec2(0, 10) };
    const hit = sweepCircleSegment(c, m, s);
    const want = exactSegment(c, m, s)!;
    expect(want).toBeCloseTo(0.4999999993, 10);
    expect(hit).not.toBeNull();
    expect(Math.abs(hit!.t - want) / want).toBeLessThan(1e-12);
    expect(hit!.point).toBeVec(0, 0);
    expect(hit!.normal.y).toBeLessThan(0);
  });

  it('the depths the old formula lost (1e-12 r from 1e3 r … 1e-6 r from 1e6 r) are all hit, by segments and by balls', () => {
    for (const [depth, dist] of [
      [1e-12, 1e3],
      [1e-10, 1e4],
      [1e-8, 1e5],
      [1e-6, 1e6],
    ] as const) {
      const c = { center: vec2(-dist, -1 + depth), radius: 1 };
      const m = vec2(2 * dist, 0);
      const s = { a: vec2(0, 0), b: vec2(0, 10) };
      const want = exactSegment(c, m, s)!;
      expect(sweepCircleSegment(c, m, s)!.t).toBeCloseTo(want, 12);
      // Ball–ball: radii 0.5 + 0.5 about the origin, the same graze.
      const a = { center: c.center, radius: 0.5 };
      const b = { center: vec2(0, 0), radius: 0.5 };
      const wantB = exactCircles(a, m, b, vec2(0, 0))!;
      expect(sweepCircles(a, m, b, vec2(0, 0))!.t).toBeCloseTo(wantB, 12);
    }
  });
});

describe('property: depths 1e-15 … 1e-3 r at distances 1 … 1e6 r, hit and miss', () => {
  it('segment caps, balls and box corners agree with the exact answer wherever the rule applies', () => {
    let checked = 0;
    const failures: string[] = [];
    for (let de = -15; de <= -3; de++) {
      for (let le = 0; le <= 6; le++) {
        for (const sign of [1, -1]) {
          const depth = sign * 10 ** de;
          const dist = 10 ** le;
          const c = { center: vec2(-dist, -1 + depth), radius: 1 };
          const m = vec2(2 * dist + 3, 0);
          const floor = ulpFloor(dist, 2 * dist + 3, 10);
          const R1 = exactly(D, 1);
          const dep = exactDepth(c.center, m, vec2(0, 0), R1);
          const cases: [string, number | null, number | null][] = [
            [
              'segment',
              sweepCircleSegment(c, m, { a: vec2(0, 0), b: vec2(0, 10) })?.t ?? null,
              exactSegment(c, m, { a: vec2(0, 0), b: vec2(0, 10) }),
            ],
            [
              'balls',
              sweepCircles(
                { center: c.center, radius: 0.25 },
                m,
                { center: vec2(0, 0), radius: 0.75 },
                vec2(0, 0),
              )?.t ?? null,
              exactCircles(
                { center: c.center, radius: 0.25 },
                m,
                { center: vec2(0, 0), radius: 0.75 },
                vec2(0, 0),
              ),
            ],
          ];
          // A box corner: the box [−10, 0] × [0, 10] and a path along (1, 1)/√2 passing its
          // corner (0, 0) on the lower right, so the corner is the only part within reach.
          const h = Math.SQRT1_2;
          const cb = {
            center: vec2(h * (1 - depth) - h * dist, -h * (1 - depth) - h * dist),
            radius: 1,
          };
          const mb = vec2(h * (2 * dist + 3), h * (2 * dist + 3));
          const box = { min: vec2(-10, 0), max: vec2(0, 10) };
          const depB = exactDepth(cb.center, mb, vec2(0, 0), R1);
          const vb = judge(
            sweepCircleAabb(cb, mb, box)?.t ?? null,
            exactBox(cb, mb, box),
            depB,
            floor,
          );
          if (vb.checked) checked++;
          if (!vb.ok) failures.push(`box depth ${depth} dist ${dist}: ${vb.why}`);
          for (const [shape, got, want] of cases) {
            const v = judge(got, want, dep, floor);
            if (v.checked) checked++;
            if (!v.ok) failures.push(`${shape} depth ${depth} dist ${dist}: ${v.why}`);
          }
        }
      }
    }
    expect(failures).toEqual([]);
    expect(checked).toBeGreaterThan(350);
  });
});

describe('fuzz: 10,000 random near-tangent sweeps against the exact answer', () => {
  /** A random graze: a path passing `depth` inside radius R of point q (negative: a miss). */
  function graze(rand: () => number) {
    const R = 10 ** (rand() * 2 - 1); // 0.1 … 10
    const depth = (rand() < 0.5 ? -1 : 1) * R * 10 ** (-15 + 12 * rand());
    const offset = 10 ** (rand() * 4) * (rand() < 0.5 ? -1 : 1);
    const q = vec2(offset * rand(), offset * rand());
    const ang = rand() * 2 * Math.PI;
    const dir = vec2(Math.cos(ang), Math.sin(ang));
    const nrm = vec2(-dir.y, dir.x); // the path passes q on this side
    const dist = R * 10 ** (rand() * 6);
    const off = R - depth;
    const p = vec2(q.x + nrm.x * off - dir.x * dist, q.y + nrm.y * off - dir.y * dist);
    const len = dist * (1 + rand() * 2);
    return { R, q, p, dir, nrm, m: vec2(dir.x * len, dir.y * len), dist, len };
  }

  it('ball–segment, ball–ball and ball–box agree on hit/miss and on t to 1e-12 (above 4 ulp)', () => {
    const rand = mulberry32(13);
    const failures: string[] = [];
    let checked = 0;
    let hits = 0;
    for (let k = 0; k < 10_000; k++) {
      const g = graze(rand);
      const kind = k % 3;
      let got: number | null;
      let want: number | null;
      let floor: number;
      let dep: number;
      if (kind === 0) {
        // The segment leaves q away from the path, so its cap at q is what the path grazes.
        const b = vec2(g.q.x - g.nrm.x * 5 * g.R, g.q.y - g.nrm.y * 5 * g.R);
        const s = { a: g.q, b };
        const c = { center: g.p, radius: g.R };
        got = sweepCircleSegment(c, g.m, s)?.t ?? null;
        want = exactSegment(c, g.m, s);
        floor = ulpFloor(g.p.x, g.p.y, g.m.x, g.m.y, g.q.x, g.q.y, b.x, b.y, g.R);
        dep = exactDepth(g.p, g.m, g.q, exactly(D, g.R));
      } else if (kind === 1) {
        // Two moving balls: b drifts by mb, a by its graze motion plus mb.
        const split = rand();
        const mb = vec2(g.m.y * 0.3 * rand(), -g.m.x * 0.3 * rand());
        const ma = vec2(g.m.x + mb.x, g.m.y + mb.y);
        const a = { center: g.p, radius: g.R * split };
        const bb = { center: g.q, radius: g.R * (1 - split) };
        got = sweepCircles(a, ma, bb, mb)?.t ?? null;
        want = exactCircles(a, ma, bb, mb);
        floor = ulpFloor(g.p.x, g.p.y, ma.x, ma.y, mb.x, mb.y, g.q.x, g.q.y, g.R);
        const rel = vec2(ma.x - mb.x, ma.y - mb.y);
        dep = exactDepth(g.p, rel, g.q, exactly(D, a.radius).plus(exactly(D, bb.radius)));
        // ma − mb is rounded in the depth's double form above but exact in want: skip the
        // rule only where that rounding could matter, i.e. fold it into the floor.
        floor += 4 * EPS * Math.hypot(g.m.x, g.m.y) * (g.dist / g.len + 1);
      } else {
        // A box whose corner q is grazed: the box lies on the side away from the path.
        const sx = g.nrm.x > 0 ? -1 : 1;
        const sy = g.nrm.y > 0 ? -1 : 1;
        if (Math.abs(g.nrm.x) < 0.05 || Math.abs(g.nrm.y) < 0.05) continue; // a face, not a corner
        const far = vec2(g.q.x + sx * 4 * g.R, g.q.y + sy * 4 * g.R);
        const box = {
          min: vec2(Math.min(g.q.x, far.x), Math.min(g.q.y, far.y)),
          max: vec2(Math.max(g.q.x, far.x), Math.max(g.q.y, far.y)),
        };
        const c = { center: g.p, radius: g.R };
        got = sweepCircleAabb(c, g.m, box)?.t ?? null;
        want = exactBox(c, g.m, box);
        floor = ulpFloor(g.p.x, g.p.y, g.m.x, g.m.y, far.x, far.y, g.q.x, g.q.y, g.R);
        dep = exactDepth(g.p, g.m, g.q, exactly(D, g.R));
      }
      const v = judge(got, want, dep, floor);
      if (v.checked) {
        checked++;
        if (want !== null) hits++;
      }
      if (!v.ok) failures.push(`#${k} kind ${kind}: ${v.why}`);
    }
    expect(failures.slice(0, 5)).toEqual([]);
    // Most cases are above the rule's floor, and about half of those are hits.
    expect(checked).toBeGreaterThan(6000);
    expect(hits).toBeGreaterThan(0.35 * checked);
  }, 120_000);
});
