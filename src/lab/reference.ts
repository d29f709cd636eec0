/**
 * The lab's references: what every method's run is measured against.
 *
 * - truthReference (what the lab's tables and charts use): src/lab/truth, an event-driven
 *   solution in 40-digit decimal arithmetic that imports nothing from src/physics, checked by a
 *   second solve at 24 digits; it is trusted on [0, validUntil] (the whole run unless the case
 *   is chaotic enough to exhaust 40 digits), and sample() gives NaN positions after that, which
 *   the metrics skip. Solved once per scene, speed and duration, and cached.
 * - solveReference (the fast double-precision check): the same event-driven idea built from
 *   sweepCircleSegment / sweepCircles and the swept method's event loop (lab/multiBall.ts), in
 *   doubles. It shares its code with `swept`, so it cannot judge swept; it earns its place as
 *   the cheap solve behind the sensitivity measure (a 1e-12 r nudge, solved twice), and its own
 *   distance from the truth is the round-off floor of an exact-event method in doubles.
 *
 * Between contacts a ball moves in a straight line, so the state at any time t is the last
 * contact's state drifted by (t − t_contact)·v.
 */
import type { Ball } from '../physics/index';
import { advanceEvents, type ContactEvent } from './multiBall';
import type { LabScene } from './scenes';
import { solveCheckedTruth, truthAt } from './truth/index';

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
  /** Where the reference is trusted: [0, validUntil] (the truth's precision horizon). */
  validUntil?: number;
  /** The fast double-precision reference of the same scene, for the truth (sensitivity uses it). */
  fast?: Reference;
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

/**
 * The truth's contacts are capped so the full bench stays a few minutes: past TRUTH_MAX_EVENTS
 * contacts (only wedge-5 at 60000 r/s has more, 55k in 2 s) the truth, and so every error
 * against it, covers the first TRUTH_MAX_EVENTS contacts only (validUntil says until when).
 */
export const TRUTH_MAX_EVENTS = 20_000;

const truthCache = new Map<string, Reference>();

/**
 * The truth (src/lab/truth) as a Reference, cached by scene, speed and duration (the cases of a
 * grid come grouped, and the lab page re-runs grids). `fast` is solveReference's, for the
 * sensitivity measure, which compares two double-precision solves.
 */
export function truthReference(scene: LabScene): Reference {
  const key = `${scene.id}|${scene.duration}|${JSON.stringify(scene.balls)}`;
  const hit = truthCache.get(key);
  if (hit) return hit;
  const truth = solveCheckedTruth(scene, TRUTH_MAX_EVENTS);
  const fast = solveReference(scene);
  const times = truth.events.map((e) => e.time);
  let path = 0;
  for (const tr of truth.tracks) {
    for (let k = 0; k < tr.tHi.length; k++) {
      const until = k + 1 < tr.tHi.length ? tr.tHi[k + 1]! : Math.min(truth.until, scene.duration);
      path += Math.hypot(tr.vx[k]!, tr.vy[k]!) * (until - tr.tHi[k]!);
    }
  }
  const lastAt = (t: number): number => {
    let lo = 0;
    let hi = times.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (times[mid]! <= t) lo = mid + 1;
      else hi = mid;
    }
    return lo; // events at or before t; energies[lo] is the energy after them
  };
  const nan = { x: NaN, y: NaN };
  const ref: Reference = {
    bounces: truth.complete ? truth.events.length : fast.bounces,
    pathLength: truth.complete ? path / scene.radius : fast.pathLength,
    energy0: truth.energies[0]!,
    sample: (t) =>
      t <= truth.validUntil
        ? truthAt(truth, t)
        : scene.balls.map((b) => ({ position: nan, velocity: nan, radius: b.radius })),
    energyAt: (t) => truth.energies[lastAt(t)]!,
    maxContactsPerStep(dt) {
      if (!truth.complete) return fast.maxContactsPerStep(dt);
      let worst = 0;
      let run = 0;
      let step = -1;
      for (const t of times) {
        const s = Math.floor(t / dt);
        run = s === step ? run + 1 : 1;
        step = s;
        if (run > worst) worst = run;
      }
      return worst;
    },
    validUntil: truth.validUntil,
    fast,
  };
  if (truthCache.size >= 8) truthCache.delete(truthCache.keys().next().value!);
  truthCache.set(key, ref);
  return ref;
}
