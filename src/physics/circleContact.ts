/**
 * The circle–circle time of impact on plain numbers, shared by sweep.ts (rayEntersCircle for
 * every round end and sweepCircles) and the event loop (circlesContact, events.ts).
 */
import { ddDiscriminant } from './doubleDouble';
import { BROAD_PHASE_MARGIN, NEAR_TANGENT_RATIO, SQUARED_LENGTH_FLOOR } from './tolerance';

/**
 * The time t ∈ [0, 1] at which a point p moving by ma first enters the circle about q of radius
 * R = ra + rb, itself moving by mb (so the relative motion is m = ma − mb); Infinity when it does
 * not enter while approaching. The caller has found p outside (c > 0 below) by the same
 * expression, so "inside" is decided one way only.
 *
 * Solve |f + t·m|² = R² with f = p − q: (m·m)t² + 2(f·m)t + (f·f − R²) = 0. With h = f·m the
 * first root is t = (−h − √D) / (m·m), computed as c / (−h + √D) with c = f·f − R² to avoid
 * cancellation (Numerical Recipes §5.6). The discriminant D = h² − (m·m)c is the difference of two
 * nearly equal numbers at a graze (the textbook form loses the graze once its depth is below
 * ε·|f|²/R); by Lagrange's identity it equals |m|²R² − cross(f, m)², whose error is relative to
 * |m|²R·|f| instead, and when even that is too coarse (|D| < NEAR_TANGENT_RATIO·cross²) it is
 * recomputed in double-double from the raw inputs (ddDiscriminant). h ≥ 0 means the distance is
 * not decreasing (moving away): no hit. D < 0 is a miss; D = 0 is a tangent touch, which slides
 * and is no hit, except for R = 0, where it is the point meeting the point head-on.
 */
export function rayEntersCircle(
  px: number,
  py: number,
  qx: number,
  qy: number,
  max: number,
  may: number,
  mbx: number,
  mby: number,
  ra: number,
  rb: number,
): number {
  const io = rayScratch;
  io.ax = px;
  io.ay = py;
  io.bx = qx;
  io.by = qy;
  io.max = max;
  io.may = may;
  io.mbx = mbx;
  io.mby = mby;
  io.ra = ra;
  io.rb = rb;
  enterTime(io);
  return io.t;
}

/**
 * rayEntersCircle on the fields of `io` (a at ax, ay moving by max, may; b likewise; radii ra,
 * rb), its time into io.t: the event loop's form, whose doubles are never the arguments of a
 * call (a call the engine does not inline boxes each one into a new heap number).
 */
export function enterTime(io: CircleContact): void {
  const px = io.ax;
  const py = io.ay;
  const qx = io.bx;
  const qy = io.by;
  const mx = io.max - io.mbx;
  const my = io.may - io.mby;
  const fx = px - qx;
  const fy = py - qy;
  const h = fx * mx + fy * my;
  io.t = Infinity;
  if (h >= 0) return;
  const R = io.ra + io.rb;
  const c = fx * fx + fy * fy - R * R;
  if (c <= 0) {
    io.t = 0; // touching to within rounding (the caller's own test said not), approaching
    return;
  }
  const cr = fx * my - fy * mx;
  let disc = (mx * mx + my * my) * (R * R) - cr * cr;
  if (R === 0 || !(Math.abs(disc) >= NEAR_TANGENT_RATIO * (cr * cr))) {
    nearTangent(io);
    disc = io.disc;
  }
  if (disc < 0 || (disc === 0 && R > 0)) return;
  const t = c / (-h + Math.sqrt(disc));
  if (!(t > 1)) io.t = t;
}

/**
 * ddDiscriminant of io's inputs, into io.disc. Read back from a field, enterTime's `disc` stays
 * an unboxed double: merged with a call's result, it was boxed into a new heap number on every
 * call that got that far (16 bytes per candidate pair, most of the world's garbage), the call
 * itself being rare.
 */
function nearTangent(io: CircleContact): void {
  io.disc = ddDiscriminant(
    io.ax,
    io.ay,
    io.bx,
    io.by,
    io.max,
    io.may,
    io.mbx,
    io.mby,
    io.ra,
    io.rb,
  );
}

/**
 * True only when circlesContact (below) is certain to return −1 for f = a − b, relative motion
 * u = ma − mb and R = ra + rb, each computed by the caller exactly as circlesContact computes
 * them (so the same bits): apart now (|f|² − R² > 0, circlesContact's "not touching") and
 * moving apart (f·u ≥ 0, rayEntersCircle's "no hit"); or apart by more than the relative motion
 * can close, |f| > R + |u|, since |f + t·u| ≥ |f| − t·|u| for t in [0, 1]. That second bound
 * carries a margin (BROAD_PHASE_MARGIN relative, far above the few ulp of these sums, and
 * SQUARED_LENGTH_FLOOR absolute for squares that underflow; tolerance.ts), so round-off can
 * only make it keep a pair, never drop one that touches. The event loop's broad phase: it replaced a bound on |va| + |vb| by Math.hypot,
 * which boxes its arguments and was slower than this whole test.
 */
