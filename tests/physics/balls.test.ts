/**
 * advanceBalls: the one multi-ball step. Expectations come from closed forms (head-on contact
 * times, exchange of velocities, bounce counts between parallel walls) or from a brute-force
 * O(n²) event loop written here independently of the solver's queue and grid.
 */
import Decimal from 'decimal.js';
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Segment,
  METHODS,
  advanceBalls,
  createWallIndex,
  sweepCircleSegment,
  sweepCircles,
} from '../../src/physics';
import { mulberry32 } from '../../src/sim/random';
import '../matchers';

const ball = (x: number, y: number, vx: number, vy: number, radius = 1): Ball => ({
  position: { x, y },
  velocity: { x: vx, y: vy },
  radius,
});

const box = (w: number, h: number): Segment[] => {
  const c = [
    { x: -w, y: -h },
    { x: w, y: -h },
    { x: w, y: h },
    { x: -w, y: h },
  ];
  return c.map((a, i) => ({ a, b: c[(i + 1) % 4]! }));
};

describe('advanceBalls swept: closed forms', () => {
  it('a head-on pair meets at t = 2 and exchanges velocities (equal masses, e = 1)', () => {
    // Gap 10 − 2r = 8 closes at 4 per second: contact at t = 2, then each moves back for 1 s.
    const r = advanceBalls([ball(-5, 0, 2, 0), ball(5, 0, -2, 0)], [], 3, { method: 'swept' });
    expect(r.hits).toHaveLength(1);
    const h = r.hits[0]!;
    expect(h.kind).toBe('ball');
    expect(h.ball).toBe(0);
    expect(h.index).toBe(1);
    expect(h.time).toBeCloseTo(2, 12);
    expect(h.before).toBeVec(2, 0);
    expect(h.after).toBeVec(-2, 0);
    expect(h.otherBefore).toBeVec(-2, 0);
    expect(h.otherAfter).toBeVec(2, 0);
    expect(h.normal).toBeVec(-1, 0);
    expect(r.balls[0]!.position).toBeVec(-3, 0);
    expect(r.balls[1]!.position).toBeVec(3, 0);
    expect(r.capped).toBe(false);
    expect(r.timeLeft).toBe(0);
  });

  it('ball–ball restitution scales the approach speed and keeps momentum', () => {
    const r = advanceBalls([ball(-5, 0, 2, 0), ball(5, 0, 0, 0)], [], 5, {
      method: 'swept',
      ballRestitution: 0.5,
    });
    // u = −2; after: separation speed 1, momentum 2: v0 = 0.5, v1 = 1.5.
    expect(r.balls[0]!.velocity).toBeVec(0.5, 0);
    expect(r.balls[1]!.velocity).toBeVec(1.5, 0);
  });

  it('a wall hit names the wall and applies the wall restitution to the normal part', () => {
    const walls: Segment[] = [
      { a: { x: -10, y: 5 }, b: { x: 10, y: 5 } },
      { a: { x: -10, y: 0 }, b: { x: 10, y: 0 } },
    ];
    const r = advanceBalls([ball(0, 2, 3, -4)], walls, 1, { method: 'swept', restitution: 0.5 });
    expect(r.hits).toHaveLength(1);
    expect(r.hits[0]!.kind).toBe('wall');
    expect(r.hits[0]!.index).toBe(1);
    expect(r.hits[0]!.time).toBeCloseTo(0.25, 12); // y: 2 − 4t = 1
    expect(r.hits[0]!.after).toBeVec(3, 2);
    expect(r.balls[0]!.position).toBeVec(3, 1 + 2 * 0.75);
  });

  it('between parallel walls it bounces every 0.1 s; capped at 3 it waits at the 4th contact', () => {
    // Walls y = 0 and y = 3, r = 1: the centre travels between y = 1 and y = 2 at |vy| = 10.
    const walls: Segment[] = [
      { a: { x: -100, y: 0 }, b: { x: 100, y: 0 } },
      { a: { x: -100, y: 3 }, b: { x: 100, y: 3 } },
    ];
    const free = advanceBalls([ball(0, 1.5, 0, 10)], walls, 1, { method: 'swept' });
    expect(free.hits).toHaveLength(10); // contacts at 0.05, 0.15, …, 0.95
    expect(free.capped).toBe(false);
    const capped = advanceBalls([ball(0, 1.5, 0, 10)], walls, 1, {
      method: 'swept',
      maxEvents: 3,
    });
    expect(capped.hits).toHaveLength(3);
    expect(capped.capped).toBe(true);
    expect(capped.timeLeft).toBeCloseTo(0.65, 12);
    // Contacts alternate top (y = 2) and bottom (y = 1): the 4th, at t = 0.35, is at the bottom.
    expect(capped.balls[0]!.position.y).toBeCloseTo(1, 12);
  });

  it('sensors capture a centre crossing left to right, never right to left', () => {
    // The sensor runs from (0, 5) down to (0, −5): its left is +x.
    const sensors: Segment[] = [{ a: { x: 0, y: 5 }, b: { x: 0, y: -5 } }];
    const out = advanceBalls([ball(2, 0, -4, 0), ball(-2, 4, 4, 0)], [], 1, {
      method: 'swept',
      sensors,
    });
    expect(out.captured).toEqual([{ ball: 0, sensor: 0, time: 0.5, position: { x: 0, y: 0 } }]);
    expect(out.balls[1]!.position).toBeVec(2, 4);
  });
});

