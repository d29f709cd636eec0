/**
 * The truth (src/lab/truth) against closed forms that need no collision code at all: 1-D folds
 * (a ball between two walls is a triangle wave), the box unfolding (in a rectangle x and y fold
 * independently), head-on pairs (equal elastic balls swap velocities), and a row of equal balls
 * between two walls (contract each ball to a point and they pass through one another, so the
 * sorted folded free motions are the answer). Times and positions are checked to 1e-12 or
 * better, far below any method's error and far above the truth's own (1e-40).
 */
import Decimal from 'decimal.js';
import { describe, expect, it } from 'vitest';
import { decimalAt, exactly } from '../../../src/lab/truth/decimal';
import { discEntry } from '../../../src/lab/truth/toi';
import {
  solveCheckedTruth,
  solveTruth,
  truthAt,
  type TruthBall,
  type TruthScene,
} from '../../../src/lab/truth/index';

type Wall = { a: { x: number; y: number }; b: { x: number; y: number } };

function scene(balls: TruthBall[], walls: Wall[], duration: number, e = 1): TruthScene {
  return { balls, walls, duration, wallRestitution: e, ballRestitution: e };
}

const ball = (x: number, y: number, vx: number, vy: number, radius = 1): TruthBall => ({
  position: { x, y },
  velocity: { x: vx, y: vy },
  radius,
});

/** The fold of free motion u into [lo, hi]: period 2(hi − lo), mirrored on the way back. */
function fold(u: number, lo: number, hi: number): { x: number; sign: number } {
  const w = hi - lo;
  const m = (((u - lo) % (2 * w)) + 2 * w) % (2 * w);
  return m <= w ? { x: lo + m, sign: 1 } : { x: lo + 2 * w - m, sign: -1 };
}

/** The four walls of the rectangle [−A, A] × [−B, B], inner sides facing in. */
function rectangle(A: number, B: number): Wall[] {
  const c = [
    { x: -A, y: -B },
    { x: A, y: -B },
    { x: A, y: B },
    { x: -A, y: B },
  ];
  return c.map((a, i) => ({ a, b: c[(i + 1) % 4]! }));
}

describe('the truth against closed forms', () => {
  it('1-D fold: a ball between two walls is a triangle wave, bounce for bounce', () => {
    const L = 5;
    const walls = [
      { a: { x: -L, y: -50 }, b: { x: -L, y: 50 } },
      { a: { x: L, y: 50 }, b: { x: L, y: -50 } },
    ];
    const x0 = 1.25;
    const v = 37.5;
    const truth = solveTruth(scene([ball(x0, 2, v, 0)], walls, 10));
    // The centre lives on [−4, 4]; it meets a wall each time x0 + v·t + 4 passes a multiple of 8.
    expect(truth.events.length).toBe(Math.floor((x0 + v * 10 + (L - 1)) / (2 * (L - 1))));
    truth.events.forEach((e, k) => {
      expect(Math.abs(e.time - ((2 * k + 1) * (L - 1) - x0) / v)).toBeLessThan(1e-14);
    });
    for (const t of [0, 0.01, 0.1, 0.37, 1, 2.5, 7.77, 10]) {
      const [b] = truthAt(truth, t);
      const want = fold(x0 + v * t, -(L - 1), L - 1);
      expect(Math.abs(b!.position.x - want.x)).toBeLessThan(1e-12);
      expect(b!.position.y).toBe(2);
      expect(b!.velocity.x).toBe(want.sign * v);
    }
    expect(truth.energies.every((E) => E === 0.5 * v * v)).toBe(true);
  });

  it('box unfolding: in a rectangle x and y fold independently (corners included)', () => {
    const A = 7;
    const B = 4;
    const r = 0.5;
    const p0 = { x: 0.3, y: -1.1 };
    const v = { x: 23.7, y: -17.9 };
    const truth = solveTruth(scene([ball(p0.x, p0.y, v.x, v.y, r)], rectangle(A, B), 6));
    for (let k = 0; k <= 600; k++) {
      const t = k / 100;
      const [b] = truthAt(truth, t);
      const fx = fold(p0.x + v.x * t, -A + r, A - r);
      const fy = fold(p0.y + v.y * t, -B + r, B - r);
      expect(Math.abs(b!.position.x - fx.x)).toBeLessThan(1e-12);
      expect(Math.abs(b!.position.y - fy.x)).toBeLessThan(1e-12);
    }
    // Bounces: wall crossings of each unfolded coordinate.
    const crossings = (u0: number, du: number, half: number) =>
      Math.floor((Math.abs(du) * 6 + (du > 0 ? u0 : -u0) + half) / (2 * half));
    expect(truth.events.length).toBe(crossings(p0.x, v.x, A - r) + crossings(p0.y, v.y, B - r));
  });

  it('head-on pairs: equal elastic balls swap velocities at the moment the gap closes', () => {
    // Gap between surfaces 10 − 2 = 8, closing at 5 + 3 = 8: they touch at t = 1, at x = 0 and 2.
    const truth = solveTruth(scene([ball(-5, 0, 5, 0), ball(5, 0, -3, 0)], [], 3));
    expect(truth.events).toHaveLength(1);
    expect(truth.events[0]!.time).toBe(1);
    const [a, b] = truthAt(truth, 3);
    expect(a!.position.x).toBe(0 - 3 * 2); // at 0 when they touch, then 2 s at −3
    expect(b!.position.x).toBe(2 + 5 * 2);
    expect(a!.velocity.x).toBe(-3);
    expect(b!.velocity.x).toBe(5);
    // e = 0.5: the approach speed 8 becomes a separation of 4, momentum (2) kept.
    const half = solveTruth(scene([ball(-5, 0, 5, 0), ball(5, 0, -3, 0)], [], 3, 0.5));
    const [c, d] = truthAt(half, 2);
    expect(c!.velocity.x).toBe(-1);
    expect(d!.velocity.x).toBe(3);
  });

  it('a row of equal balls between walls: sorted folded free motions (they pass through as points)', () => {
    const L = 12;
    const r = 1;
    const walls = [
      { a: { x: -L, y: -50 }, b: { x: -L, y: 50 } },
      { a: { x: L, y: 50 }, b: { x: L, y: -50 } },
    ];
    const xs = [-9, -4.5, -1, 3.25, 8];
    const vs = [13, -7, 21, 2.5, -17];
    const truth = solveTruth(
      scene(
        xs.map((x, i) => ball(x, 0, vs[i]!, 0, r)),
        walls,
        4,
      ),
    );
    // Contract: y_i = x_i − 2r·i lives on [−L + r, L − r − 2r(n − 1)].
    const n = xs.length;
    const lo = -L + r;
    const hi = L - r - 2 * r * (n - 1);
    for (const t of [0.05, 0.5, 1, 1.7, 2.2, 3, 4]) {
      const ys = xs.map((x, i) => fold(x - 2 * r * i + vs[i]! * t, lo, hi).x).sort((a, b) => a - b);
      const got = truthAt(truth, t).map((b) => b.position.x);
      ys.forEach((y, i) => expect(Math.abs(got[i]! - (y + 2 * r * i))).toBeLessThan(1e-11));
    }
    expect(truth.events.length).toBeGreaterThan(20);
  });

  it('a graze decided by real numbers: 1e-10 r deep from 1e4 r away (issue 13), by its closed form', () => {
    // Centre path y = −1 + 1e-10 past the unit circle about 0: it enters at x = −√(1 − y²).
    const D = decimalAt(40);
    const y = exactly(D, -1 + 1e-10);
    const x = D.sqrt(new D(1).minus(y.times(y))).neg();
    const want = x.plus(1e4).div(2e4);
    const hit = discEntry(
      { x: new D(-1e4), y },
      { x: new D(2e4), y: new D(0) },
      new D(1),
      new D(1),
    )!;
    // The truth's textbook discriminant keeps 40 − 2·log10(|f| / r) = 32 digits at this graze.
    expect(hit.t.minus(want).abs().lt(new Decimal('1e-30'))).toBe(true);
    expect(want.toNumber()).toBeCloseTo(0.4999999993, 10);
    // 1e-10 r outside instead: a miss.
    const out = exactly(D, -1 - 1e-10);
    expect(
      discEntry({ x: new D(-1e4), y: out }, { x: new D(2e4), y: new D(0) }, new D(1), new D(1)),
    ).toBeNull();
  });
});

