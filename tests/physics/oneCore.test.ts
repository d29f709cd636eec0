/**
 * One swept core: advanceBall, advanceBall with movers (Pong's ball), advanceBalls and a
 * BallWorld decide every touch the same way, with walls as an array or as a WallIndex.
 *
 * The bugs these pin (an outside review, with an independent exact solve): with a WallIndex a
 * shot at a chain's joint or a lone segment's end was handed from the face test to the end cap,
 * the cap was refused ("projects inside", or hidden by a neighbour) and nothing took its place,
 * so the ball passed through (1349 of 6174 joint shots, 878 of 4000 end shots); the same walls
 * as an array never did. The rule now (joints.ts): a touch the face does not claim goes to the
 * end's cap, and a cap the joint hides is decided by the face that hides it, never dropped.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Segment,
  type Vec2,
  advanceBalls,
  chain,
  createBallWorld,
  createWallIndex,
} from '../../src/physics';
import { SEED, checkProperty } from '../matchers';
import { type Contact, type Run, crosses, deepestOverlap, everyEntryPoint } from './entryPoints';

const ball = (p: Vec2, v: Vec2, radius = 1): Ball => ({ position: p, velocity: v, radius });

/** x moved by k units in the last place (k may be negative). */
function ulps(x: number, k: number): number {
  const f = new Float64Array([x]);
  const i = new BigInt64Array(f.buffer);
  if (x === 0) {
    return k === 0 ? 0 : Math.sign(k) * Number.MIN_VALUE * Math.abs(k);
  }
  i[0] = i[0]! + BigInt(x > 0 ? k : -k);
  return f[0]!;
}

/**
 * How well a contact is conditioned: sin of the angle between the ball's path just before it
 * and the wall it names. Where a path is nearly parallel to a wall, where along the wall it
 * crosses (and so whether the face or the end takes it, and for a point ball which normal) moves
 * by rounding/sin θ: two entry points that round differently (a world predicts over five steps,
 * advanceBall over one) may then tell a different, equally right story.
 */
function conditioning(c: Contact, walls: readonly Segment[]): number {
  const w = walls[c.wall]!;
  const dx = w.b.x - w.a.x;
  const dy = w.b.y - w.a.y;
  const len = Math.hypot(dx, dy);
  const speed = Math.hypot(c.before.x, c.before.y);
  if (len === 0 || speed === 0) return 1;
  return Math.abs(dx * c.before.y - dy * c.before.x) / (len * speed);
}

/**
 * The checks every run must pass (no crossing of any wall by the centre's path, no overlap at
 * the end), and the agreement of every run with the first: the same contacts, contact for
 * contact, as long as they are well conditioned (sin θ ≥ 1e-3); after an ill-conditioned one the
 * runs may part.
 */
function checkRuns(runs: readonly Run[], walls: readonly Segment[], scale: number): void {
  const tol = 1e-9 * scale;
  const first = runs[0]!;
  for (const run of runs) {
    const where = `${run.entry}`;
    for (let k = 0; k + 1 < run.path.length; k++) {
      for (let w = 0; w < walls.length; w++) {
        if (crosses(run.path[k]!, run.path[k + 1]!, walls[w]!, tol)) {
          throw new Error(`${where}: the centre's path ${k} crosses wall ${w}`);
        }
      }
    }
    const overlap = deepestOverlap(run.ball, walls);
    if (overlap > tol) throw new Error(`${where}: ends overlapping a wall by ${overlap}`);
    let k = 0;
    for (; k < first.contacts.length; k++) {
      const f = first.contacts[k]!;
      const sin = Math.min(
        conditioning(f, walls),
        k < run.contacts.length ? conditioning(run.contacts[k]!, walls) : 1,
      );
      if (sin < 1e-3) break;
      const c = run.contacts[k];
      const tolK = tol / sin;
      const ok =
        c !== undefined &&
        Math.abs(c.time - f.time) <= tolK &&
        Math.abs(c.normal.x - f.normal.x) <= 1e-6 &&
        Math.abs(c.normal.y - f.normal.y) <= 1e-6 &&
        Math.abs(c.point.x - f.point.x) <= tolK &&
        Math.abs(c.point.y - f.point.y) <= tolK;
      if (!ok) {
        throw new Error(
          `${where}: contact ${k} ${JSON.stringify(c)} differs from ${first.entry}'s ${JSON.stringify(f)}`,
        );
      }
    }
    if (k === first.contacts.length && run.contacts.length !== first.contacts.length) {
      throw new Error(
        `${where}: ${run.contacts.length} contacts, ${first.entry}: ${first.contacts.length}`,
      );
    }
  }
}

