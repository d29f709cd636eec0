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
import {
  distanceToSegment,
  isWallIndex,
  queryWalls,
  type Ball,
  type Segment,
  type WallIndex,
} from '../physics/index';

export type AutoChoice = 'discrete' | 'swept';

/**
 * The gap between the ball's surface and the nearest wall (≤ 0 when touching); Infinity with no
 * walls. With a WallIndex and a finite `reach`, only walls in the cells of the box centre ± (r +
 * reach) are measured and the answer is capped at reach: a wall outside that box is farther
 * than r + reach from the centre (the box's half-width), so its gap exceeds reach and the cap is
 * a true lower bound. That keeps the cost independent of walls far away.
 */
export function wallClearance(
  ball: Ball,
  walls: readonly Segment[] | WallIndex,
  reach = Infinity,
): number {
  const r = ball.radius;
  const p = ball.position;
  if (isWallIndex(walls) && Number.isFinite(reach)) {
    const h = r + reach;
    const near = queryWalls(walls, p.x - h, p.y - h, p.x + h, p.y + h, []);
    let c = reach;
    for (const k of near) {
      const d = distanceToSegment(p, walls.walls[k]!) - r;
      if (d < c) c = d;
    }
    return c;
  }
  const list = isWallIndex(walls) ? walls.walls : walls;
  let c = Infinity;
  for (const w of list) {
    const d = distanceToSegment(p, w) - r;
    if (d < c) c = d;
  }
  return c;
}

/** The method auto uses for a step of length |v|·dt given the clearance: discrete iff |v|·dt < clearance. */
export function chooseAutoMethod(ball: Ball, dt: number, clearance: number): AutoChoice {
  const travel = Math.hypot(ball.velocity.x, ball.velocity.y) * dt;
  return travel < clearance ? 'discrete' : 'swept';
}

/**
 * The smallest gap between any two balls' surfaces, |pi − pj| − ri − rj (Infinity for fewer than
 * two). Sweep and prune: with the balls sorted by x, a pair whose x distance alone exceeds the
 * best gap so far plus 2·rmax cannot beat it, so each ball is compared only with its
 * neighbours in x (n log n for a spread-out set instead of n²).
 */
export function pairClearance(balls: readonly Ball[]): number {
  const order = balls.map((_, i) => i).sort((i, j) => balls[i]!.position.x - balls[j]!.position.x);
  let rmax = 0;
  for (const b of balls) rmax = Math.max(rmax, b.radius);
  let c = Infinity;
  for (let s = 0; s < order.length; s++) {
    const a = balls[order[s]!]!;
    for (let t = s + 1; t < order.length; t++) {
      const b = balls[order[t]!]!;
      if (b.position.x - a.position.x > c + 2 * rmax) break;
      const gap =
        Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y) - a.radius - b.radius;
      if (gap < c) c = gap;
    }
  }
  return c;
}
