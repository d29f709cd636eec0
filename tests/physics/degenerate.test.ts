/**
 * Degenerate starts resolve, never freeze, for every method (issue 12 item 3). The bug: a centre
 * exactly on a wall (or a zero-length wall, or two balls with the same centre) gave 'swept' a
 * contact at t = 0 whose normal faced against the motion; the bounce reversed the motion, so the
 * normal flipped and it bounced again at t = 0 until the cap, every step: the pool table froze.
 * The rules (advance.ts, events.ts, balls.ts): a centre on the wall is moved out along the
 * contact normal to just touching after its bounce; coincident balls are first moved apart
 * along −(vi − vj) (or +x) to just touching. Expectations below follow from those rules by hand.
 */
import { describe, expect, it } from 'vitest';
import {
  type Ball,
  type Segment,
  METHODS,
  advanceBall,
  advanceBalls,
  createWallIndex,
} from '../../src/physics';
import '../matchers';

const ball = (x: number, y: number, vx: number, vy: number, radius = 1): Ball => ({
  position: { x, y },
  velocity: { x: vx, y: vy },
  radius,
});
const floor: Segment = { a: { x: -10, y: 0 }, b: { x: 10, y: 0 } };
const point: Segment = { a: { x: 0, y: 0 }, b: { x: 0, y: 0 } };

describe('a centre exactly on a wall', () => {
  it('swept (advanceBall): one bounce, moved out to touching, then free flight', () => {
    const r = advanceBall(ball(0, 0, 0, -1), [floor], 0.5, { method: 'swept' });
    expect(r.hits).toHaveLength(1);
    expect(r.hits[0]!.normal).toBeVec(0, 1);
    expect(r.capped).toBe(false);
    expect(r.ball.velocity).toBeVec(0, 1);
    expect(r.ball.position).toBeVec(0, 1.5); // out to y = r at t = 0, then 0.5 s at 1
  });

  it('swept (advanceBalls, with and without an index): the same', () => {
    for (const walls of [[floor], createWallIndex([floor])]) {
      const r = advanceBalls([ball(0, 0, 0, -1)], walls, 0.5, { method: 'swept' });
      expect(r.hits).toHaveLength(1);
      expect(r.capped).toBe(false);
      expect(r.balls[0]!.position).toBeVec(0, 1.5);
    }
  });

  it('a zero-length wall under the centre: bounced back along −v, moved out, free', () => {
    const r = advanceBall(ball(0, 0, 2, 0), [point], 0.5, { method: 'swept' });
    expect(r.hits).toHaveLength(1);
    expect(r.ball.velocity).toBeVec(-2, 0);
    expect(r.ball.position).toBeVec(-2, 0); // out to x = −1, then 0.5 s at −2
    const many = advanceBalls([ball(0, 0, 2, 0)], [point], 0.5, { method: 'swept' });
    expect(many.balls[0]!.position).toBeVec(-2, 0);
    expect(many.capped).toBe(false);
  });

  for (const method of METHODS) {
    it(`${method}: bounded work, finite, not capped, and the ball ends off the wall line`, () => {
      for (const wall of [floor, point]) {
        const one = advanceBall(ball(0, 0, 0.3, -1), [wall], 0.5, { method });
        expect(one.capped).toBe(false);
        expect(one.hits.length).toBeLessThanOrEqual(4);
        expect(Number.isFinite(one.ball.position.x + one.ball.position.y)).toBe(true);
        const many = advanceBalls([ball(0, 0, 0.3, -1)], [wall], 0.5, { method });
        expect(many.capped).toBe(false);
        expect(many.hits.length).toBeLessThanOrEqual(4);
        expect(many.balls[0]!.position).not.toEqual({ x: 0, y: 0 });
      }
    });
  }
});

describe('coincident balls', () => {
  for (const method of METHODS) {
    it(`${method}: moving together, they are parted along +x and carry on touching`, () => {
      const r = advanceBalls([ball(0, 0, 1, 0), ball(0, 0, 1, 0)], [], 0.5, { method });
      expect(r.balls[0]!.position).toBeVec(1.5, 0);
      expect(r.balls[1]!.position).toBeVec(-0.5, 0);
      expect(r.hits).toHaveLength(0);
      expect(r.capped).toBe(false);
    });

    it(`${method}: moving apart, parted along −(v0 − v1) and bounced once`, () => {
      // n = −(2, 0)/2 = (−1, 0): ball 0 to x = −1, ball 1 to x = +1, touching and approaching.
      const r = advanceBalls([ball(0, 0, 1, 0), ball(0, 0, -1, 0)], [], 0.5, { method });
      expect(r.balls[0]!.velocity).toBeVec(-1, 0);
      expect(r.balls[1]!.velocity).toBeVec(1, 0);
      expect(r.hits.filter((h) => h.kind === 'ball')).toHaveLength(1);
      expect(r.capped).toBe(false);
    });
  }

  it('swept: the exchange happens at t = 0, so each moves 0.5 away from ±1', () => {
    const r = advanceBalls([ball(0, 0, 1, 0), ball(0, 0, -1, 0)], [], 0.5, { method: 'swept' });
    expect(r.hits[0]!.time).toBe(0);
    expect(r.balls[0]!.position).toBeVec(-1.5, 0);
    expect(r.balls[1]!.position).toBeVec(1.5, 0);
  });
});

describe('balls already overlapping', () => {
  for (const method of METHODS) {
    it(`${method}: at rest they stay put; approaching they bounce once and part`, () => {
      const rest = advanceBalls([ball(0, 0, 0, 0), ball(1, 0, 0, 0)], [], 0.5, { method });
      expect(rest.hits).toHaveLength(0);
      expect(rest.balls[0]!.position).toBeVec(0, 0);
      const r = advanceBalls([ball(0, 0, 1, 0), ball(1, 0, -1, 0)], [], 0.5, { method });
      expect(r.hits.filter((h) => h.kind === 'ball')).toHaveLength(1);
      expect(r.balls[0]!.velocity).toBeVec(-1, 0);
      expect(r.balls[1]!.velocity).toBeVec(1, 0);
      expect(r.capped).toBe(false);
    });
  }

  it('a ball overlapping a wall and approaching it bounces at t = 0 under swept', () => {
    const r = advanceBalls([ball(0, 0.5, 0, -1)], [floor], 0.25, { method: 'swept' });
    expect(r.hits).toHaveLength(1);
    expect(r.hits[0]!.time).toBe(0);
    expect(r.balls[0]!.position).toBeVec(0, 0.75);
  });
});

describe('a whole table of degenerate starts stays bounded', () => {
  it('16 balls piled on one spot on a wall, every method: finite, and swept not capped', () => {
    const balls = Array.from({ length: 16 }, (_, i) => ball(0, 0, Math.cos(i), Math.sin(i)));
    for (const method of METHODS) {
      const r = advanceBalls(balls, [floor, point], 1 / 120, { method, maxEvents: 10000 });
      for (const b of r.balls) expect(Number.isFinite(b.position.x + b.position.y)).toBe(true);
      if (method === 'swept') expect(r.capped).toBe(false);
    }
  });
});
