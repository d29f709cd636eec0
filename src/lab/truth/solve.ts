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
  decimalAt,
  exactly,
  exactVec,
  exactWall,
  TRUTH_DIGITS,
  type Dec,
  type DVec,
} from './decimal';
import { discEntry, pairLowerBound, wallEntry, wallLowerBound, type ExactWall } from './toi';

type Plain = Readonly<{ x: number; y: number }>;
export type TruthBall = Readonly<{ position: Plain; velocity: Plain; radius: number }>;
export type TruthScene = Readonly<{
  balls: readonly TruthBall[];
  walls: readonly Readonly<{ a: Plain; b: Plain }>[];
  duration: number;
  wallRestitution: number;
  ballRestitution: number;
}>;

export type TruthOptions = Readonly<{
  /** Significant digits (default TRUTH_DIGITS, 40). */
  digits?: number;
  /** Stop after this many contacts (default 1e6): the truth then covers [0, until] only. */
  maxEvents?: number;
  /** Called after each contact with the truth so far; returning false stops the solve there. */
  onEvent?: (e: TruthEvent, soFar: Truth) => boolean | void;
}>;

/** One ball's motion as straight pieces: piece k starts at time t (= tHi + tLo) at (x, y) with velocity v. */
export type Track = {
  tHi: number[];
  tLo: number[];
  xHi: number[];
  xLo: number[];
  yHi: number[];
  yLo: number[];
  vx: number[];
  vy: number[];
};

/** A contact: when, which ball, and the other ball (j) or the wall (j = −1, wall ≥ 0). */
export type TruthEvent = Readonly<{ time: number; i: number; j: number; wall: number }>;

export type Truth = Readonly<{
  digits: number;
  events: readonly TruthEvent[];
  tracks: readonly Track[];
  radii: readonly number[];
  /** Kinetic energy ½Σ|v|² at the start and after each event (energies[k + 1] after events[k]). */
  energies: readonly number[];
  /** The truth holds on [0, until]: the scene's duration, or the time maxEvents ran out. */
  until: number;
  complete: boolean;
}>;

/** Splits a Decimal into the double nearest it and the double nearest the rest. */
function split(D: typeof import('decimal.js').default, x: Dec): [number, number] {
  const hi = x.toNumber();
  return [hi, x.minus(exactly(D, hi)).toNumber()];
}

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

