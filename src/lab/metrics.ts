/**
 * What a run did wrong, measured from its trajectory alone (the balls after every step), so the
 * same code judges Ricochet's methods and the real engines. Feed `observe` the balls at t = 0 and
 * after each step; `result` gives the metrics.
 *
 * Definitions (r = ball radius):
 * - positionError: max over steps and balls of |p − p_ref(t)| / r.
 * - tunnels: pieces of a step's centre path that cross a wall: the centre changed side of the
 *   wall's line at a point within the segment's extent (a proper segment–segment intersection).
 *   The path is the chord p_prev → p, or, for methods that bounce several times within a step
 *   and report where (swept), the polyline through those contact positions. A legal path never
 *   crosses a wall, since a centre stays r away from every wall.
 * - escapes: balls whose centre went from inside the closed table (a convex polygon) to outside.
 * - maxPenetration: max over steps of (r − distance to a wall) / r and (2r − centre distance) / r
 *   for ball pairs, for balls still inside the table.
 * - energyDrift: max over steps of |E − E_ref(t)| / E_0 (E = ½Σ|v|²).
 * - contacts: a ball contacts wall w in a step when w is the first wall its start-of-step motion
 *   (p_prev, v_prev·dt) sweeps into, and its velocity after the step points away from that
 *   contact's normal (or the method reports several bounces in the step); a ball pair contacts
 *   when, within reach, it approached at the start, separates at the end, and its relative
 *   velocity changed.
 * - sticks: a contact with wall w when the ball's previous contacts were w alone, within
 *   STICK_WINDOW steps, with no other wall or ball between. In free flight a ball that bounced
 *   off a convex wall cannot meet it again without touching something else, so each such repeat
 *   is the method holding the ball against the wall.
 * - angleError: max, over steps whose exact motion from the start-of-step state (advanceBall
 *   `swept`) makes exactly one wall contact, of the angle in degrees between the method's
 *   outgoing velocity and that exact one, v − (1 + e)(v·n)n about the exact contact normal.
 *   Single-ball scenes only.
 */
import {
  advanceBall,
  sweepCircleSegment,
  type Ball,
  type Segment,
  type Vec2,
} from '../physics/index';
import { kineticEnergy, type Reference } from './reference';
import type { LabScene } from './scenes';

export const STICK_WINDOW = 3;

export type CaseMetrics = Readonly<{
  steps: number;
  positionError: number;
  tunnels: number;
  escapes: number;
  maxPenetration: number;
  energyDrift: number;
  sticks: number;
  angleError: number;
  contacts: number;
  /** Exact contacts over the run (from the reference) and its path length in radii. */
  bounces: number;
  pathLength: number;
  /** True when a position or velocity became NaN or infinite. */
  nonFinite: boolean;
  /** The balls before the first step that failed (tunnel, escape or stick), or null. */
  firstFailure: Readonly<{ step: number; balls: readonly Ball[] }> | null;
}>;

/** True when chord p→q crosses segment w strictly: p and q on opposite sides of w's line, and the crossing within [a, b]. */
export function chordCrossesWall(p: Vec2, q: Vec2, w: Segment): boolean {
  const ex = w.b.x - w.a.x;
  const ey = w.b.y - w.a.y;
  const d1 = ex * (p.y - w.a.y) - ey * (p.x - w.a.x);
  const d2 = ex * (q.y - w.a.y) - ey * (q.x - w.a.x);
  if (!((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0))) return false;
  const cx = q.x - p.x;
  const cy = q.y - p.y;
  const d3 = cx * (w.a.y - p.y) - cy * (w.a.x - p.x);
  const d4 = cx * (w.b.y - p.y) - cy * (w.b.x - p.x);
  return (d3 >= 0 && d4 <= 0) || (d3 <= 0 && d4 >= 0);
}

/** True when p lies inside or on the convex CCW polygon (within eps). */
export function insideConvex(p: Vec2, poly: readonly Vec2[], eps = 1e-9): boolean {
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i]!;
    const b = poly[(i + 1) % poly.length]!;
    const ex = b.x - a.x;
    const ey = b.y - a.y;
    const side = ex * (p.y - a.y) - ey * (p.x - a.x);
    if (side < -eps * Math.hypot(ex, ey)) return false;
  }
  return true;
}

function distanceToWall(p: Vec2, w: Segment): number {
  const dx = w.b.x - w.a.x;
  const dy = w.b.y - w.a.y;
  const dd = dx * dx + dy * dy;
  let t = dd > 0 ? ((p.x - w.a.x) * dx + (p.y - w.a.y) * dy) / dd : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return Math.hypot(p.x - (w.a.x + t * dx), p.y - (w.a.y + t * dy));
}

