import { describe, expect, it } from 'vitest';
import { type Ball, type Segment, advanceBall, distanceToSegment, vec2 } from '../../src/physics';
import '../matchers';

const floor: Segment = { a: vec2(-10, 0), b: vec2(10, 0) };
const ballAt = (x: number, y: number, vx: number, vy: number, radius = 1): Ball => ({
  position: vec2(x, y),
  velocity: vec2(vx, vy),
  radius,
});

describe('advanceBall: discrete (the worksheet\u2019s move-then-check)', () => {
  it('moves freely when nothing is near', () => {
    const { ball, hits } = advanceBall(ballAt(0, 5, 1, 2), [floor], 0.5, { method: 'discrete' });
    expect(ball.position).toBeVec(0.5, 6);
    expect(ball.velocity).toBeVec(1, 2);
    expect(hits).toHaveLength(0);
  });

  it('bounces when the moved ball overlaps and approaches, leaving the position inside', () => {
    const { ball, hits } = advanceBall(ballAt(0, 1.5, 0, -1), [floor], 1, { method: 'discrete' });
    expect(ball.position).toBeVec(0, 0.5); // left overlapping: no correction
    expect(ball.velocity).toBeVec(0, 1);
    expect(hits).toHaveLength(1);
    expect(hits[0]!.normal).toBeVec(0, 1);
    expect(hits[0]!.t).toBe(1);
  });

  it('does not bounce again while leaving an overlap (the approach check stops sticking)', () => {
    const { ball, hits } = advanceBall(ballAt(0, 0.5, 0, 0.1), [floor], 1, { method: 'discrete' });
    expect(ball.velocity).toBeVec(0, 0.1);
    expect(hits).toHaveLength(0);
  });

  it('honestly tunnels when one step jumps over a thin wall', () => {
    const { ball, hits } = advanceBall(ballAt(0, 3, 0, -60), [floor], 0.1, { method: 'discrete' });
    expect(ball.position).toBeVec(0, -3);
    expect(ball.velocity).toBeVec(0, -60);
    expect(hits).toHaveLength(0);
  });

  it('applies restitution to the normal part only', () => {
    const { ball } = advanceBall(ballAt(0, 1.2, 3, -1), [floor], 0.5, {
      method: 'discrete',
      restitution: 0.5,
    });
    expect(ball.velocity).toBeVec(3, 0.5);
  });
});

describe('advanceBall: pushout', () => {
  it('bounces and moves the ball out until it just touches', () => {
    const { ball, hits } = advanceBall(ballAt(2, 1.5, 0, -1), [floor], 1, { method: 'pushout' });
    expect(ball.position).toBeVec(2, 1);
    expect(ball.velocity).toBeVec(0, 1);
    expect(hits).toHaveLength(1);
  });

  it('still tunnels past a wall it never overlapped', () => {
    const { ball } = advanceBall(ballAt(0, 3, 0, -60), [floor], 0.1, { method: 'pushout' });
    expect(ball.position.y).toBeCloseTo(-3, 12);
  });
});

describe('advanceBall: substep', () => {
  it('catches a wall that one discrete step would jump over', () => {
    // 6 units per step; 8 substeps move 0.75 each, less than the 2r = 2 needed to skip the wall
    const { ball, hits } = advanceBall(ballAt(0, 3, 0, -60), [floor], 0.1, {
      method: 'substep',
      substeps: 8,
    });
    expect(hits).toHaveLength(1);
    expect(ball.velocity.y).toBeGreaterThan(0);
  });

  it('defaults to 4 substeps', () => {
    const { hits } = advanceBall(ballAt(0, 2.1, 0, -4), [floor], 1, { method: 'substep' });
    // substep 2 of 4 reaches y = 0.1 (overlapping): exactly one bounce at t = 2/4
    expect(hits).toHaveLength(1);
    expect(hits[0]!.t).toBe(0.5);
  });

  it('substeps: 1 equals discrete', () => {
    const a = advanceBall(ballAt(0.3, 1.4, 2, -3), [floor], 0.25, {
      method: 'substep',
      substeps: 1,
    });
    const b = advanceBall(ballAt(0.3, 1.4, 2, -3), [floor], 0.25, { method: 'discrete' });
    expect(a).toEqual(b);
  });
});

