/**
 * The state of a truth solve (solve.ts): the balls, exact and as doubles, and the candidate
 * contacts with their double-precision lower bounds, solved exactly only when they come first.
 */
import { exactly, exactVec, exactWall, type decimalAt, type Dec, type DVec } from './decimal';
import type { Track, TruthScene } from './model';
import { discEntry, pairLowerBound, wallEntry, wallLowerBound, type ExactWall } from './toi';

/** Splits a Decimal into the double nearest it and the double nearest the rest. */
function split(D: Decimal, x: Dec): [number, number] {
  const hi = x.toNumber();
  return [hi, x.minus(exactly(D, hi)).toNumber()];
}

export type Decimal = ReturnType<typeof decimalAt>;
export type Hit = { t: Dec; normal: DVec };

/**
 * The balls as the solve holds them: position p at the ball's own time t0 and velocity v, exact,
 * with doubles of them (tn, pxn, …) for the lower bounds, and each ball's track so far.
 */
export type Balls = Readonly<{
  D: Decimal;
  n: number;
  t0: Dec[];
  p: DVec[];
  v: DVec[];
  r: Dec[];
  tn: Float64Array;
  pxn: Float64Array;
  pyn: Float64Array;
  vxn: Float64Array;
  vyn: Float64Array;
  rn: number[];
  tracks: Track[];
}>;

export function ballsOf(D: Decimal, scene: TruthScene): Balls {
  const n = scene.balls.length;
  const balls: Balls = {
    D,
    n,
    t0: scene.balls.map(() => new D(0)),
    p: scene.balls.map((b) => exactVec(D, b.position)),
    v: scene.balls.map((b) => exactVec(D, b.velocity)),
    r: scene.balls.map((b) => exactly(D, b.radius)),
    tn: new Float64Array(n),
    pxn: new Float64Array(n),
    pyn: new Float64Array(n),
    vxn: new Float64Array(n),
    vyn: new Float64Array(n),
    rn: scene.balls.map((b) => b.radius),
    tracks: scene.balls.map(() => ({
      tHi: [],
      tLo: [],
      xHi: [],
      xLo: [],
      yHi: [],
      yLo: [],
      vx: [],
      vy: [],
    })),
  };
  for (let i = 0; i < n; i++) record(balls, i);
  return balls;
}

/** Ball i's state now as the doubles the bounds use, and as the next piece of its track. */
export function record(b: Balls, i: number): void {
  const tr = b.tracks[i]!;
  const [th, tl] = split(b.D, b.t0[i]!);
  const [xh, xl] = split(b.D, b.p[i]!.x);
  const [yh, yl] = split(b.D, b.p[i]!.y);
  b.tn[i] = th;
  b.pxn[i] = xh;
  b.pyn[i] = yh;
  b.vxn[i] = b.v[i]!.x.toNumber();
  b.vyn[i] = b.v[i]!.y.toNumber();
  tr.tHi.push(th);
  tr.tLo.push(tl);
  tr.xHi.push(xh);
  tr.xLo.push(xl);
  tr.yHi.push(yh);
  tr.yLo.push(yl);
  tr.vx.push(b.vxn[i]!);
  tr.vy.push(b.vyn[i]!);
}

/** Ball i moved, in exact arithmetic, to time t along its straight piece. */
export function moveTo(b: Balls, i: number, t: Dec): void {
  const h = t.minus(b.t0[i]!);
  b.p[i] = { x: b.p[i]!.x.plus(h.times(b.v[i]!.x)), y: b.p[i]!.y.plus(h.times(b.v[i]!.y)) };
  b.t0[i] = t;
}

/**
 * The candidate contacts: ball i with wall w at c = i·W + w, then the pairs i < j at n·W + k.
 * `low` is a candidate's double-precision lower bound on its time, `key` the time it is ordered
 * by (the bound until it is solved exactly, then the exact time's double), `solved` its exact
 * contact (undefined: not solved since the last refresh; null: none before the end).
 */
export type Candidates = Readonly<{
  W: number;
  walls: readonly ExactWall[];
  plainWalls: TruthScene['walls'];
  duration: Dec;
  end: number;
  pairI: number[];
  pairJ: number[];
  count: number;
  low: Float64Array;
  key: Float64Array;
  solved: (Hit | null | undefined)[];
  byBall: number[][];
}>;