/** Brute force: the earliest contact over every ball–wall and ball–ball pair, drift all, resolve. */
function bruteForce(start: readonly Ball[], walls: readonly Segment[], dt: number): Ball[] {
  let balls = start.map((b) => ({ ...b }));
  let elapsed = 0;
  for (let guard = 0; guard < 10000; guard++) {
    const left = dt - elapsed;
    if (!(left > 0)) break;
    let best: { t: number; i: number; j: number; n: { x: number; y: number } } | null = null;
    balls.forEach((a, i) => {
      const ca = { center: a.position, radius: a.radius };
      const ma = { x: a.velocity.x * left, y: a.velocity.y * left };
      for (const w of walls) {
        const h = sweepCircleSegment(ca, ma, w);
        if (h && (!best || h.t < best.t)) best = { t: h.t, i, j: -1, n: h.normal };
      }
      for (let j = i + 1; j < balls.length; j++) {
        const b = balls[j]!;
        const h = sweepCircles(
          ca,
          ma,
          { center: b.position, radius: b.radius },
          {
            x: b.velocity.x * left,
            y: b.velocity.y * left,
          },
        );
        if (h && (!best || h.t < best.t)) best = { t: h.t, i, j, n: h.normal };
      }
    });
    const tau = best ? (best as { t: number }).t * left : left;
    balls = balls.map((b) => ({
      ...b,
      position: { x: b.position.x + b.velocity.x * tau, y: b.position.y + b.velocity.y * tau },
    }));
    elapsed += tau;
    if (!best) break;
    const { i, j, n } = best as { i: number; j: number; n: { x: number; y: number } };
    const a = balls[i]!;
    if (j < 0) {
      const vn = a.velocity.x * n.x + a.velocity.y * n.y;
      balls[i] = {
        ...a,
        velocity: { x: a.velocity.x - 2 * vn * n.x, y: a.velocity.y - 2 * vn * n.y },
      };
    } else {
      const b = balls[j]!;
      const u = (a.velocity.x - b.velocity.x) * n.x + (a.velocity.y - b.velocity.y) * n.y;
      balls[i] = { ...a, velocity: { x: a.velocity.x - u * n.x, y: a.velocity.y - u * n.y } };
      balls[j] = { ...b, velocity: { x: b.velocity.x + u * n.x, y: b.velocity.y + u * n.y } };
    }
  }
  return balls;
}

/** n balls of radius 1 on a jittered lattice in a box, random velocities up to `speed`. */
function gas(n: number, seed: number, speed: number): { balls: Ball[]; walls: Segment[] } {
  const random = mulberry32(seed);
  const side = Math.ceil(Math.sqrt(n));
  const pitch = 4;
  const half = (side * pitch) / 2;
  const balls: Ball[] = [];
  for (let k = 0; k < n; k++) {
    const x = -half + pitch / 2 + (k % side) * pitch + (random() - 0.5);
    const y = -half + pitch / 2 + Math.floor(k / side) * pitch + (random() - 0.5);
    balls.push(ball(x, y, (random() * 2 - 1) * speed, (random() * 2 - 1) * speed));
  }
  return { balls, walls: box(half, half) };
}

