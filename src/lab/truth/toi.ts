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

/** A wall, with the exact quantities every solve needs (d = b − a, |d|², |d|, the unit left normal). */
export type ExactWall = Readonly<{ a: DVec; b: DVec; d: DVec; dd: Dec; len: Dec; left: DVec }>;

/**
 * The first t ∈ [0, horizon] at which the centre p + t·v enters the disc of radius R about the
 * origin (p is relative to the disc's centre, v the relative velocity), approaching; null if none.
 * |p + t v|² = R² is A t² + 2B t + C = 0 with A = v·v, B = p·v, C = p·p − R². Approaching needs
 * B < 0. The entry is the smaller root, t = (−B − √(B² − AC)) / A, written C / (−B + √(B² − AC)),
 * which keeps t ≥ 0 exact when C = 0. B² − AC cancels at a graze, losing 2·log10(|p| / R)
 * digits: at 40 digits that leaves 28 for a graze from 1e6 radii away, the farthest the tests
 * go (the lab's scenes are under 300 radii across), against the 12 a 1e-12 answer needs.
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
    const n = side > 0 ? w.left : { x: w.left.x.neg(), y: w.left.y.neg() };
    const vn = ddot(n, v);
    if (!vn.isNeg() || vn.isZero()) return null;
    return { t: r.times(0), normal: n };
  }
  if (sd.abs().gt(rl)) {
    const side = sd.isPos() ? 1 : -1;
    if (sv.times(side).isNeg() && !sv.isZero()) {
      const t = rl.times(side).minus(sd).div(sv);
      if (t.lte(horizon)) {
        const u = ddot({ x: f.x.plus(t.times(v.x)), y: f.y.plus(t.times(v.y)) }, w.d);
        if (!u.isNeg() && u.lte(w.dd)) {
          return { t, normal: side > 0 ? w.left : { x: w.left.x.neg(), y: w.left.y.neg() } };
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
 * A lower bound on the time a centre at f (relative to a disc's centre), moving at w, enters the
 * disc of radius R; Infinity when it certainly does not. In doubles: with B = f·w < 0 needed, the
 * miss is certain when the discriminant B² − (w·w)(f·f − R²) is below −BOUND_MARGIN·B², and a hit
 * with D > BOUND_MARGIN·B² has its root (−B − √D)/(w·w) good to ~1e-15 relative, taken less a
 * 1e-9 margin. In between (a graze) the entry lies in the last R/|w| before the closest approach
 * −B/(w·w), so that window's start is the bound.
 */
export function discLowerBound(fx: number, fy: number, wx: number, wy: number, R: number): number {
  const B = fx * wx + fy * wy;
  const C = fx * fx + fy * fy - R * R;
  if (C <= BOUND_MARGIN * (R * R + fx * fx + fy * fy)) return 0; // touching, or nearly: solve it
  if (B >= 0) return Infinity;
  const A = wx * wx + wy * wy;
  const disc = B * B - A * C;
  if (disc < -BOUND_MARGIN * B * B) return Infinity;
  if (disc > BOUND_MARGIN * B * B) {
    const t = C / (-B + Math.sqrt(disc));
    return Math.max(0, t * (1 - BOUND_MARGIN));
  }
  return Math.max(0, -B / A - R / Math.sqrt(A)) * (1 - BOUND_MARGIN);
}

/**
 * A lower bound on when a ball at p moving at v first touches segment a–b, or Infinity when it
 * certainly cannot: the least of the bounds for its band crossing and its two end discs
 * (discLowerBound). The band crossing t = (±r|d| − cross(d, p − a)) / cross(d, v) is taken as
 * the bound when it lands well inside [0, 1] in u (then it is the entry, to round-off) and is
 * dropped when it lands well outside (then a disc is entered first, or nothing); near an end of
 * the band, or for a motion nearly parallel to the wall, the bound is the distance bound
 * (gap / speed: the centre cannot close the gap faster than it moves). Margins of 1e-9 make
 * every bound safe against the doubles' round-off (~1e-15 relative).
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
  const fx = px - ax;
  const fy = py - ay;
  const speed = Math.hypot(vx, vy);
  if (speed === 0) return Infinity;
  const len = Math.sqrt(dd);
  const sd = dx * fy - dy * fx;
  const sv = dx * vy - dy * vx;
  const rl = r * len;
  let band = Infinity;
  if (dd > 0) {
    const u0 = (fx * dx + fy * dy) / dd;
    if (Math.abs(Math.abs(sd) - rl) <= BOUND_MARGIN * (Math.abs(sd) + rl + len)) {
      if (u0 > -BOUND_MARGIN && u0 < 1 + BOUND_MARGIN) return 0; // touching the band: solve it
    } else if (Math.abs(sd) > rl) {
      const side = sd > 0 ? 1 : -1;
      if (sv * side < -BOUND_MARGIN * len * speed) {
        const t = (side * rl - sd) / sv;
        const u = ((fx + t * vx) * dx + (fy + t * vy) * dy) / dd;
        const slack = BOUND_MARGIN * (1 + (speed * t) / len);
        if (u > slack && u < 1 - slack) return Math.max(0, t * (1 - BOUND_MARGIN));
        if (u > -slack && u < 1 + slack) band = distanceBound();
      } else if (sv * side < 0) band = distanceBound();
    }
  }
  const ta = discLowerBound(fx, fy, vx, vy, r);
  const tb = discLowerBound(px - bx, py - by, vx, vy, r);
  return Math.min(band, ta, tb);

  function distanceBound(): number {
    let u = dd > 0 ? (fx * dx + fy * dy) / dd : 0;
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    const dist = Math.hypot(px - (ax + u * dx), py - (ay + u * dy));
    return Math.max(0, (dist - r - BOUND_MARGIN * (dist + r + 1)) / speed);
  }
}

/** The same for two balls: relative position f, relative velocity w, R = r_i + r_j. */
export function pairLowerBound(fx: number, fy: number, wx: number, wy: number, R: number): number {
  return discLowerBound(fx, fy, wx, wy, R);
}
