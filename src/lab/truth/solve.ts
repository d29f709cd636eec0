/**
 * The truth: an event-driven solution of a scene in arbitrary precision (decimal.js at
 * TRUTH_DIGITS digits), sharing no code with src/physics. Between contacts every ball flies
 * straight; at each contact, the earliest time of impact over all ball–wall and ball–ball pairs
 * (toi.ts, solved exactly), the pair bounces: v' = v − (1 + e)(v·n)n off a wall, and for two
 * equal masses the impulse (1 + e)(vᵢ − vⱼ)·n / 2 along n (the lab's convention: every ball has
 * unit mass). Simultaneous contacts come out as successive events at the same time.
 *
 * Speed: exact solves are the cost (a 40-digit square root is ~0.1 ms), so each candidate
 * contact carries a double-precision lower bound on its time (toi.ts), and a candidate is solved
 * exactly only when its bound comes to the front; after a contact only the candidates of the
 * balls that bounced are redone. The bounds order the work and never change an answer.
 *
 * The scene is plain data (the shape of src/lab/scenes.ts' LabScene, which it is given).
 */
import {
  type Balls,
  type Candidates,
  ballsOf,
  candidatesOf,
  moveTo,
  nextContact,
  record,
  refresh,
} from './contacts';
import { decimalAt, exactly, TRUTH_DIGITS, type Dec, type DVec } from './decimal';
import type { Truth, TruthBall, TruthEvent, TruthScene } from './model';

export type TruthOptions = Readonly<{
  /** Significant digits (default TRUTH_DIGITS, 40). */
  digits?: number;
  /** Stop after this many contacts (default 1e6): the truth then covers [0, until] only. */
  maxEvents?: number;
  /** Called after each contact with the truth so far; returning false stops the solve there. */
  onEvent?: (e: TruthEvent, soFar: Truth) => boolean | void;
}>;

/** Solves `scene` over [0, scene.duration] (or until maxEvents contacts). */
export function solveTruth(scene: TruthScene, options: TruthOptions = {}): Truth {
  const solver = createTruthSolver(scene, options);
  while (solver.step() !== null);
  const t = solver.truth;
  return { ...t, until: t.until, complete: t.complete };
}

/** A stepping solver: step() resolves the next contact (null once done); stop(t) ends it at t. */
export type TruthSolver = Readonly<{
  truth: Truth;
  step(): TruthEvent | null;
  stop(at: number): void;
}>;

const speedSq = (u: DVec): Dec => u.x.times(u.x).plus(u.y.times(u.y));

/**
 * Candidate c's contact carried out: the ball (or both balls) moved to the contact and bounced,
 * v' = v − (1 + e)(v·n)n off a wall, ±(1 + e)(vᵢ − vⱼ)·n / 2 along n between two balls (eWall
 * and eBall hold those factors). Returns the event and Σ|v|² (`energy`) with each moved ball's
 * |v|² before taken off and after added, in that order.
 */
function bounce(
  b: Balls,
  q: Candidates,
  c: number,
  eWall: Dec,
  eBall: Dec,
  energy: Dec,
): { i: number; j: number; wall: number; energy: Dec } {
  const { n, v } = b;
  const hit = q.solved[c]!;
  const nrm = hit.normal;
  if (c < n * q.W) {
    const i = (c / q.W) | 0;
    moveTo(b, i, hit.t);
    const k = eWall.times(v[i]!.x.times(nrm.x).plus(v[i]!.y.times(nrm.y)));
    const less = energy.minus(speedSq(v[i]!));
    v[i] = { x: v[i]!.x.minus(k.times(nrm.x)), y: v[i]!.y.minus(k.times(nrm.y)) };
    return { i, j: -1, wall: c - i * q.W, energy: less.plus(speedSq(v[i]!)) };
  }
  const i = q.pairI[c - n * q.W]!;
  const j = q.pairJ[c - n * q.W]!;
  moveTo(b, i, hit.t);
  moveTo(b, j, hit.t);
  const vn = v[i]!.x.minus(v[j]!.x).times(nrm.x).plus(v[i]!.y.minus(v[j]!.y).times(nrm.y));
  const k = eBall.times(vn);
  const less = energy.minus(speedSq(v[i]!)).minus(speedSq(v[j]!));
  v[i] = { x: v[i]!.x.minus(k.times(nrm.x)), y: v[i]!.y.minus(k.times(nrm.y)) };
  v[j] = { x: v[j]!.x.plus(k.times(nrm.x)), y: v[j]!.y.plus(k.times(nrm.y)) };
  return { i, j, wall: -1, energy: less.plus(speedSq(v[i]!)).plus(speedSq(v[j]!)) };
}