export function candidatesOf(D: Decimal, scene: TruthScene, n: number): Candidates {
  const W = scene.walls.length;
  const pairI: number[] = [];
  const pairJ: number[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      pairI.push(i);
      pairJ.push(j);
    }
  }
  const count = n * W + pairI.length;
  const byBall: number[][] = scene.balls.map(() => []);
  for (let i = 0; i < n; i++) for (let w = 0; w < W; w++) byBall[i]!.push(i * W + w);
  pairI.forEach((i, k) => {
    byBall[i]!.push(n * W + k);
    byBall[pairJ[k]!]!.push(n * W + k);
  });
  return {
    W,
    walls: scene.walls.map((w) => exactWall(D, w)),
    plainWalls: scene.walls,
    duration: exactly(D, scene.duration),
    end: scene.duration,
    pairI,
    pairJ,
    count,
    low: new Float64Array(count),
    key: new Float64Array(count),
    solved: new Array<Hit | null | undefined>(count),
    byBall,
  };
}

/** Candidate c's lower bound on its time, in doubles (toi.ts); Infinity past the end. */
function bound(b: Balls, q: Candidates, c: number): number {
  const { n, tn, pxn, pyn, vxn, vyn, rn } = b;
  const W = q.W;
  let at: number;
  let tau: number;
  if (c < n * W) {
    const i = (c / W) | 0;
    const w = q.plainWalls[c - i * W]!;
    at = tn[i]!;
    tau = wallLowerBound(pxn[i]!, pyn[i]!, vxn[i]!, vyn[i]!, rn[i]!, w.a.x, w.a.y, w.b.x, w.b.y);
  } else {
    const i = q.pairI[c - n * W]!;
    const j = q.pairJ[c - n * W]!;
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
  return t > q.end ? Infinity : t;
}

/** Candidate c's contact, solved exactly (toi.ts), or null if there is none before the end. */
function solveExactly(b: Balls, q: Candidates, c: number): Hit | null {
  const { n, t0, p, v, r } = b;
  const W = q.W;
  if (c < n * W) {
    const i = (c / W) | 0;
    const hit = wallEntry(p[i]!, v[i]!, r[i]!, q.walls[c - i * W]!, q.duration.minus(t0[i]!));
    return hit && { t: t0[i]!.plus(hit.t), normal: hit.normal };
  }
  const i = q.pairI[c - n * W]!;
  const j = q.pairJ[c - n * W]!;
  const at = t0[i]!.gt(t0[j]!) ? t0[i]! : t0[j]!;
  const hi = at.minus(t0[i]!);
  const hj = at.minus(t0[j]!);
  const f = {
    x: p[i]!.x.plus(hi.times(v[i]!.x)).minus(p[j]!.x.plus(hj.times(v[j]!.x))),
    y: p[i]!.y.plus(hi.times(v[i]!.y)).minus(p[j]!.y.plus(hj.times(v[j]!.y))),
  };
  const w = { x: v[i]!.x.minus(v[j]!.x), y: v[i]!.y.minus(v[j]!.y) };
  const hit = discEntry(f, w, r[i]!.plus(r[j]!), q.duration.minus(at));
  return hit && { t: at.plus(hit.t), normal: hit.normal };
}

export function refresh(b: Balls, q: Candidates, c: number): void {
  q.solved[c] = undefined;
  q.low[c] = bound(b, q, c);
  q.key[c] = q.low[c]!;
}

function solveInto(b: Balls, q: Candidates, c: number): void {
  const s = solveExactly(b, q, c);
  q.solved[c] = s;
  q.key[c] = s === null ? Infinity : s.t.toNumber();
}

/** The next contact: the least key, solving candidates exactly until the least is solved. */
export function nextContact(b: Balls, q: Candidates): number {
  const { count, key, solved } = q;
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
      solveInto(b, q, best);
      continue;
    }
    // Solved and least: settle near-ties (within 4 ulp of its time) exactly.
    const win = bestKey + 4 * Number.EPSILON * (Math.abs(bestKey) + 1e-300);
    let again = false;
    for (let c = 0; c < count; c++) {
      if (key[c]! <= win && solved[c] === undefined) {
        solveInto(b, q, c);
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
