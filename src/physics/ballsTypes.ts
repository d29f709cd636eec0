/**
 * Types and shared pieces of advanceBalls (balls.ts), its swept solver (events.ts) and its
 * discrete family (discreteBalls.ts): the options, the result, and the bounce of two balls.
 */
import type { Ball, Method } from './methods';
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
   * 'swept' only: the contact duration t_c of the TC model (Luding & McNamara, "How to handle
   * the inelastic collapse of a dissipative hard-sphere gas with the TC model", Granular Matter
   * 1, 113–128, 1998), seconds: a contact within t_c of either ball's previous contact is
   * elastic (restitution 1), so a cluster cannot meet infinitely often in finite time (inelastic
   * collapse). Default DEFAULT_CONTACT_DURATION; 0 turns the model off.
   */
  contactDuration?: number;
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
  /**
   * Every ball after the step, in the order given (a captured ball stays where it crossed). A
   * ball the step left unchanged, bit for bit (at rest and untouched), is the given object
   * itself, and an unchanged position or velocity the given vector: all are read-only.
   */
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
 * The mutable working copy of the balls: flat typed arrays, so the inner loops allocate nothing
 * and the collector has nothing to scan. Kept and reused call after call (grown by doubling
 * only when more balls come), so a step allocates none of them. `live` is 0 for a captured ball.
 */
export class Bodies {
  n = 0;
  px = new Float64Array(0);
  py = new Float64Array(0);
  vx = new Float64Array(0);
  vy = new Float64Array(0);
  r = new Float64Array(0);
  live = new Uint8Array(0);

  /** Room for n balls (the contents are kept only when no growth was needed). */
  reserve(n: number): void {
    if (this.px.length < n) {
      const size = Math.max(n, 2 * this.px.length, 16);
      this.px = new Float64Array(size);
      this.py = new Float64Array(size);
      this.vx = new Float64Array(size);
      this.vy = new Float64Array(size);
      this.r = new Float64Array(size);
      this.live = new Uint8Array(size);
    }
  }

  /** Copies `balls` in (all live). */
  load(balls: readonly Readonly<{ position: Vec2; velocity: Vec2; radius: number }>[]): void {
    const n = balls.length;
    this.reserve(n);
    this.n = n;
    for (let i = 0; i < n; i++) {
      const b = balls[i]!;
      this.px[i] = b.position.x;
      this.py[i] = b.position.y;
      this.vx[i] = b.velocity.x;
      this.vy[i] = b.velocity.y;
      this.r[i] = b.radius;
      this.live[i] = 1;
    }
  }

  /** Copies the one ball `ball` in (live). */
  loadOne(ball: Readonly<{ position: Vec2; velocity: Vec2; radius: number }>): void {
    this.reserve(1);
    this.n = 1;
    this.px[0] = ball.position.x;
    this.py[0] = ball.position.y;
    this.vx[0] = ball.velocity.x;
    this.vy[0] = ball.velocity.y;
    this.r[0] = ball.radius;
    this.live[0] = 1;
  }

  /**
   * The balls as objects (positions and velocities as they are now). With `from`, the balls
   * they were loaded from: a position or velocity whose bits are unchanged (Object.is, so −0
   * stays −0) is `from`'s own object, not a copy (all are read-only), and a ball unchanged in
   * both is `from`'s ball itself: a ball at rest makes no objects, and a step of a table whose
   * balls are mostly at rest allocates little.
   */
  toBalls(from?: readonly Ball[]): Ball[] {
    const out: Ball[] = [];
    for (let i = 0; i < this.n; i++) {
      const px = this.px[i]!;
      const py = this.py[i]!;
      const vx = this.vx[i]!;
      const vy = this.vy[i]!;
      const was = from?.[i];
      const p = was?.position;
      const v = was?.velocity;
      const sameP = p !== undefined && Object.is(p.x, px) && Object.is(p.y, py);
      const sameV = v !== undefined && Object.is(v.x, vx) && Object.is(v.y, vy);
      if (sameP && sameV && was!.radius === this.r[i]) {
        out.push(was!);
        continue;
      }
      out.push({
        position: sameP ? p : { x: px, y: py },
        velocity: sameV ? v : { x: vx, y: vy },
        radius: this.r[i]!,
      });
    }
    return out;
  }
}

/**
 * The TC model's default contact duration (BallsOptions.contactDuration), seconds. See the
 * option; chosen in docs/architecture.md ("Inelastic collapse").
 */
export const DEFAULT_CONTACT_DURATION = 1e-6;

/**
 * Equal-mass bounce of balls i and j along unit n (from j toward i) with restitution e: the
 * relative velocity w = vi − vj bounces as off a wall, w' = bounce(w, n, e) (vec2's
 * v − (1 + e)(v·n)n), and the change w' − w is shared half and half, vi += (w' − w)/2,
 * vj −= (w' − w)/2. With unit masses that is the impulse j = −(1 + e)(w·n)/2 along n
 * (1/mi + 1/mj = 2): momentum is kept exactly and the approach speed is scaled by e
 * (Millington, Game Physics Engine Development, §7.2). Returns false (and changes nothing)
 * when the pair is not approaching, w·n ≥ 0.
 *
 * Precision: the velocities are doubles, so the normal speed after the bounce is only as good
 * as ε/2 of the velocities' size over the normal speed: with a tangential speed 1e12 times the
 * normal one that is about 1e-4 of it, for any formula. Measured against 80-digit arithmetic
 * over 2000 random normals at that ratio: the exact bounce rounded to doubles is off by up to
 * 2.2e-4 of the normal speed, this formula by up to 4.3e-4 (an exactly rounded w·n would bring
 * it to 2.5e-4; not worth every bit of every pool and lab result). tests/physics/balls.test.ts
 * pins it within 3 times that floor.
 */
export function bouncePair(b: Bodies, i: number, j: number, nx: number, ny: number, e: number) {
  pairArgs[0] = nx;
  pairArgs[1] = ny;
  pairArgs[2] = e;
  return bouncePairOf(b, i, j, pairArgs);
}

const pairArgs = new Float64Array(3);

/**
 * bouncePair with n and e read from `args` (nx, ny, e): the event loop's form, whose doubles
 * stay in a typed array instead of being boxed as the arguments of a call not inlined.
 */
export function bouncePairOf(b: Bodies, i: number, j: number, args: Float64Array): boolean {
  const nx = args[0]!;
  const ny = args[1]!;
  const e = args[2]!;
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