export function createTruthSolver(scene: TruthScene, options: TruthOptions = {}): TruthSolver {
  const digits = options.digits ?? TRUTH_DIGITS;
  const maxEvents = options.maxEvents ?? 1_000_000;
  const D = decimalAt(digits);
  const eWall = exactly(D, scene.wallRestitution).plus(1);
  const eBall = exactly(D, scene.ballRestitution).plus(1).div(2);
  const balls = ballsOf(D, scene);
  const q = candidatesOf(D, scene, balls.n);
  for (let c = 0; c < q.count; c++) refresh(balls, q, c);

  const events: TruthEvent[] = [];
  // Twice the kinetic energy, Σ|v|², kept exactly and halved when read.
  let energy = new D(0);
  for (const u of balls.v) energy = energy.plus(speedSq(u));
  const energies: number[] = [energy.toNumber() / 2];
  let until = scene.duration;
  let complete = true;
  const truthSoFar: Truth = {
    digits,
    events,
    tracks: balls.tracks,
    radii: balls.rn,
    energies,
    get until() {
      return until;
    },
    get complete() {
      return complete;
    },
  };
  let done = false;
  function step(): TruthEvent | null {
    if (done) return null;
    const c = nextContact(balls, q);
    if (c < 0) {
      done = true;
      return null;
    }
    if (events.length >= maxEvents) {
      complete = false;
      until = q.key[c]!;
      done = true;
      return null;
    }
    const time = q.solved[c]!.t.toNumber();
    const bounced = bounce(balls, q, c, eWall, eBall, energy);
    const { i, j, wall } = bounced;
    energy = bounced.energy;
    record(balls, i);
    if (j >= 0) record(balls, j);
    events.push({ time, i, j, wall });
    energies.push(energy.toNumber() / 2);
    for (const d of q.byBall[i]!) refresh(balls, q, d);
    if (j >= 0) for (const d of q.byBall[j]!) refresh(balls, q, d);
    // The pair that just bounced now separates (v'·n = −e·v·n ≥ 0), and a ball leaving a convex
    // capsule or another ball in free flight never meets it again: no solve needed.
    q.solved[c] = null;
    q.key[c] = Infinity;
    const ev = events[events.length - 1]!;
    if (options.onEvent?.(ev, truthSoFar) === false) stop(ev.time);
    return ev;
  }
  function stop(at: number): void {
    if (done) return;
    done = true;
    complete = false;
    until = at;
  }
  return { truth: truthSoFar, step, stop };
}

/**
 * The balls of the truth at time t ∈ [0, until], each drifted from its last contact. Only the
 * contact itself is kept beyond double precision: its position as a double-double (xHi + xLo,
 * about 32 digits of the 40-digit solve). The velocity is the double nearest the exact one and
 * h = t − t_contact is rounded too, so the drift h·v carries about ε·|h·v| of rounding, and the
 * position returned is a double: it is the truth to within about one rounding of itself
 * (ε·(|x| + |h·v|)), not to 32 digits. That is below every error the lab reports except at the
 * very floor (1e-15 … 1e-14 r on the slowest single-ball cases), where it is of the same size.
 */
export function truthAt(truth: Truth, t: number): TruthBall[] {
  return truth.tracks.map((tr, i) => {
    let lo = 0;
    let hi = tr.tHi.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (tr.tHi[mid]! + tr.tLo[mid]! <= t) lo = mid;
      else hi = mid - 1;
    }
    const h = t - tr.tHi[lo]! - tr.tLo[lo]!;
    const vx = tr.vx[lo]!;
    const vy = tr.vy[lo]!;
    return {
      position: {
        x: tr.xHi[lo]! + (tr.xLo[lo]! + h * vx),
        y: tr.yHi[lo]! + (tr.yLo[lo]! + h * vy),
      },
      velocity: { x: vx, y: vy },
      radius: truth.radii[i]!,
    };
  });
}