describe("the review's reproductions", () => {
  it('a chain at 0.5236 rad, a ball 6 r from the middle vertex shot at it: 1 hit, 6 r back out, every entry point', () => {
    const th = 0.5236;
    const walls = chain(
      [-1, 0, 1].map((k) => ({ x: 3 * k * Math.cos(th), y: 3 * k * Math.sin(th) })),
    );
    for (const side of [Math.PI / 2, -Math.PI / 2]) {
      const a = th + side;
      const d = { x: Math.cos(a), y: Math.sin(a) };
      const start = ball({ x: 6 * d.x, y: 6 * d.y }, { x: -10 * d.x, y: -10 * d.y });
      const runs = everyEntryPoint(start, walls, 1);
      for (const run of runs) {
        expect(run.contacts, run.entry).toHaveLength(1);
        const p = run.ball.position;
        expect(Math.hypot(p.x, p.y), run.entry).toBeCloseTo(6, 9);
        expect(p.x * d.x + p.y * d.y, run.entry).toBeGreaterThan(0);
      }
      checkRuns(runs, walls, 10);
    }
  });

  it('perpendicular shots at the end of a lone segment bounce off it (every entry point)', () => {
    // A segment at an awkward angle; shots along its normal aimed at its end b, exactly and a
    // few ulps either side.
    const wall: Segment = { a: { x: -1.3, y: 0.7 }, b: { x: 2.9, y: 3.1 } };
    const dx = wall.b.x - wall.a.x;
    const dy = wall.b.y - wall.a.y;
    const len = Math.hypot(dx, dy);
    const n = { x: -dy / len, y: dx / len };
    for (const k of [-3, -1, 0, 1, 3]) {
      const target = { x: ulps(wall.b.x, k), y: ulps(wall.b.y, -k) };
      const start = ball(
        { x: target.x + 5 * n.x, y: target.y + 5 * n.y },
        { x: -8 * n.x, y: -8 * n.y },
      );
      const runs = everyEntryPoint(start, [wall], 1);
      for (const run of runs) expect(run.contacts, `${run.entry}, ${k} ulps`).toHaveLength(1);
      checkRuns(runs, [wall], 10);
    }
  });
});

describe(`shots at every vertex of random chains and lone segments (fast-check seed ${SEED})`, () => {
  const angle = fc.double({ min: -Math.PI, max: Math.PI, noNaN: true });
  const chainArb = fc.record({
    start: fc.tuple(
      fc.double({ min: -50, max: 50, noNaN: true }),
      fc.double({ min: -50, max: 50, noNaN: true }),
    ),
    heading: angle,
    turns: fc.array(fc.double({ min: -2.6, max: 2.6, noNaN: true }), {
      minLength: 0,
      maxLength: 4,
    }),
    lengths: fc.array(fc.double({ min: 0.5, max: 10, noNaN: true }), {
      minLength: 5,
      maxLength: 5,
    }),
  });
  const radiusArb = fc.oneof(fc.constant(0), fc.double({ min: 0.01, max: 3, noNaN: true }));

  function build(c: {
    start: [number, number];
    heading: number;
    turns: number[];
    lengths: number[];
  }): Vec2[] {
    const pts: Vec2[] = [{ x: c.start[0], y: c.start[1] }];
    let h = c.heading;
    for (let k = 0; k <= c.turns.length; k++) {
      if (k > 0) h += c.turns[k - 1]!;
      const p = pts[pts.length - 1]!;
      pts.push({ x: p.x + c.lengths[k]! * Math.cos(h), y: p.y + c.lengths[k]! * Math.sin(h) });
    }
    return pts;
  }

  /**
   * A ball of radius r shot at vertex v moved by (kx, ky) ulps, along dirAngle from r + gap
   * away, travelling twice that in the step (well past the vertex); starts that overlap a wall
   * are skipped. Every entry point must pass checkRuns.
   */
  function shoot(
    walls: readonly Segment[],
    pts: readonly Vec2[],
    v: Vec2,
    kx: number,
    ky: number,
    r: number,
    dirAngle: number,
    gap: number,
  ): void {
    const target = { x: ulps(v.x, kx), y: ulps(v.y, ky) };
    const dir = { x: Math.cos(dirAngle), y: Math.sin(dirAngle) };
    const reach = r + gap;
    const start = { x: target.x - reach * dir.x, y: target.y - reach * dir.y };
    const b = ball(start, { x: 2 * reach * dir.x, y: 2 * reach * dir.y }, r);
    fc.pre(deepestOverlap(b, walls) < -1e-6 * (1 + r));
    const scale = 1 + Math.max(...pts.map((p) => Math.abs(p.x) + Math.abs(p.y)));
    checkRuns(everyEntryPoint(b, walls, 1), walls, scale);
  }

  it('every entry point, arrays and indexes: the same contacts, no pass-through, no overlap at the end', () => {
    checkProperty(
      fc.property(
        chainArb,
        radiusArb,
        fc.nat({ max: 5 }),
        fc.integer({ min: -4, max: 4 }),
        fc.integer({ min: -4, max: 4 }),
        angle,
        fc.double({ min: 0.2, max: 4, noNaN: true }),
        (c, r, which, kx, ky, dirAngle, gap) => {
          const pts = build(c);
          const walls = chain(pts);
          const v = pts[which % pts.length]!;
          shoot(walls, pts, v, kx, ky, r, dirAngle, gap);
        },
      ),
      400,
    );
  });

  it('lone segments: shots at either end, exactly and a few ulps off, from any side', () => {
    checkProperty(
      fc.property(
        chainArb,
        radiusArb,
        fc.boolean(),
        fc.integer({ min: -4, max: 4 }),
        fc.integer({ min: -4, max: 4 }),
        angle,
        fc.double({ min: 0.2, max: 4, noNaN: true }),
        (c, r, atB, kx, ky, dirAngle, gap) => {
          const pts = build({ ...c, turns: [] });
          const walls: Segment[] = [{ a: pts[0]!, b: pts[1]! }];
          const v = atB ? pts[1]! : pts[0]!;
          shoot(walls, pts, v, kx, ky, r, dirAngle, gap);
        },
      ),
      400,
    );
  });
});

