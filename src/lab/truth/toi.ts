/**
 * The truth's times of impact, solved in arbitrary precision by its own formulas (none of them
 * shared with src/physics/sweep.ts, which uses a different route: a broad phase, a unit
 * direction and the stable quadratic root in doubles), plus cheap double-precision lower bounds
 * that only decide which exact solves to do first, never what the answer is.
 *
 * A ball's centre moves as p + t·v. It touches wall segment a–b when its distance to the segment
 * is r, i.e. when the centre reaches the capsule {x : dist(x, ab) ≤ r}; it touches ball j when
 * |f + t·w| = R with f = p_i − p_j, w = v_i − v_j, R = r_i + r_j. A touch counts only while
 * approaching (the distance decreasing), which is what lets a ball leave a contact.
 */
import { dcross, ddot, type Dec, type DVec } from './decimal';

export type ExactContact = Readonly<{ t: Dec; normal: DVec }>;

/** A wall, with the exact quantities every solve needs (d = b − a, |d|², |d|). */
export type ExactWall = Readonly<{ a: DVec; b: DVec; d: DVec; dd: Dec; len: Dec }>;

/**
 * The first t ∈ [0, horizon] at which the centre p + t·v enters the disc of radius R about the
 * origin (p is relative to the disc's centre, v the relative velocity), approaching; null if none.
 * |p + t v|² = R² is A t² + 2B t + C = 0 with A = v·v, B = p·v, C = p·p − R². Approaching needs
 * B < 0. The entry is the smaller root, t = (−B − √(B² − AC)) / A, written C / (−B + √(B² − AC)):
 * at 50 digits the textbook form would do too; this one also keeps t ≥ 0 exact when C = 0.
 * A touch at the start (C ≤ 0) while approaching is t = 0. A tangent (B² = AC) slides: no hit,
 * unless R = 0 (a point meeting a point head-on).
 */
export function discEntry(p: DVec, v: DVec, R: Dec, horizon: Dec): ExactContact | null {
  const B = ddot(p, v);
  if (!B.isNeg() || B.isZero()) return null;
  const C = ddot(p, p).minus(R.times(R));
  let t: Dec;
  if (C.isNeg() || C.isZero()) {
    t = C.times(0);
  } else {
    const A = ddot(v, v);
    const disc = B.times(B).minus(A.times(C));
    if (disc.isNeg() || (disc.isZero() && !R.isZero())) return null;
    t = C.div(B.neg().plus(disc.sqrt()));
    if (t.gt(horizon)) return null;
  }
  const at = { x: p.x.plus(t.times(v.x)), y: p.y.plus(t.times(v.y)) };
  const normal = R.isZero()
    ? unitOf({ x: v.x.neg(), y: v.y.neg() })
    : { x: at.x.div(R), y: at.y.div(R) };
  return { t, normal };
}

/** v / |v| in the Decimals' own precision. */
function unitOf(v: DVec): DVec {
  const n = ddot(v, v).sqrt();
  return { x: v.x.div(n), y: v.y.div(n) };
}

/**
 * The first t ∈ [0, horizon] at which a ball (centre p, velocity v, radius r) touches the wall
 * while approaching; null if none. The capsule is convex, so the first touch is the earliest of:
 * entering the band |s| ≤ r through one of its two lines (s = cross(d, x − a) / |d| is the signed
 * distance from the wall's line) at a point whose parameter u = (x − a)·d / |d|² is in [0, 1],
 * or entering one of the two end discs. A band crossing over [0, 1] is the entry itself (every
 * point with |s| > r is outside the capsule), so the discs are solved only when it fails.
 */
