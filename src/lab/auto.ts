/**
 * `auto`: the cheapest method that is safe for the step at hand. A step is done discretely (a
 * plain move, with no wall tests) only when nothing can be touched during it, and by `swept`
 * otherwise — so a scene pays for continuous collision only near walls and balls.
 *
 * The safety rule, exactly: let the clearance c be the gap between the ball and the nearest wall,
 * c = min over walls of distanceToSegment(centre, wall) − r. A discrete step of length |v|·dt
 * is safe when |v|·dt < c: the ball stays strictly clear of every wall for the whole step, so
 * the discrete method's overlap tests would find nothing and the move is the exact free flight.
 * Otherwise (|v|·dt ≥ c) a discrete step could end overlapping a wall — a late bounce at best,
 * a tunnel once it can carry the centre past a zero-thickness wall, |v|·dt > c + r (see
 * tests/physics/failureModes.test.ts) — so the step is swept.
 *
 * The rule is stricter than "|v|·dt < r" (which only prevents tunnels) because a discrete
 * bounce detected late already moves the ball off the exact path by up to |v|·dt; only a step
 * that touches nothing is both safe and exact.
 *
 * The clearance is a budget: measured once, it shrinks by |v|·dt with every free step and is
 * measured again only when it no longer covers the next step, so most steps cost one compare.
 * For several balls, a pair's gap |pi − pj| − 2r is shared: it must exceed (|vi| + |vj|)·dt.
 */
import { distanceToSegment, type Ball, type Segment } from '../physics/index';

export type AutoChoice = 'discrete' | 'swept';

/** The gap between the ball's surface and the nearest wall (≤ 0 when touching); Infinity with no walls. */
export function wallClearance(ball: Ball, walls: readonly Segment[]): number {
  let c = Infinity;
  for (const w of walls) {
    const d = distanceToSegment(ball.position, w) - ball.radius;
    if (d < c) c = d;
  }
  return c;
}

/** The method auto uses for a step of length |v|·dt given the clearance: discrete iff |v|·dt < clearance. */
export function chooseAutoMethod(ball: Ball, dt: number, clearance: number): AutoChoice {
  const travel = Math.hypot(ball.velocity.x, ball.velocity.y) * dt;
  return travel < clearance ? 'discrete' : 'swept';
}

/** The smallest gap between any two balls' surfaces, halved per unit of their combined speed bound. */
export function pairClearance(balls: readonly Ball[]): number {
  let c = Infinity;
  for (let i = 0; i < balls.length; i++) {
    const a = balls[i]!;
    for (let j = i + 1; j < balls.length; j++) {
      const b = balls[j]!;
      const gap =
        Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y) - a.radius - b.radius;
      if (gap < c) c = gap;
    }
  }
  return c;
}
