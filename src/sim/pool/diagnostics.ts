/** What the debugger, the lab and the soaks measure on a table. */
import { distanceToSegment } from '../../physics';
import { tableWalls } from './rules';
import type { PoolBall, TableState } from './types';

/** True when every ball on the table is at rest (a loop: stepTable asks every step). */
export function isSettled(state: TableState): boolean {
  const balls = state.balls;
  for (let i = 0; i < balls.length; i++) {
    const b = balls[i]!;
    if (!b.pocketed && (b.velocity.x !== 0 || b.velocity.y !== 0)) return false;
  }
  return true;
}

/**
 * The deepest overlap now, in metres: max over ball pairs of (rA + rB − distance) and over
 * balls and the walls of the state's rules (tableWalls) of (r − distance); ≤ 0 means nothing overlaps.
 */
export function maxOverlap(state: TableState): number {
  let worst = -Infinity;
  const live = state.balls.filter((b) => !b.pocketed);
  const walls = tableWalls(state.table, state.rules);
  for (let i = 0; i < live.length; i++) {
    const a = live[i] as PoolBall;
    for (const c of walls) {
      worst = Math.max(worst, a.radius - distanceToSegment(a.position, c));
    }
    for (let j = i + 1; j < live.length; j++) {
      const b = live[j] as PoolBall;
      const d = Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y);
      worst = Math.max(worst, a.radius + b.radius - d);
    }
  }
  return worst;
}

/** Total kinetic energy per unit mass, ½Σ|v|² (all balls have the same mass). */
export function kineticEnergy(state: TableState): number {
  let e = 0;
  for (const b of state.balls) {
    if (!b.pocketed) e += 0.5 * (b.velocity.x * b.velocity.x + b.velocity.y * b.velocity.y);
  }
  return e;
}