describe('advanceBalls swept: the queue and grid give the brute-force answer', () => {
  for (const seed of [1, 2, 3]) {
    it(`30 balls in a box, seed ${seed}: the same final state as an O(n²) event loop`, () => {
      const { balls, walls } = gas(30, seed, 6);
      const fast = advanceBalls(balls, createWallIndex(walls), 0.5, {
        method: 'swept',
        maxEvents: 100000,
      });
      const slow = bruteForce(balls, walls, 0.5);
      expect(fast.hits.length).toBeGreaterThan(10);
      fast.balls.forEach((b, i) => {
        expect(b.position.x).toBeCloseTo(slow[i]!.position.x, 8);
        expect(b.position.y).toBeCloseTo(slow[i]!.position.y, 8);
        expect(b.velocity.x).toBeCloseTo(slow[i]!.velocity.x, 8);
      });
    });
  }

  it('a wall array and its index give bit-identical results, for every method', () => {
    const { balls, walls } = gas(40, 9, 20);
    const index = createWallIndex(walls);
    for (const method of METHODS) {
      const a = advanceBalls(balls, walls, 0.2, { method, maxEvents: 100000 });
      const b = advanceBalls(balls, index, 0.2, { method, maxEvents: 100000 });
      expect(b).toEqual(a);
    }
  });

  it('e = 1 keeps kinetic energy to round-off and leaves no overlap', () => {
    const { balls, walls } = gas(200, 4, 10);
    const r = advanceBalls(balls, walls, 1, { method: 'swept', maxEvents: 1e6 });
    const ke = (bs: readonly Ball[]) =>
      bs.reduce((s, b) => s + b.velocity.x ** 2 + b.velocity.y ** 2, 0);
    expect(Math.abs(ke(r.balls) / ke(balls) - 1)).toBeLessThan(1e-12);
    let worst = -Infinity;
    for (let i = 0; i < r.balls.length; i++) {
      for (let j = i + 1; j < r.balls.length; j++) {
        const a = r.balls[i]!.position;
        const b = r.balls[j]!.position;
        worst = Math.max(worst, 2 - Math.hypot(a.x - b.x, a.y - b.y));
      }
    }
    expect(worst).toBeLessThan(1e-9);
  });
});

describe('advanceBalls: every method', () => {
  for (const method of METHODS) {
    it(`${method}: a head-on pair exchanges velocities`, () => {
      // One step of 1.25 s leaves them at ±0.5 (overlapping, approaching); 8 sub-steps of
      // 0.15625 s first overlap at ±0.5 too; swept meets them at ±1.
      const r = advanceBalls([ball(-3, 0, 2, 0), ball(3, 0, -2, 0)], [], 1.25, {
        method,
        substeps: 8,
      });
      expect(r.balls[0]!.velocity).toBeVec(-2, 0);
      expect(r.balls[1]!.velocity).toBeVec(2, 0);
      expect(r.hits.filter((h) => h.kind === 'ball')).toHaveLength(1);
    });
  }

  it('RangeError naming the field for bad input', () => {
    expect(() => advanceBalls([ball(NaN, 0, 0, 0)], [], 1, { method: 'swept' })).toThrow(
      /balls\[0\]\.position\.x/,
    );
    expect(() => advanceBalls([ball(0, 0, 0, 0, -1)], [], 1, { method: 'swept' })).toThrow(
      /balls\[0\]\.radius/,
    );
    expect(() =>
      advanceBalls([], [{ a: { x: 0, y: 0 }, b: { x: Infinity, y: 0 } }], 1, { method: 'swept' }),
    ).toThrow(/walls\[0\]\.b\.x/);
    expect(() => advanceBalls([], [], -1, { method: 'swept' })).toThrow(/dt/);
    expect(() => advanceBalls([], [], 1, { method: 'swept', ballRestitution: NaN })).toThrow(
      /ballRestitution/,
    );
    expect(() => advanceBalls([], [], 1, { method: 'swept', maxEvents: 0 })).toThrow(/maxEvents/);
  });
});

