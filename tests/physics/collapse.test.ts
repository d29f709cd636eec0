/**
 * Inelastic collapse (McNamara & Young, Phys. Fluids A 4, 1992): with restitution below 1 a
 * cluster of touching balls can meet infinitely often in finite time, so an event-driven step
 * hits its contact cap every step and the simulation stops (the review's case: 37 touching
 * balls squeezed inward at ballRestitution 0.1 lost 4.999 s of 5, capped on every step). The
 * remedy is the TC model of Luding & McNamara (Granular Matter 1, 1998): a contact within the
 * contact duration t_c of either ball's previous contact is elastic (ballsTypes.ts).
 */
import { describe, expect, it } from 'vitest';
import { type Ball, type Segment, advanceBalls, chain, createBallWorld } from '../../src/physics';

/** 37 balls of radius 1 touching on a hexagonal lattice, each moving toward the centre at 1. */
function squeezedCluster(): Ball[] {
  const balls: Ball[] = [];
  for (let i = -3; i <= 3; i++) {
    for (let j = -3; j <= 3; j++) {
      if (Math.abs(i + j) > 3) continue;
      const x = 2 * i + j;
      const y = j * Math.sqrt(3);
      const d = Math.hypot(x, y);
      balls.push({
        position: { x, y },
        velocity: d > 0 ? { x: -x / d, y: -y / d } : { x: 0, y: 0 },
        radius: 1,
      });
    }
  }
  return balls;
}

/** A square box one diameter wider than the cluster on every side. */
const box: Segment[] = chain(
  [
    { x: -9, y: -9 },
    { x: 9, y: -9 },
    { x: 9, y: 9 },
    { x: -9, y: 9 },
  ],
  { closed: true },
);

function closestPair(positions: ArrayLike<number>, n: number): number {
  let best = Infinity;
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      const d = Math.hypot(
        positions[2 * i]! - positions[2 * j]!,
        positions[2 * i + 1]! - positions[2 * j + 1]!,
      );
      best = Math.min(best, d);
    }
  }
  return best;
}

describe('the squeezed cluster at ballRestitution 0.1 keeps moving (TC model)', () => {
  const balls = squeezedCluster();
  it('has 37 balls, touching', () => {
    expect(balls).toHaveLength(37);
    const flat = balls.flatMap((b) => [b.position.x, b.position.y]);
    expect(closestPair(flat, 37)).toBeCloseTo(2, 12);
  });

  it('a BallWorld loses under 1 % of 5 s and never overlaps', () => {
    const world = createBallWorld(balls, box, { ballRestitution: 0.1, restitution: 0.1 });
    let lost = 0;
    for (let k = 0; k < 300; k++) {
      lost += world.step(1 / 60).timeLeft;
      expect(closestPair(world.positions(), 37)).toBeGreaterThan(2 - 1e-9);
    }
    expect(lost).toBeLessThan(0.05);
    for (const b of world.balls()) {
      expect(Math.abs(b.position.x)).toBeLessThanOrEqual(8 + 1e-9);
      expect(Math.abs(b.position.y)).toBeLessThanOrEqual(8 + 1e-9);
    }
  });

  it('advanceBalls stepped the same way loses under 1 % too', () => {
    let state: readonly Ball[] = balls;
    let lost = 0;
    for (let k = 0; k < 300; k++) {
      const r = advanceBalls(state, box, 1 / 60, {
        method: 'swept',
        ballRestitution: 0.1,
        restitution: 0.1,
      });
      lost += r.timeLeft;
      state = r.balls;
      expect(
        closestPair(
          state.flatMap((b) => [b.position.x, b.position.y]),
          37,
        ),
      ).toBeGreaterThan(2 - 1e-9);
    }
    expect(lost).toBeLessThan(0.05);
  });
});