describe('the truth knows its own precision', () => {
  it('a chaotic case: the 40-digit truth agrees with an 80-digit solve on [0, validUntil]', () => {
    // A ball among the rounded corners of three square pillars: dispersing, so errors grow
    // by a constant factor at each corner hit.
    const walls: Wall[] = [...rectangle(10, 10)];
    for (const [cx, cy] of <[number, number][]>[
      [-4, 3],
      [4, 2],
      [0, -5],
    ]) {
      const c = [
        { x: cx - 1, y: cy - 1 },
        { x: cx - 1, y: cy + 1 },
        { x: cx + 1, y: cy + 1 },
        { x: cx + 1, y: cy - 1 },
      ];
      walls.push(...c.map((a, i) => ({ a, b: c[(i + 1) % 4]! })));
    }
    const s = scene([ball(0.1, 0.2, 680, 244, 0.5)], walls, 2);
    const truth = solveCheckedTruth(s);
    const fine = solveTruth(s, { digits: 80 });
    expect(truth.validUntil).toBeGreaterThan(0.3);
    let worst = 0;
    for (let k = 0; k <= 300; k++) {
      const t = (truth.validUntil * k) / 300;
      const a = truthAt(truth, t)[0]!.position;
      const b = truthAt(fine, t)[0]!.position;
      worst = Math.max(worst, Math.hypot(a.x - b.x, a.y - b.y));
    }
    expect(worst).toBeLessThan(1e-14);
    // And it is chaotic: the two precisions part before the end (so validUntil < duration).
    expect(truth.validUntil).toBeLessThan(2);
  });

  it('a regular case is trusted for the whole run', () => {
    const truth = solveCheckedTruth(scene([ball(0.3, -1.1, 23.7, -17.9, 0.5)], rectangle(7, 4), 6));
    expect(truth.validUntil).toBe(6);
    expect(truth.checkedEvents).toBe(truth.events.length);
  });

  it('maxEvents bounds the solve and says until when it holds', () => {
    const walls = rectangle(7, 4);
    const truth = solveTruth(scene([ball(0, 0, 230, 170, 0.5)], walls, 6), { maxEvents: 50 });
    expect(truth.events).toHaveLength(50);
    expect(truth.complete).toBe(false);
    expect(truth.until).toBeGreaterThan(truth.events[49]!.time);
    expect(truth.until).toBeLessThan(6);
  });

  it('refuses non-finite input with a RangeError instead of computing NaN', () => {
    expect(() => solveTruth(scene([ball(NaN, 0, 1, 0)], [], 1))).toThrow(RangeError);
  });
});