describe('bouncePair at a huge tangential-to-normal ratio', () => {
  it('keeps the normal speed as well as doubles can: within 3× of the exactly rounded bounce', () => {
    // Doubles of size |v| carry ε/2·|v| each, so after any bounce the normal speed is only known
    // to about that over v_n: 1e12 times the normal speed gives ~1e-4 of it, for any formula.
    // Here the exact bounce (80 digits) rounded to doubles, against advanceBalls' own.
    const D = Decimal.clone({ precision: 80 });
    const random = mulberry32(11);
    let worst = 0;
    let floor = 0;
    for (let k = 0; k < 300; k++) {
      const a = random() * 2 * Math.PI;
      const n = { x: Math.cos(a), y: Math.sin(a) };
      const t = { x: -n.y, y: n.x };
      const big = 1e12;
      // Ball 0 just overlapping ball 1 along n, approaching at 1 with a tangential speed of 1e12.
      const v0 = { x: t.x * big - n.x, y: t.y * big - n.y };
      const balls = [ball(1.999 * n.x, 1.999 * n.y, v0.x, v0.y), ball(0, 0, 0, 0)];
      const r = advanceBalls(balls, [], 1e-30, { method: 'swept', ballRestitution: 0.9 });
      const h = r.hits[0]!;
      const nn = h.normal;
      const wn = new D(v0.x).times(nn.x).plus(new D(v0.y).times(nn.y));
      const target = wn.times(-0.9);
      const after = (ax: number, ay: number, bx: number, by: number) =>
        new D(ax).minus(bx).times(nn.x).plus(new D(ay).minus(by).times(nn.y));
      const got = after(h.after.x, h.after.y, h.otherAfter!.x, h.otherAfter!.y);
      worst = Math.max(worst, got.minus(target).abs().div(wn.abs()).toNumber());
      const k2 = wn.times(1.9).div(2);
      const exact = after(
        new D(v0.x).minus(k2.times(nn.x)).toNumber(),
        new D(v0.y).minus(k2.times(nn.y)).toNumber(),
        k2.times(nn.x).toNumber(),
        k2.times(nn.y).toNumber(),
      );
      floor = Math.max(floor, exact.minus(target).abs().div(wn.abs()).toNumber());
    }
    expect(floor).toBeGreaterThan(1e-5); // the floor is real: ~1e-4
    expect(worst).toBeLessThan(3 * floor);
  });
});

describe('advanceBalls keeps what a step left unchanged', () => {
  it.each(METHODS)('%s: a ball at rest is the given object; a moved one is new', (method) => {
    const resting = ball(-5, 0, 0, 0);
    const negZero = ball(-0, 5, 0, -0);
    const sliding = ball(5, 0, 0, 1);
    const before = JSON.stringify([resting, negZero, sliding]);
    const r = advanceBalls([resting, negZero, sliding], box(20, 20), 0.1, { method });
    expect(r.balls[0]).toBe(resting);
    // Unchanged means bit for bit: a step moves a resting ball by −0 + 0·t = +0, and x === −0
    // would have kept the −0 the step did not give.
    expect(r.balls[1]).not.toBe(negZero);
    expect(Object.is(r.balls[1]!.position.x, 0)).toBe(true);
    expect(r.balls[1]!.velocity).toBe(negZero.velocity);
    expect(r.balls[2]).not.toBe(sliding);
    expect(r.balls[2]!.position).not.toBe(sliding.position);
    // Its velocity did not change: the given vector, read-only like the rest.
    expect(r.balls[2]!.velocity).toBe(sliding.velocity);
    expect(r.balls[2]!.position.y).toBeCloseTo(0.1, 15);
    expect(JSON.stringify([resting, negZero, sliding])).toBe(before);
  });

  it('a ball at rest that is hit is new, and so is its velocity', () => {
    const target = ball(0, 0, 0, 0);
    const r = advanceBalls([target, ball(-3, 0, 20, 0)], box(20, 20), 0.5, { method: 'swept' });
    expect(r.hits.length).toBeGreaterThan(0);
    expect(r.balls[0]).not.toBe(target);
    expect(r.balls[0]!.velocity.x).toBeGreaterThan(0);
  });
});
