/**
 * How the swept solver (events.ts) resolves a contact once its time has come: the bounce, the
 * TC model's choice of restitution, the rule that keeps a centre off the surface it just left,
 * and the record in the hit log. One place for every swept path (advanceBall, Pong's movers,
 * advanceBalls, a BallWorld).
 *
 * - Wall: v' = bounce(v, n, e) (vec2.ts), v − (1 + e)(v·n)n.
 * - Mover: its own response, or the bounce in its frame (movers.ts).
 * - Pair: bouncePair, the equal-mass impulse along n (ballsTypes.ts).
 * - TC model (Luding & McNamara, Granular Matter 1, 1998): a contact within the contact
 *   duration t_c of either ball's previous contact is elastic, e = 1 (the option
 *   contactDuration; docs/architecture.md "Inelastic collapse").
 * - Off the surface: after a wall or mover contact at point q with normal n, a centre nearer
 *   the surface than η = SURFACE_OFFSET·(|q| + the wall's coordinates) (tolerance.ts derives
 *   it) is put at q + max(r, η)·n: a ball that starts exactly on a wall is moved out to just
 *   touching, and a radius-0 ball, which touches at distance 0, is lifted off by η, so the next
 *   sweep reads the side it is on correctly and neither bounces again at t = 0 nor slips
 *   through. Any ball of a size above the rounding is left exactly where it touched.
 */
import { Bodies, type Capture, bouncePairOf } from './ballsTypes';
import {
  HIT_BALL,
  HIT_MOVER,
  HIT_WALL,
  HitLog,
  LOG_AFTER,
  LOG_BEFORE,
  LOG_NORMAL,
  LOG_OTHER_AFTER,
  LOG_OTHER_BEFORE,
  LOG_OTHER_POSITION,
  LOG_POINT,
  LOG_POSITION,
} from './hitLog';
import { type Mover, boxAt, bounceOffMover } from './movers';
import type { Segment } from './shapes';
import { SQUARED_LENGTH_FLOOR, SURFACE_OFFSET } from './tolerance';
import type { WallIndex } from './wallIndex';

/** The contact scene of a solver: walls, sensors, movers, restitutions, the TC duration. */
export type SweptScene = Readonly<{
  walls: readonly Segment[];
  index: WallIndex | null;
  sensors: readonly Segment[];
  movers: readonly Mover[];
  wallE: number;
  ballE: number;
  contactDuration: number;
}>;

export class Resolver {
  readonly b = new Bodies();
  readonly log = new HitLog();
  /** The balls captured by a sensor in the current run (times absolute). */
  readonly captures: Capture[] = [];
  /** Each ball's last contact time (absolute), for the TC model. */
  last = new Float64Array(0);
  scene!: SweptScene;
  /**
   * The time the loop is at (the event being resolved, or the time a prediction is made
   * from), and the contact's normal and point (nx, ny, qx, qy) in `hit`: the event loop's
   * methods read them here, not as arguments, since a double passed to a call the engine does
   * not inline is boxed into a new heap number, and a double field or typed array is written in
   * place.
   */
  at = 0;
  readonly hit = new Float64Array(4);
  private readonly pairArgs = new Float64Array(3);

  /** The restitution of a contact of ball a (and b ≥ 0) at time `at`, by the TC model. */
  private restitution(e: number, a: number, other: number): number {
    const t = this.at;
    const tc = this.scene.contactDuration;
    if (tc > 0 && (t - this.last[a]! < tc || (other >= 0 && t - this.last[other]! < tc))) {
      return 1;
    }
    return e;
  }

  /**
   * Puts ball a's centre at q + max(r, η)·n if it is not farther from the surface than η
   * (above; SQUARED_LENGTH_FLOOR keeps η² a normal double where every coordinate is 0).
   */
  private offSurface(a: number, qx: number, qy: number, nx: number, ny: number, size: number) {
    const b = this.b;
    const eta = SURFACE_OFFSET * (Math.abs(qx) + Math.abs(qy) + size) + SQUARED_LENGTH_FLOOR;
    if ((b.px[a]! - qx) * nx + (b.py[a]! - qy) * ny <= eta) {
      const s = b.r[a]! > eta ? b.r[a]! : eta;
      b.px[a] = qx + nx * s;
      b.py[a] = qy + ny * s;
    }
  }