function finiteBall(b: Ball): boolean {
  return (
    Number.isFinite(b.position.x) &&
    Number.isFinite(b.position.y) &&
    Number.isFinite(b.velocity.x) &&
    Number.isFinite(b.velocity.y)
  );
}

type LastContact = { step: number; wall: number; others: boolean };

export class MetricsRecorder {
  private readonly walls: readonly Segment[];
  private readonly r: number;
  private prev: readonly Ball[] | null = null;
  private step = 0;
  private positionError = 0;
  private tunnels = 0;
  private escapes = 0;
  private maxPenetration = 0;
  private energyDrift = 0;
  private sticks = 0;
  private angleError = 0;
  private contacts = 0;
  private nonFinite = false;
  private firstFailure: CaseMetrics['firstFailure'] = null;
  private readonly inside: boolean[];
  private readonly last: (LastContact | null)[];

  constructor(
    private readonly scene: LabScene,
    private readonly reference: Reference,
    private readonly dt: number,
  ) {
    this.walls = scene.walls;
    this.r = scene.radius;
    this.inside = scene.balls.map(() => true);
    this.last = scene.balls.map(() => null);
  }

  /** Records the balls at step k (k = 0 is the start), at time k·dt. */
  observe(balls: readonly Ball[], paths?: readonly (readonly Vec2[])[] | null): void {
    const k = this.step;
    const t = k * this.dt;
    const prev = this.prev;
    const failuresBefore = this.tunnels + this.escapes + this.sticks;
    if (balls.some((b) => !finiteBall(b))) {
      if (!this.nonFinite) {
        this.nonFinite = true;
        this.escapes += balls.filter((b) => !finiteBall(b)).length;
      }
      this.prev = balls;
      this.step++;
      return;
    }
    const ref = this.reference.sample(t);
    const r = this.r;
    for (let i = 0; i < balls.length; i++) {
      const b = balls[i]!;
      const e = ref[i]!;
      const err = Math.hypot(b.position.x - e.position.x, b.position.y - e.position.y) / r;
      if (err > this.positionError) this.positionError = err;
      const inside = insideConvex(b.position, this.scene.table);
      if (this.inside[i] && !inside) this.escapes++;
      this.inside[i] = inside;
      if (inside) {
        for (const w of this.walls) {
          const pen = (r - distanceToWall(b.position, w)) / r;
          if (pen > this.maxPenetration) this.maxPenetration = pen;
        }
        for (let j = i + 1; j < balls.length; j++) {
          const c = balls[j]!;
          const d = Math.hypot(b.position.x - c.position.x, b.position.y - c.position.y);
          const pen = (b.radius + c.radius - d) / r;
          if (pen > this.maxPenetration) this.maxPenetration = pen;
        }
      }
    }
    const e0 = this.reference.energy0;
    if (e0 > 0) {
      const drift = Math.abs(kineticEnergy(balls) - this.reference.energyAt(t)) / e0;
      if (drift > this.energyDrift) this.energyDrift = drift;
    }
    if (prev !== null) this.observeStep(prev, balls, k, paths ?? null);
    if (this.firstFailure === null && prev !== null) {
      if (this.tunnels + this.escapes + this.sticks > failuresBefore) {
        this.firstFailure = { step: k - 1, balls: prev };
      }
    }
    this.prev = balls;
    this.step++;
  }