describe('radius 0 is a point particle, not a special case that freezes', () => {
  it('bounces off a floor and flies free, step after step (every entry point)', () => {
    const floor: Segment[] = [{ a: { x: -10, y: 0 }, b: { x: 10, y: 0 } }];
    const start = ball({ x: 0, y: 1 }, { x: 0.3, y: -1 }, 0);
    for (const run of everyEntryPoint(start, floor, 2)) {
      expect(run.contacts, run.entry).toHaveLength(1);
      expect(run.capped, run.entry).toBe(false);
      expect(run.ball.velocity, run.entry).toBeVec(0.3, 1, 1e-15);
      expect(run.ball.position.y, run.entry).toBeCloseTo(1, 12);
      // And the next step leaves it alone: no contact, the whole step simulated.
      const next = everyEntryPoint(run.ball, floor, 2);
      for (const again of next) {
        expect(again.contacts, `${run.entry} then ${again.entry}`).toHaveLength(0);
        expect(again.ball.position.y).toBeCloseTo(3, 12);
      }
    }
  });

  it('a world with one point ball keeps every other ball moving, step after step', () => {
    const box = chain(
      [
        { x: -10, y: -10 },
        { x: 10, y: -10 },
        { x: 10, y: 10 },
        { x: -10, y: 10 },
      ],
      { closed: true },
    );
    const balls: Ball[] = [ball({ x: 0, y: 0 }, { x: 7, y: -3 }, 0)];
    for (let k = 0; k < 8; k++) balls.push(ball({ x: -8 + 2 * k, y: 5 }, { x: 1 + k, y: 2 - k }));
    for (const walls of [box, createWallIndex(box)]) {
      const world = createBallWorld(balls, walls);
      let wallHitsOfPoint = 0;
      for (let k = 0; k < 600; k++) {
        const before = Float64Array.from(world.positions());
        const step = world.step(1 / 60);
        expect(step.capped, `step ${k}`).toBe(false);
        const after = world.positions();
        // Every ball moves every step (none is at rest in this scene, and none freezes).
        for (let i = 0; i < balls.length; i++) {
          expect(
            after[2 * i] !== before[2 * i] || after[2 * i + 1] !== before[2 * i + 1],
            `ball ${i}, step ${k}`,
          ).toBe(true);
        }
        wallHitsOfPoint += step.hits.filter((h) => h.ball === 0 && h.kind === 'wall').length;
      }
      expect(wallHitsOfPoint).toBeGreaterThanOrEqual(4);
      // The point never left the box.
      const p = world.positions();
      expect(Math.abs(p[0]!)).toBeLessThanOrEqual(10);
      expect(Math.abs(p[1]!)).toBeLessThanOrEqual(10);
      const one = advanceBalls(balls, walls, 1, { method: 'swept' });
      expect(one.capped).toBe(false);
    }
  });
});
