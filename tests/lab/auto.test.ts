/**
 * `auto` must pick `swept` exactly when a discrete step would be unsafe — when the ball could
 * touch a wall during the step (|v|·dt ≥ clearance) — and `discrete` otherwise, and a step it
 * does discretely must be the exact free flight (what swept would have done).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chooseAutoMethod, wallClearance } from '../../src/lab/auto';
import { methodSpec } from '../../src/lab/methods';
import { buildScene } from '../../src/lab/scenes';
import { advanceBall, type Ball, type Segment } from '../../src/physics/index';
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
    expect(auto.stats()).toEqual({ discreteSteps: 0, sweptSteps: 30 });
  });
});