  private observeStep(
    prev: readonly Ball[],
    cur: readonly Ball[],
    k: number,
    paths: readonly (readonly Vec2[])[] | null,
  ): void {
    const dt = this.dt;
    const ballContact = prev.map(() => false);
    // Ball pairs: approaching at the start, separating at the end, and within reach.
    for (let i = 0; i < prev.length; i++) {
      const a0 = prev[i]!;
      for (let j = i + 1; j < prev.length; j++) {
        const b0 = prev[j]!;
        const dx = a0.position.x - b0.position.x;
        const dy = a0.position.y - b0.position.y;
        const d = Math.hypot(dx, dy);
        const rvx = a0.velocity.x - b0.velocity.x;
        const rvy = a0.velocity.y - b0.velocity.y;
        if (d > a0.radius + b0.radius + Math.hypot(rvx, rvy) * dt || d === 0) continue;
        if (rvx * dx + rvy * dy >= 0) continue;
        const a1 = cur[i]!;
        const b1 = cur[j]!;
        // Separating at the end (along the end-of-step line of centres, since an oblique hit
        // turns it), and the relative velocity changed: two balls merely passing keep theirs.
        const ex = a1.position.x - b1.position.x;
        const ey = a1.position.y - b1.position.y;
        const wx = a1.velocity.x - b1.velocity.x;
        const wy = a1.velocity.y - b1.velocity.y;
        const changed = Math.hypot(wx - rvx, wy - rvy) > 1e-9 * Math.hypot(rvx, rvy);
        if (changed && wx * ex + wy * ey > 0) {
          ballContact[i] = true;
          ballContact[j] = true;
        }
      }
    }
    for (let i = 0; i < prev.length; i++) {
      const b0 = prev[i]!;
      const b1 = cur[i]!;
      // The centre's path this step: straight, or through the contact points the method reported.
      const via = paths?.[i] ?? [];
      let from = b0.position;
      for (let s = 0; s <= via.length; s++) {
        const to = s < via.length ? via[s]! : b1.position;
        for (const w of this.walls) {
          if (chordCrossesWall(from, to, w)) this.tunnels++;
        }
        from = to;
      }
      // The first wall the start-of-step motion sweeps into, if the ball then leaves it.
      const circle = { center: b0.position, radius: b0.radius };
      const motion = { x: b0.velocity.x * dt, y: b0.velocity.y * dt };
      let best = -1;
      let bestT = Infinity;
      let normal: Vec2 | null = null;
      for (let w = 0; w < this.walls.length; w++) {
        const hit = sweepCircleSegment(circle, motion, this.walls[w]!);
        if (hit && hit.t < bestT) {
          bestT = hit.t;
          best = w;
          normal = hit.normal;
        }
      }
      // A step the method reports as several bounces is a contact whatever its final velocity
      // (after a second wall it may head back toward the first one).
      const touched =
        best >= 0 &&
        normal !== null &&
        (via.length > 1 || b1.velocity.x * normal.x + b1.velocity.y * normal.y > 0);
      if (!touched && !ballContact[i]) continue;
      this.contacts++;
      const last = this.last[i];
      if (touched && !ballContact[i]) {
        if (
          via.length <= 1 &&
          last &&
          !last.others &&
          last.wall === best &&
          k - last.step <= STICK_WINDOW
        ) {
          this.sticks++;
        }
        // Reflection angle against the exact step from the same start, when it bounces once
        // (single-ball scenes: with other balls about, the wall-only prediction can be wrong).
        const exact = advanceBall(b0, this.walls, dt, {
          method: 'swept',
          restitution: this.scene.wallRestitution,
          maxBounces: 256,
        });
        if (exact.hits.length === 1 && prev.length === 1) {
          const ix = exact.ball.velocity.x;
          const iy = exact.ball.velocity.y;
          const cos =
            (ix * b1.velocity.x + iy * b1.velocity.y) /
            (Math.hypot(ix, iy) * Math.hypot(b1.velocity.x, b1.velocity.y));
          if (Number.isFinite(cos)) {
            const deg = (Math.acos(Math.min(1, Math.max(-1, cos))) * 180) / Math.PI;
            if (deg > this.angleError) this.angleError = deg;
          }
        }
      }
      const others = ballContact[i]! || via.length > 1;
      this.last[i] = { step: k, wall: touched ? best : -1, others };
    }
  }

  result(): CaseMetrics {
    return {
      steps: Math.max(0, this.step - 1),
      positionError: this.nonFinite ? Infinity : this.positionError,
      tunnels: this.tunnels,
      escapes: this.escapes,
      maxPenetration: this.maxPenetration,
      energyDrift: this.nonFinite ? Infinity : this.energyDrift,
      sticks: this.sticks,
      angleError: this.angleError,
      contacts: this.contacts,
      bounces: this.reference.bounces,
      pathLength: this.reference.pathLength,
      nonFinite: this.nonFinite,
      firstFailure: this.firstFailure,
    };
  }
}

export type Failure = 'tunnel' | 'escape' | 'sticking' | 'energy' | 'fine';

/** Relative energy error above which a run is marked as an energy failure on the maps. */
export const ENERGY_TOLERANCE = 1e-6;

/** The worst failure of a run, in the maps' order: tunnel, escape, sticking, energy, fine. */
export function classifyFailure(
  m: Pick<CaseMetrics, 'tunnels' | 'escapes' | 'sticks' | 'energyDrift'>,
): Failure {
  if (m.tunnels > 0) return 'tunnel';
  if (m.escapes > 0) return 'escape';
  if (m.sticks > 0) return 'sticking';
  if (!(m.energyDrift <= ENERGY_TOLERANCE)) return 'energy';
  return 'fine';
}
