/**
 * Types and shared pieces of advanceBalls (balls.ts), its swept solver (events.ts) and its
 * discrete family (discreteBalls.ts): the options, the result, and the bounce of two balls.
 */
import type { Method } from './advance';
import type { Segment } from './shapes';
import type { Vec2 } from './vec2';

export type BallsOptions = Readonly<{
  method: Method;
  /** 'substep' only; default 4. */
  substeps?: number;
  /** Ball–wall restitution, the normal component kept on each bounce; default 1. */
  restitution?: number;
  /** Ball–ball restitution, for every pair; default 1. */
  ballRestitution?: number;
  /** 'swept' only: the most contacts resolved in one step; default 32 per ball. */
  maxEvents?: number;
  /**
   * Segments a ball's centre may cross only from their left side (cross(b − a, p − a) ≥ 0) to
   * their right: a ball that does is captured there (it stops taking part in the step and is
   * reported in `captured`). A pool table's pocket mouths and cushion lines are its sensors.
   */
  sensors?: readonly Segment[];
}>;

/** One resolved contact. Velocities are the ball's (and the other ball's) just before and after. */
export type BallHit = Readonly<{
  /** Seconds into the step. */
  time: number;
  /** The ball that was hit (an index into the balls given). */
  ball: number;
  /** What it hit: a wall (an index into the walls) or another ball. */
  kind: 'wall' | 'ball';
  index: number;
  /** The contact point: on the wall, or on the other ball's surface. */
  point: Vec2;
  /** Unit, from the wall (or the other ball's centre) toward the ball's centre. */
  normal: Vec2;
  /** The ball's centre at the contact. */
  position: Vec2;
  before: Vec2;
  after: Vec2;
  /** For a ball–ball contact: the other ball's centre and velocities; null for a wall. */
  otherPosition: Vec2 | null;
  otherBefore: Vec2 | null;
  otherAfter: Vec2 | null;
}>;

/** A ball whose centre crossed a sensor: where and when it stopped taking part. */
export type Capture = Readonly<{ ball: number; sensor: number; time: number; position: Vec2 }>;

export type BallsResult = Readonly<{
  /** Every ball after the step, in the order given (a captured ball stays where it crossed). */
  balls: readonly {
    readonly position: Vec2;
    readonly velocity: Vec2;
    readonly radius: number;
  }[];
  /** Every contact, in the order resolved (by time). */
  hits: readonly BallHit[];
  captured: readonly Capture[];
  /** True when 'swept' stopped at maxEvents: the balls wait where they were at that moment. */
  capped: boolean;
  /** The simulated seconds a capped step could not simulate (0 otherwise). */
  timeLeft: number;
}>;

/**
 * The mutable working copy of the balls for one step: flat arrays, so the inner loops allocate
 * nothing. `live` is 0 for a captured ball. (Plain arrays: for the few dozen balls of a table,
 * allocating typed arrays every step cost more than the step's maths.)
 */
export type Bodies = {
  n: number;
  px: number[];
  py: number[];
  vx: number[];
  vy: number[];
  r: number[];
  live: number[];
};

/**
 * Equal-mass bounce of balls i and j along unit n (from j toward i) with restitution e: the
 * relative velocity w = vi − vj bounces as off a wall, w' = bounce(w, n, e) (vec2's
 * v − (1 + e)(v·n)n), and the change w' − w is shared half and half, vi += (w' − w)/2,
 * vj −= (w' − w)/2. With unit masses that is the impulse j = −(1 + e)(w·n)/2 along n
 * (1/mi + 1/mj = 2): momentum is kept exactly and the approach speed is scaled by e
 * (Millington, Game Physics Engine Development, §7.2). Returns false (and changes nothing)
 * when the pair is not approaching, w·n ≥ 0.
 */
export function bouncePair(b: Bodies, i: number, j: number, nx: number, ny: number, e: number) {
  const wx = b.vx[i]! - b.vx[j]!;
  const wy = b.vy[i]! - b.vy[j]!;
  if (!(wx * nx + wy * ny < 0)) return false;
  // bounce(w, n, e) written out, the same operations in the same order (so the same bits),
  // without its three objects per contact.
  const k = (1 + e) * (wx * nx + wy * ny);
  const hx = (wx - k * nx - wx) / 2;
  const hy = (wy - k * ny - wy) / 2;
  b.vx[i] = b.vx[i]! + hx;
  b.vy[i] = b.vy[i]! + hy;
  b.vx[j] = b.vx[j]! - hx;
  b.vy[j] = b.vy[j]! - hy;
  return true;
}

/**
 * The normal used when balls i and j have exactly the same centre: n = −(vi − vj)/|vi − vj|
 * (as if i came from the side it is moving from, sweepCircles' rule), or +x when they move
 * together. Deterministic, so coincident balls always part the same way.
 */
export function coincidentNormal(b: Bodies, i: number, j: number): [number, number] {
  const wx = b.vx[i]! - b.vx[j]!;
  const wy = b.vy[i]! - b.vy[j]!;
  const w = Math.hypot(wx, wy);
  return w > 0 && Number.isFinite(w) ? [-wx / w, -wy / w] : [1, 0];
}
