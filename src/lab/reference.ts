/**
 * The exact reference: the event-driven solution of a scene over its whole horizon, with no time
 * step. Times of impact come in closed form from sweepCircleSegment / sweepCircles (a quadratic
 * or linear equation per wall or pair, Ericson §5.3.7, §5.5.7), each solved for the motion over
 * all the time left, so the only error is floating-point round-off at the contacts themselves.
 * Between contacts a ball moves in a straight line, so the state at any time t is the last
 * contact's state drifted by (t − t_contact)·v.
 */
import type { Ball } from '../physics/index';
import { advanceEvents, type ContactEvent } from './multiBall';
import type { LabScene } from './scenes';

export type Reference = Readonly<{
  /** Contacts resolved, over every ball. */
  bounces: number;
  /** Total distance travelled by all balls, in radii. */
  pathLength: number;
  /** Kinetic energy (½ Σ|v|², unit masses) at t = 0. */
  energy0: number;
  /** The exact balls at time t ∈ [0, duration]. */
  sample(t: number): readonly Ball[];
  /** The exact kinetic energy at time t (constant between contacts). */
  energyAt(t: number): number;
  /** The most contacts the exact solution has within one step of length dt. */
  maxContactsPerStep(dt: number): number;
}>;

export function kineticEnergy(balls: readonly Ball[]): number {
  let e = 0;
  for (const b of balls) e += 0.5 * (b.velocity.x * b.velocity.x + b.velocity.y * b.velocity.y);
  return e;
}

/** A cap on contacts so a trapped state fails loudly instead of looping. */
const MAX_EVENTS = 2_000_000;

/** Solves `scene` exactly over [0, scene.duration]. */
export function solveReference(scene: LabScene): Reference {
  const events: ContactEvent[] = [{ time: 0, balls: scene.balls, i: -1, j: -1 }];
  advanceEvents(
    scene.balls,
    scene.walls,
    scene.duration,
    scene.wallRestitution,
    scene.ballRestitution,
    MAX_EVENTS,
    (e) => events.push({ ...e, balls: e.balls.slice() }),
  );
  const energies = events.map((e) => kineticEnergy(e.balls));
  let path = 0;
  for (let k = 0; k < events.length; k++) {
    const e = events[k]!;
    const until = k + 1 < events.length ? events[k + 1]!.time : scene.duration;
    for (const b of e.balls) path += Math.hypot(b.velocity.x, b.velocity.y) * (until - e.time);
  }
  /** The index of the last event at or before t (binary search over event times). */
  function lastAt(t: number): number {
    let lo = 0;
    let hi = events.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (events[mid]!.time <= t) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  }
  return {
    bounces: events.length - 1,
    pathLength: path / scene.radius,
    energy0: energies[0]!,
    sample(t) {
      const e = events[lastAt(t)]!;
      const h = t - e.time;
      return e.balls.map((b) => ({
        position: { x: b.position.x + b.velocity.x * h, y: b.position.y + b.velocity.y * h },
        velocity: b.velocity,
        radius: b.radius,
      }));
    },
    energyAt: (t) => energies[lastAt(t)]!,
    maxContactsPerStep(dt) {
      const counts = new Map<number, number>();
      let worst = 0;
      for (let k = 1; k < events.length; k++) {
        const step = Math.floor(events[k]!.time / dt);
        const n = (counts.get(step) ?? 0) + 1;
        counts.set(step, n);
        if (n > worst) worst = n;
      }
      return worst;
    },
  };
}