export function wallEntry(
  p: DVec,
  v: DVec,
  r: Dec,
  w: ExactWall,
  horizon: Dec,
): ExactContact | null {
  if (w.dd.isZero()) return discEntry({ x: p.x.minus(w.a.x), y: p.y.minus(w.a.y) }, v, r, horizon);
  const f = { x: p.x.minus(w.a.x), y: p.y.minus(w.a.y) };
  const sd = dcross(w.d, f); // s·|d|
  const sv = dcross(w.d, v);
  const rl = r.times(w.len);
  const u0 = ddot(f, w.d);
  // Touching now over the interior: |s| ≤ r with 0 < u < 1 (the ends are the discs' business).
  if (u0.isPos() && !u0.isZero() && u0.lt(w.dd) && sd.abs().lte(rl)) {
    const side = sd.isZero() ? (sv.isPos() ? -1 : 1) : sd.isPos() ? 1 : -1;
    const n = { x: w.d.y.neg().times(side).div(w.len), y: w.d.x.times(side).div(w.len) };
    if (!ddot(n, v).isNeg() || ddot(n, v).isZero()) return null;
    return { t: r.times(0), normal: n };
  }
  if (sd.abs().gt(rl)) {
    const side = sd.isPos() ? 1 : -1;
    if (sv.times(side).isNeg() && !sv.isZero()) {
      const t = rl.times(side).minus(sd).div(sv);
      if (t.lte(horizon)) {
        const u = ddot({ x: f.x.plus(t.times(v.x)), y: f.y.plus(t.times(v.y)) }, w.d);
        if (!u.isNeg() && u.lte(w.dd)) {
          return {
            t,
            normal: { x: w.d.y.neg().times(side).div(w.len), y: w.d.x.times(side).div(w.len) },
          };
        }
      }
    }
  }
  const ea = discEntry(f, v, r, horizon);
  const eb = discEntry({ x: p.x.minus(w.b.x), y: p.y.minus(w.b.y) }, v, r, horizon);
  if (ea === null) return eb;
  if (eb === null) return ea;
  return eb.t.lt(ea.t) ? eb : ea;
}

/** Relative margin of the double-precision bounds below: 1e-9 ≫ their round-off (~1e-15). */
const BOUND_MARGIN = 1e-9;

/**
 * A lower bound, in doubles, on when a ball at p moving at v can first touch segment a–b, or
 * Infinity when it certainly cannot. The centre moves at |v|, so it cannot close the gap
 * dist(p, ab) − r sooner than gap / |v|. And the distance to a convex set along a line is a
 * convex function of t, so once it is increasing (v·(p − q) > 0, q the nearest point) it never
 * decreases: no touch. Margins of 1e-9 make both safe against round-off.
 */
export function wallLowerBound(
  px: number,
  py: number,
  vx: number,
  vy: number,
  r: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const dx = bx - ax;
  const dy = by - ay;
  const dd = dx * dx + dy * dy;
  let u = dd > 0 ? ((px - ax) * dx + (py - ay) * dy) / dd : 0;
  u = u < 0 ? 0 : u > 1 ? 1 : u;
  const ox = px - (ax + u * dx);
  const oy = py - (ay + u * dy);
  const dist = Math.hypot(ox, oy);
  const speed = Math.hypot(vx, vy);
  const gap = dist - r;
  if (gap > BOUND_MARGIN * (dist + r) && vx * ox + vy * oy > BOUND_MARGIN * speed * dist) {
    return Infinity;
  }
  if (speed === 0) return Infinity;
  return Math.max(0, (gap - BOUND_MARGIN * (dist + r + 1)) / speed);
}

/** The same lower bound for two balls: relative position f, relative velocity w, R = r_i + r_j. */
export function pairLowerBound(fx: number, fy: number, wx: number, wy: number, R: number): number {
  const dist = Math.hypot(fx, fy);
  const speed = Math.hypot(wx, wy);
  const gap = dist - R;
  if (gap > BOUND_MARGIN * (dist + R) && wx * fx + wy * fy > BOUND_MARGIN * speed * dist) {
    return Infinity;
  }
  if (speed === 0) return Infinity;
  return Math.max(0, (gap - BOUND_MARGIN * (dist + R + 1)) / speed);
}
