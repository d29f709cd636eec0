/**
 * `auto` must pick `swept` exactly when a discrete step would be unsafe — when the ball could
 * touch a wall during the step (|v|·dt ≥ clearance) — and `discrete` otherwise, and a step it
 * does discretely must be the exact free flight (what swept would have done).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chooseAutoMethod, pairClearance, wallClearance } from '../../src/lab/auto';
import { methodSpec } from '../../src/lab/methods';
import { buildScene } from '../../src/lab/scenes';
import { advanceBall, createWallIndex, type Ball, type Segment } from '../../src/physics/index';
import { mulberry32 } from '../../src/sim/random';
import { checkProperty } from '../matchers';

const wall: Segment = { a: { x: 10, y: -5 }, b: { x: 10, y: 5 } };

describe('chooseAutoMethod', () => {
  // Ball at x = 0, r = 1: the gap to the wall at x = 10 is 10 − 1 = 9.
  const at = (vx: number): Ball => ({
    position: { x: 0, y: 0 },
    velocity: { x: vx, y: 0 },
    radius: 1,
  });

  it('measures the clearance as the distance to the nearest wall minus the radius', () => {
    expect(wallClearance(at(1), [wall])).toBe(9);
    expect(wallClearance(at(1), [])).toBe(Infinity);
  });

  it('is discrete just below the clearance and swept at and above it', () => {
    const c = wallClearance(at(1), [wall]);
    expect(chooseAutoMethod(at(8.999999), 1, c)).toBe('discrete');
    expect(chooseAutoMethod(at(9), 1, c)).toBe('swept'); // touches at the end of the step
    expect(chooseAutoMethod(at(9.000001), 1, c)).toBe('swept');
    expect(chooseAutoMethod(at(-20), 1, c)).toBe('swept'); // speed, not direction: conservative
  });

  it('head-on, picks swept exactly when the swept step has a hit, over random speeds and steps', () => {
    checkProperty(
      fc.property(
        fc.double({ min: 0, max: 50, noNaN: true }),
        fc.double({ min: 1e-4, max: 2, noNaN: true }),
        (speed, dt) => {
          const ball = at(speed);
          const choice = chooseAutoMethod(ball, dt, wallClearance(ball, [wall]));
          const hits = advanceBall(ball, [wall], dt, { method: 'swept' }).hits.length;
          // Unsafe = the ball reaches the wall within the step.
          return choice === (hits > 0 || speed * dt >= 9 ? 'swept' : 'discrete');
        },
      ),
    );
  });

  it('never takes a discrete step that differs from the swept one, in any direction', () => {
    const walls: Segment[] = [wall, { a: { x: -6, y: 4 }, b: { x: 3, y: -7 } }];
    checkProperty(
      fc.property(
        fc.double({ min: -4, max: 4, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        fc.double({ min: -60, max: 60, noNaN: true }),
        fc.double({ min: -60, max: 60, noNaN: true }),
        fc.double({ min: 1e-3, max: 1, noNaN: true }),
        (x, y, vx, vy, dt) => {
          const ball: Ball = { position: { x, y }, velocity: { x: vx, y: vy }, radius: 1 };
          const c = wallClearance(ball, walls);
          if (c <= 0) return true; // starts touching: auto always sweeps
          if (chooseAutoMethod(ball, dt, c) === 'swept') return true;
          const swept = advanceBall(ball, walls, dt, { method: 'swept' });
          const discrete = advanceBall(ball, walls, dt, { method: 'discrete' });
          return (
            swept.hits.length === 0 &&
            discrete.hits.length === 0 &&
            discrete.ball.position.x === swept.ball.position.x &&
            discrete.ball.position.y === swept.ball.position.y
          );
        },
      ),
    );
  });
});

describe('the auto method', () => {
  it('steps discretely far from walls and swept near them, and matches swept exactly', () => {
    const scene = buildScene('bounce-house', 30);
    const auto = methodSpec('auto').create(scene);
    const swept = methodSpec('swept').create(scene);
    for (let k = 0; k < 600; k++) {
      auto.step(1 / 240);
      swept.step(1 / 240);
    }
    const stats = auto.stats();
    expect(stats.discreteSteps).toBeGreaterThan(stats.sweptSteps!);
    expect(stats.sweptSteps).toBeGreaterThan(0);
    const a = auto.balls()[0]!;
    const s = swept.balls()[0]!;
    expect(Math.hypot(a.position.x - s.position.x, a.position.y - s.position.y)).toBeLessThan(
      1e-12,
    );
  });

  it('sweeps every step when every step is long enough to reach a wall', () => {
    const auto = methodSpec('auto').create(buildScene('paper-wall', 60000));
    for (let k = 0; k < 30; k++) auto.step(1 / 60);
    expect(auto.stats()).toEqual({ discreteSteps: 0, sweptSteps: 30, cappedSteps: 0, timeLeft: 0 });
  });
});

describe('clearances that scale (issue 12: auto re-measured every wall every time)', () => {
  const ballAt = (x: number, y: number): Ball => ({
    position: { x, y },
    velocity: { x: 0, y: 0 },
    radius: 1,
  });

  it('with an index and a reach: the nearest gap when a wall is within reach, else the reach', () => {
    const random = mulberry32(5);
    const walls: Segment[] = Array.from({ length: 300 }, () => {
      const x = random() * 200 - 100;
      const y = random() * 200 - 100;
      return { a: { x, y }, b: { x: x + random() * 4 - 2, y: y + random() * 4 - 2 } };
    });
    const index = createWallIndex(walls);
    for (let k = 0; k < 200; k++) {
      const b = ballAt(random() * 200 - 100, random() * 200 - 100);
      const exact = wallClearance(b, walls);
      for (const reach of [0.5, 3, 20]) {
        // A lower bound that is exact whenever the nearest gap is within reach.
        expect(wallClearance(b, index, reach)).toBe(Math.min(exact, reach));
      }
      expect(wallClearance(b, index)).toBe(exact);
    }
  });

  it('pairClearance (sweep and prune) equals the all-pairs minimum', () => {
    const random = mulberry32(8);
    for (let trial = 0; trial < 50; trial++) {
      const balls = Array.from({ length: 40 }, () => ({
        ...ballAt(random() * 60, random() * 60),
        radius: 0.5 + random(),
      }));
      let brute = Infinity;
      for (let i = 0; i < balls.length; i++)
        for (let j = i + 1; j < balls.length; j++) {
          const a = balls[i]!;
          const b = balls[j]!;
          const gap =
            Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y) -
            a.radius -
            b.radius;
          brute = Math.min(brute, gap);
        }
      expect(pairClearance(balls)).toBe(brute);
    }
  });
});