  /** Ball a (already at time `at`) bounces off wall w at `hit`'s point (qx, qy), normal (nx, ny). */
  resolveWall(a: number, w: number): void {
    const t = this.at;
    const nx = this.hit[0]!;
    const ny = this.hit[1]!;
    const qx = this.hit[2]!;
    const qy = this.hit[3]!;
    const b = this.b;
    const vx = b.vx[a]!;
    const vy = b.vy[a]!;
    const px = b.px[a]!;
    const py = b.py[a]!;
    // vec2's bounce, v − (1 + e)(v·n)n, written out (the same operations, so the same bits).
    const k = (1 + this.restitution(this.scene.wallE, a, -1)) * (vx * nx + vy * ny);
    b.vx[a] = vx - k * nx;
    b.vy[a] = vy - k * ny;
    this.last[a] = t;
    const s = this.scene.walls[w]!;
    this.offSurface(
      a,
      qx,
      qy,
      nx,
      ny,
      Math.abs(s.a.x) + Math.abs(s.a.y) + Math.abs(s.b.x) + Math.abs(s.b.y),
    );
    const h = this.log.add(t, a, HIT_WALL, w);
    if (h < 0) return;
    this.log.set(h, LOG_POINT, qx, qy);
    this.log.set(h, LOG_NORMAL, nx, ny);
    this.log.set(h, LOG_POSITION, px, py);
    this.log.set(h, LOG_BEFORE, vx, vy);
    this.log.set(h, LOG_AFTER, this.b.vx[a]!, this.b.vy[a]!);
  }

  /** Ball a (at time `at`) meets mover k at `hit`'s point, along its normal: the mover's response. */
  resolveMover(a: number, k: number): void {
    const t = this.at;
    const nx = this.hit[0]!;
    const ny = this.hit[1]!;
    const qx = this.hit[2]!;
    const qy = this.hit[3]!;
    const b = this.b;
    const m = this.scene.movers[k]!;
    const vx = b.vx[a]!;
    const vy = b.vy[a]!;
    const px = b.px[a]!;
    const py = b.py[a]!;
    const velocity = { x: vx, y: vy };
    const normal = { x: nx, y: ny };
    const box = boxAt(m, t);
    const v = m.respond
      ? m.respond({
          mover: k,
          time: t,
          position: { x: px, y: py },
          point: { x: qx, y: qy },
          normal,
          velocity,
          box,
        })
      : bounceOffMover(m, velocity, normal, this.scene.wallE);
    if (!(Number.isFinite(v.x) && Number.isFinite(v.y))) {
      throw new RangeError(`mover ${k}'s response gave a non-finite velocity (${v.x}, ${v.y})`);
    }
    b.vx[a] = v.x;
    b.vy[a] = v.y;
    this.last[a] = t;
    const size =
      Math.abs(box.min.x) + Math.abs(box.min.y) + Math.abs(box.max.x) + Math.abs(box.max.y);
    this.offSurface(a, qx, qy, nx, ny, size);
    const h = this.log.add(t, a, HIT_MOVER, k);
    if (h < 0) return;
    this.log.set(h, LOG_POINT, qx, qy);
    this.log.set(h, LOG_NORMAL, nx, ny);
    this.log.set(h, LOG_POSITION, px, py);
    this.log.set(h, LOG_BEFORE, vx, vy);
    this.log.set(h, LOG_AFTER, this.b.vx[a]!, this.b.vy[a]!);
  }

  /** Balls a and o (both at time `at`) bounce off each other along `hit`'s normal, o → a. */
  resolvePair(a: number, o: number): void {
    const t = this.at;
    const nx = this.hit[0]!;
    const ny = this.hit[1]!;
    const qx = this.hit[2]!;
    const qy = this.hit[3]!;
    const b = this.b;
    const vx = b.vx[a]!;
    const vy = b.vy[a]!;
    const ox = b.vx[o]!;
    const oy = b.vy[o]!;
    const args = this.pairArgs;
    args[0] = nx;
    args[1] = ny;
    args[2] = this.restitution(this.scene.ballE, a, o);
    bouncePairOf(b, a, o, args);
    this.last[a] = t;
    this.last[o] = t;
    const h = this.log.add(t, a, HIT_BALL, o);
    if (h < 0) return;
    const log = this.log;
    log.set(h, LOG_POINT, qx, qy);
    log.set(h, LOG_NORMAL, nx, ny);
    this.log.set(h, LOG_POSITION, b.px[a]!, b.py[a]!);
    this.log.set(h, LOG_BEFORE, vx, vy);
    this.log.set(h, LOG_AFTER, this.b.vx[a]!, this.b.vy[a]!);
    log.set(h, LOG_OTHER_POSITION, b.px[o]!, b.py[o]!);
    log.set(h, LOG_OTHER_BEFORE, ox, oy);
    log.set(h, LOG_OTHER_AFTER, b.vx[o]!, b.vy[o]!);
  }
}