export function cannotTouch(fx: number, fy: number, ux: number, uy: number, R: number): boolean {
  const ff = fx * fx + fy * fy;
  if (!(ff - R * R > 0)) return false;
  if (fx * ux + fy * uy >= 0) return true;
  const reach =
    (R + Math.sqrt(ux * ux + uy * uy)) * (1 + BROAD_PHASE_MARGIN) + SQUARED_LENGTH_FLOOR;
  return ff > reach * reach;
}

/**
 * circlesContact's inputs and outputs, fields of one object: a call with ten double arguments
 * would box each into a heap number wherever the engine does not inline it (a pair test at
 * every candidate of every prediction, the event loop's hottest call), and field reads and
 * writes of an object kept for the purpose allocate nothing.
 */
export type CircleContact = {
  ax: number;
  ay: number;
  ra: number;
  max: number;
  may: number;
  bx: number;
  by: number;
  rb: number;
  mbx: number;
  mby: number;
  /** Out: the time of the touch, the normal (b → a) and the point on b then. */
  t: number;
  nx: number;
  ny: number;
  px: number;
  py: number;
  /** Scratch: the near-tangent discriminant (enterTime). */
  disc: number;
};

export function newCircleContact(): CircleContact {
  return {
    ax: 0,
    ay: 0,
    ra: 0,
    max: 0,
    may: 0,
    bx: 0,
    by: 0,
    rb: 0,
    mbx: 0,
    mby: 0,
    t: 0,
    nx: 0,
    ny: 0,
    px: 0,
    py: 0,
    disc: 0,
  };
}

/**
 * sweepCircles' maths on plain numbers (inputs checked) for the event loop, without its four
 * objects per pair: true when circle a (centre, radius, motion: the ax … may fields of `io`)
 * touches circle b (bx … mby), with the time t ∈ [0, 1] of the first touch, the normal and the
 * point on b in io (a boolean and fields, so no double is boxed to return it); the operations
 * of sweepCircles (unitOrNull written out), so the same bits.
 * Two radius-0 balls at exactly the same point are no contact: points have no inside, so
 * coincident points are parting whichever way they move (they meet head-on only, and are then
 * coincident just after their bounce, which would otherwise repeat at t = 0 for ever).
 */
export function circlesContact(io: CircleContact): boolean {
  const ax = io.ax;
  const ay = io.ay;
  const ra = io.ra;
  const max = io.max;
  const may = io.may;
  const bx = io.bx;
  const by = io.by;
  const rb = io.rb;
  const mbx = io.mbx;
  const mby = io.mby;
  const out = io;
  const mx = max - mbx;
  const my = may - mby;
  const R = ra + rb;
  const fx = ax - bx;
  const fy = ay - by;
  let t: number;
  let ux: number;
  let uy: number;
  const touching = fx * fx + fy * fy - R * R <= 0;
  if (touching) {
    // Starting touched or overlapped: a hit at t = 0 only if approaching.
    if (fx !== 0 || fy !== 0) {
      ux = fx;
      uy = fy;
    } else {
      if (R === 0) return false;
      ux = -mx;
      uy = -my;
    }
    t = 0;
  } else {
    enterTime(io);
    t = io.t;
    if (t === Infinity) return false;
    if (R > 0) {
      ux = fx + t * mx;
      uy = fy + t * my;
    } else {
      ux = -mx;
      uy = -my;
    }
  }
  // unitOrNull(ux, uy): scaled by the larger component first, so no overflow or underflow.
  // One of sx, sy is then ±1 exactly, so the length is √(sx² + sy²) in [1, √2], correctly
  // rounded by IEEE 754 in every engine: the value V8's Math.hypot gives here (its Kahan sum
  // of two squares, the first compensation 0, then ×1), without hypot's boxed arguments.
  const m = Math.max(Math.abs(ux), Math.abs(uy));
  if (m === 0 || !Number.isFinite(m)) return false;
  const sx = ux / m;
  const sy = uy / m;
  const len = Math.sqrt(sx * sx + sy * sy);
  const nx = sx / len;
  const ny = sy / len;
  if (touching && nx * mx + ny * my >= 0) return false;
  const px = bx + t * mbx;
  const py = by + t * mby;
  out.nx = nx;
  out.ny = ny;
  out.px = px + nx * rb;
  out.py = py + ny * rb;
  out.t = t;
  return true;
}

const rayScratch: CircleContact = newCircleContact();