export function createTruthSolver(scene: TruthScene, options: TruthOptions = {}): TruthSolver {
  const digits = options.digits ?? TRUTH_DIGITS;
  const maxEvents = options.maxEvents ?? 1_000_000;
  const D = decimalAt(digits);
  const n = scene.balls.length;
  const walls: ExactWall[] = scene.walls.map((w) => exactWall(D, w));
  const W = walls.length;
  const plainWalls = scene.walls;
  const duration = exactly(D, scene.duration);
  const eWall = exactly(D, scene.wallRestitution).plus(1);
  const eBall = exactly(D, scene.ballRestitution).plus(1).div(2);

  // Ball state: position p at the ball's own time t0, velocity v (exact), and doubles of them.
  const t0: Dec[] = scene.balls.map(() => new D(0));
  const p: DVec[] = scene.balls.map((b) => exactVec(D, b.position));
  const v: DVec[] = scene.balls.map((b) => exactVec(D, b.velocity));
  const r: Dec[] = scene.balls.map((b) => exactly(D, b.radius));
  const tn = new Float64Array(n);
  const pxn = new Float64Array(n);
  const pyn = new Float64Array(n);
  const vxn = new Float64Array(n);
  const vyn = new Float64Array(n);
  const rn = scene.balls.map((b) => b.radius);
  const tracks: Track[] = scene.balls.map(() => ({
    tHi: [],
    tLo: [],
    xHi: [],
    xLo: [],
    yHi: [],
    yLo: [],
    vx: [],
    vy: [],
  }));
  function record(i: number): void {
    const tr = tracks[i]!;
    const [th, tl] = split(D, t0[i]!);
    const [xh, xl] = split(D, p[i]!.x);
    const [yh, yl] = split(D, p[i]!.y);
    tn[i] = th;
    pxn[i] = xh;
    pyn[i] = yh;
    vxn[i] = v[i]!.x.toNumber();
    vyn[i] = v[i]!.y.toNumber();
    tr.tHi.push(th);
    tr.tLo.push(tl);
    tr.xHi.push(xh);
    tr.xLo.push(xl);
    tr.yHi.push(yh);
    tr.yLo.push(yl);
    tr.vx.push(vxn[i]!);
    tr.vy.push(vyn[i]!);
  }
  for (let i = 0; i < n; i++) record(i);

  // Candidates: ball i with wall w at i·W + w, then the pairs i < j.
  const pairI: number[] = [];
  const pairJ: number[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      pairI.push(i);
      pairJ.push(j);
    }
  }
  const count = n * W + pairI.length;
  const low = new Float64Array(count);
  const key = new Float64Array(count);
  const solved: ({ t: Dec; normal: DVec } | null | undefined)[] = new Array(count);
  const byBall: number[][] = scene.balls.map(() => []);
  for (let i = 0; i < n; i++) for (let w = 0; w < W; w++) byBall[i]!.push(i * W + w);
  pairI.forEach((i, k) => {
    byBall[i]!.push(n * W + k);
    byBall[pairJ[k]!]!.push(n * W + k);
  });
  const end = scene.duration;

  function bound(c: number): number {
    let at: number;
    let tau: number;
    if (c < n * W) {
      const i = (c / W) | 0;
      const w = plainWalls[c - i * W]!;
      at = tn[i]!;
      tau = wallLowerBound(pxn[i]!, pyn[i]!, vxn[i]!, vyn[i]!, rn[i]!, w.a.x, w.a.y, w.b.x, w.b.y);
    } else {
      const i = pairI[c - n * W]!;
      const j = pairJ[c - n * W]!;
      at = Math.max(tn[i]!, tn[j]!);
      const hi = at - tn[i]!;
      const hj = at - tn[j]!;
      tau = pairLowerBound(
        pxn[i]! + vxn[i]! * hi - (pxn[j]! + vxn[j]! * hj),
        pyn[i]! + vyn[i]! * hi - (pyn[j]! + vyn[j]! * hj),
        vxn[i]! - vxn[j]!,
        vyn[i]! - vyn[j]!,
        rn[i]! + rn[j]!,
      );
    }
    const t = at + tau - 1e-12 * (at + 1);
    return t > end ? Infinity : t;
  }

  function solve(c: number): { t: Dec; normal: DVec } | null {
    if (c < n * W) {
      const i = (c / W) | 0;
      const hit = wallEntry(p[i]!, v[i]!, r[i]!, walls[c - i * W]!, duration.minus(t0[i]!));
      return hit && { t: t0[i]!.plus(hit.t), normal: hit.normal };
    }
    const i = pairI[c - n * W]!;
    const j = pairJ[c - n * W]!;
    const at = t0[i]!.gt(t0[j]!) ? t0[i]! : t0[j]!;
    const hi = at.minus(t0[i]!);
    const hj = at.minus(t0[j]!);
    const f = {
      x: p[i]!.x.plus(hi.times(v[i]!.x)).minus(p[j]!.x.plus(hj.times(v[j]!.x))),
      y: p[i]!.y.plus(hi.times(v[i]!.y)).minus(p[j]!.y.plus(hj.times(v[j]!.y))),
    };
    const w = { x: v[i]!.x.minus(v[j]!.x), y: v[i]!.y.minus(v[j]!.y) };
    const hit = discEntry(f, w, r[i]!.plus(r[j]!), duration.minus(at));
    return hit && { t: at.plus(hit.t), normal: hit.normal };
  }

  function refresh(c: number): void {
    solved[c] = undefined;
    low[c] = bound(c);
    key[c] = low[c]!;
  }
  for (let c = 0; c < count; c++) refresh(c);

  /** The next contact: the least key, solving candidates exactly until the least is solved. */
  function next(): number {
    for (;;) {
      let best = -1;
      let bestKey = Infinity;
      for (let c = 0; c < count; c++) {
        if (key[c]! < bestKey) {
          bestKey = key[c]!;
          best = c;
        }
      }
      if (best < 0) return -1;
      if (solved[best] === undefined) {
        const s = solve(best);
        solved[best] = s;
        key[best] = s === null ? Infinity : s.t.toNumber();
        continue;
      }
      // Solved and least: settle near-ties (within 4 ulp of its time) exactly.
      const win = bestKey + 4 * Number.EPSILON * (Math.abs(bestKey) + 1e-300);
      let again = false;
      for (let c = 0; c < count; c++) {
        if (key[c]! <= win && solved[c] === undefined) {
          const s = solve(c);
          solved[c] = s;
          key[c] = s === null ? Infinity : s.t.toNumber();
          again = true;
        }
      }
      if (again) continue;
      let pick = best;
      for (let c = 0; c < count; c++) {
        if (c !== pick && key[c]! <= win && solved[c]!.t.lt(solved[pick]!.t)) pick = c;
      }
      return pick;
    }
  }

  const events: TruthEvent[] = [];
  // Twice the kinetic energy, Σ|v|², kept exactly and halved when read.
  let energy = new D(0);
  for (const u of v) energy = energy.plus(u.x.times(u.x).plus(u.y.times(u.y)));
  const energies: number[] = [energy.toNumber() / 2];
  let until = scene.duration;
  let complete = true;
  const moveTo = (i: number, t: Dec): void => {
    const h = t.minus(t0[i]!);
    p[i] = { x: p[i]!.x.plus(h.times(v[i]!.x)), y: p[i]!.y.plus(h.times(v[i]!.y)) };
    t0[i] = t;
  };
  const truthSoFar: Truth = {
    digits,
    events,
    tracks,
    radii: rn,
    energies,
    get until() {
      return until;
    },
    get complete() {
      return complete;
    },
  };
  const speedSq = (u: DVec): Dec => u.x.times(u.x).plus(u.y.times(u.y));
  let done = false;
  function step(): TruthEvent | null {
    if (done) return null;
    const c = next();
    if (c < 0) {
      done = true;
      return null;
    }
    if (events.length >= maxEvents) {
      complete = false;
      until = key[c]!;
      done = true;
      return null;
    }
    const hit = solved[c]!;
    const nrm = hit.normal;
    let i: number;
    let j = -1;
    let wall = -1;
    if (c < n * W) {
      i = (c / W) | 0;
      wall = c - i * W;
      moveTo(i, hit.t);
      const k = eWall.times(v[i]!.x.times(nrm.x).plus(v[i]!.y.times(nrm.y)));
      energy = energy.minus(speedSq(v[i]!));
      v[i] = { x: v[i]!.x.minus(k.times(nrm.x)), y: v[i]!.y.minus(k.times(nrm.y)) };
      energy = energy.plus(speedSq(v[i]!));
    } else {
      i = pairI[c - n * W]!;
      j = pairJ[c - n * W]!;
      moveTo(i, hit.t);
      moveTo(j, hit.t);
      const vn = v[i]!.x.minus(v[j]!.x).times(nrm.x).plus(v[i]!.y.minus(v[j]!.y).times(nrm.y));
      const k = eBall.times(vn);
      energy = energy.minus(speedSq(v[i]!)).minus(speedSq(v[j]!));
      v[i] = { x: v[i]!.x.minus(k.times(nrm.x)), y: v[i]!.y.minus(k.times(nrm.y)) };
      v[j] = { x: v[j]!.x.plus(k.times(nrm.x)), y: v[j]!.y.plus(k.times(nrm.y)) };
      energy = energy.plus(speedSq(v[i]!)).plus(speedSq(v[j]!));
    }
    record(i);
    if (j >= 0) record(j);
    events.push({ time: hit.t.toNumber(), i, j, wall });
    energies.push(energy.toNumber() / 2);
    for (const d of byBall[i]!) refresh(d);
    if (j >= 0) for (const d of byBall[j]!) refresh(d);
    // The pair that just bounced now separates (v'·n = −e·v·n ≥ 0), and a ball leaving a convex
    // capsule or another ball in free flight never meets it again: no solve needed.
    solved[c] = null;
    key[c] = Infinity;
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