describe('advanceBall: swept (continuous)', () => {
  it('stops at the moment of touch, bounces, and uses the rest of the step', () => {
    const { ball, hits } = advanceBall(ballAt(0, 3, 0, -4), [floor], 1, { method: 'swept' });
    // touches after 0.5 s at y = 1, then rises for 0.5 s at 4/s
    expect(ball.position).toBeVec(0, 3);
    expect(ball.velocity).toBeVec(0, 4);
    expect(hits).toHaveLength(1);
    expect(hits[0]!.t).toBeCloseTo(0.5, 12);
    expect(hits[0]!.point).toBeVec(0, 0);
  });

  it('never tunnels: a paper wall at 1e6 units per second', () => {
    const paper: Segment = { a: vec2(0, -1), b: vec2(0, 1) };
    const { ball, hits } = advanceBall(ballAt(-5, 0, 1e6, 0, 0.1), [paper], 1 / 60, {
      method: 'swept',
    });
    expect(hits).toHaveLength(1);
    expect(ball.position.x).toBeLessThan(0);
    expect(ball.velocity.x).toBe(-1e6);
  });

  it('bounces twice in a corner within one step', () => {
    const wallX: Segment = { a: vec2(0, 0), b: vec2(0, 10) };
    const wallY: Segment = { a: vec2(0, 0), b: vec2(10, 0) };
    const { ball, hits } = advanceBall(ballAt(3, 2, -4, -4), [wallX, wallY], 1, {
      method: 'swept',
    });
    expect(hits).toHaveLength(2);
    expect(hits[0]!.normal).toBeVec(0, 1); // the floor first: 1 unit away vs 2
    expect(hits[1]!.normal).toBeVec(1, 0);
    expect(ball.velocity).toBeVec(4, 4);
    // exact path: floor at t = 0.25 (y = 1), side wall at t = 0.5 (x = 1), then 0.5 s at (4, 4)
    expect(ball.position).toBeVec(3, 4);
  });

  it('a ball starting inside a wall and approaching bounces at t = 0', () => {
    const { ball, hits } = advanceBall(ballAt(0, 0.5, 0, -1), [floor], 0.1, { method: 'swept' });
    expect(hits[0]!.t).toBe(0);
    expect(ball.velocity).toBeVec(0, 1);
  });

  it('after maxBounces it waits where it meets the next contact, and says how long', () => {
    // between two walls 2.2 apart with r = 1: bounces every 0.2 units; 100 units of travel.
    // Contacts at y = 1.2 (top, t = 0.001), 1 (floor, 0.003), 1.2 (top, 0.005); the fourth,
    // the floor at t = 0.007, is not resolved: the ball waits there, still moving down.
    const top: Segment = { a: vec2(-10, 2.2), b: vec2(10, 2.2) };
    const r = advanceBall(ballAt(0, 1.1, 0, 100), [floor, top], 1, {
      method: 'swept',
      maxBounces: 3,
    });
    expect(r.hits).toHaveLength(3);
    expect(r.hits.map((h) => h.wall)).toEqual([1, 0, 1]);
    expect(r.capped).toBe(true);
    expect(r.ball.position.y).toBeCloseTo(1, 9);
    expect(r.ball.velocity).toBeVec(0, -100);
    expect(r.timeLeft).toBeCloseTo(1 - 0.007, 12);
  });

  it('restitution 0 leaves the ball sliding along the wall', () => {
    const { ball } = advanceBall(ballAt(0, 2, 3, -2), [floor], 1, {
      method: 'swept',
      restitution: 0,
    });
    expect(ball.velocity).toBeVec(3, 0);
    expect(ball.position.y).toBeCloseTo(1, 12);
    expect(distanceToSegment(ball.position, floor)).toBeGreaterThanOrEqual(1 - 1e-12);
  });

  it('dt = 0 leaves everything as it is', () => {
    const start = ballAt(0, 3, 1, 1);
    const { ball, hits } = advanceBall(start, [floor], 0, { method: 'swept' });
    expect(ball).toEqual(start);
    expect(hits).toHaveLength(0);
  });
});

describe('advanceBall: bad input is a RangeError naming the field', () => {
  const good = ballAt(0, 3, 1, 1);
  const cases: [string, () => unknown][] = [
    ['ball.position.x', () => advanceBall(ballAt(NaN, 0, 0, 0), [], 0.1, { method: 'swept' })],
    ['ball.velocity.y', () => advanceBall(ballAt(0, 0, 0, Infinity), [], 0.1, { method: 'swept' })],
    ['ball.radius', () => advanceBall(ballAt(0, 0, 0, 0, -1), [], 0.1, { method: 'swept' })],
    ['dt', () => advanceBall(good, [], -0.1, { method: 'swept' })],
    ['dt', () => advanceBall(good, [], NaN, { method: 'swept' })],
    [
      'walls[1].b.x',
      () =>
        advanceBall(good, [floor, { a: vec2(0, 0), b: vec2(NaN, 0) }], 0.1, { method: 'swept' }),
    ],
    ['options.substeps', () => advanceBall(good, [], 0.1, { method: 'substep', substeps: 0 })],
    ['options.substeps', () => advanceBall(good, [], 0.1, { method: 'substep', substeps: 2.5 })],
    [
      'options.restitution',
      () => advanceBall(good, [], 0.1, { method: 'swept', restitution: -0.5 }),
    ],
    ['options.maxBounces', () => advanceBall(good, [], 0.1, { method: 'swept', maxBounces: 0 })],
    [
      'options.method',
      () => advanceBall(good, [], 0.1, { method: 'teleport' as unknown as 'swept' }),
    ],
  ];
  for (const [field, call] of cases) {
    it(`rejects a bad ${field}`, () => {
      expect(call).toThrow(RangeError);
      expect(call).toThrow(field);
    });
  }
});
