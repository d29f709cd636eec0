/**
 * The first touch of a moving circle with one wall's capsule, on plain numbers and without
 * deciding anything yet: which feature of the capsule is touched first (its face, or the round
 * cap at end a or end b), when, and where. joints.ts then decides the touch (is the cap exposed,
 * is the ball approaching); every swept path and the discrete check use this one function, so
 * a touch is found one way whether the walls come as an array or as a WallIndex.
 *
 * Geometry (Ericson, Real-Time Collision Detection, §5.3.7): the capsule is the segment grown
 * by r; the centre p moving by m enters it either through a flat side (the lines at signed
 * distance ±r from the wall) within the segment's extent, or through one of the two end discs.
 * A line enters a convex set once, so the first of these is the touch.
 */
import { type CircleContact, enterTime, newCircleContact } from './circleContact';
import {
  BROAD_PHASE_MARGIN,
  FACE_END_MARGIN,
  SURFACE_OFFSET,
  TINY_SQUARED_LENGTH,
} from './tolerance';
import { unitOrNull } from './vec2';

/** The feature of a capsule a touch is on. */
export const FACE = 0;
export const END_A = 1;
export const END_B = 2;

/**
 * A touch test's record. In: the circle's centre (px, py), radius r and motion (mx, my), and the
 * wall's ends (ax, ay), (bx, by). Out, written by capsuleTouchNear: t ∈ [0, 1]; the feature; the
 * centre at the touch (cx, cy); for FACE the unit face normal on the centre's side (nx, ny) and
 * the contact point on the wall (qx, qy); for an end, (qx, qy) is that end. Fields, not
 * arguments: a double passed to or returned from a call the engine does not inline is boxed
 * into a new heap number, and this test runs for every wall near every prediction.
 */
export type Touch = {
  px: number;
  py: number;
  r: number;
  mx: number;
  my: number;
  ax: number;
  ay: number;
  bx: number;
  by: number;
  t: number;
  feature: number;
  cx: number;
  cy: number;
  nx: number;
  ny: number;
  qx: number;
  qy: number;
};

export function newTouch(): Touch {
  return {
    px: 0,
    py: 0,
    r: 0,
    mx: 0,
    my: 0,
    ax: 0,
    ay: 0,
    bx: 0,
    by: 0,
    t: 0,
    feature: FACE,
    cx: 0,
    cy: 0,
    nx: 0,
    ny: 0,
    qx: 0,
    qy: 0,
  };
}

/**
 * The first touch of the circle (p, r) moving by m over t ∈ [0, 1] with the capsule of wall
 * (a, b): the inputs and the touch written into `out`; true for a touch (its t in out.t), false
 * for none. Inputs are finite (the callers check).
 *
 * - Starting touched or overlapped (t = 0): beside the face (0 < u0 < 1 with u0 the parameter
 *   of the centre's foot, Ericson §5.1.2) when |s0| ≤ r, s0 the signed distance from the line;
 *   otherwise at the nearer end when |p − e|² − r² ≤ 0, the very expression rayEntersCircle
 *   uses, so each start is decided by one computation only. A centre on the line (s0 = 0) takes
 *   the side it came from, −sign(s_m).
 * - Entering a flat side: s0 + t·s_m = ±r; the touch is on the face when its foot u ∈ [0, 1].
 * - Entering an end disc: rayEntersCircle about a and about b, the earlier.
 * - A flat-side entry just past an end whose disc the path misses (by rounding, or because the
 *   disc of a radius-0 ball is a point) is still the face's, up to FACE_END_MARGIN's λ past the
 *   end (tolerance.ts derives it): so a touch at a joint always belongs to some face or cap.
 * Not approaching is not decided here: a touch at t = 0 while leaving is still reported. With
 * `startOnly` only the start is tested (the discrete check): m then only names, for a centre
 * exactly on the line, the side it came from.
 */
export function capsuleTouch(
  px: number,
  py: number,
  r: number,
  mx: number,
  my: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  out: Touch,
  startOnly = false,
): boolean {
  // Broad phase: the box around the whole swept circle against the segment's box (padded by r
  // and BROAD_PHASE_MARGIN for the round-off of the sums, so no touch is lost). With
  // `startOnly` the motion only names the side a centre on the line came from: the box is the
  // ball's own.
  const bmx = startOnly ? 0 : mx;
  const bmy = startOnly ? 0 : my;
  const pad =
    r + BROAD_PHASE_MARGIN * (Math.abs(px) + Math.abs(py) + Math.abs(bmx) + Math.abs(bmy) + r);
  if (
    (bmx < 0 ? px + bmx : px) - pad > (ax > bx ? ax : bx) ||
    (bmx < 0 ? px : px + bmx) + pad < (ax < bx ? ax : bx) ||
    (bmy < 0 ? py + bmy : py) - pad > (ay > by ? ay : by) ||
    (bmy < 0 ? py : py + bmy) + pad < (ay < by ? ay : by)
  ) {
    return false;
  }
  out.px = px;
  out.py = py;
  out.r = r;
  out.mx = mx;
  out.my = my;
  out.ax = ax;
  out.ay = ay;
  out.bx = bx;
  out.by = by;
  return capsuleTouchNear(out, startOnly);
}

/**
 * capsuleTouch without its broad phase, on the inputs in `out`, for a caller that has rejected
 * the walls whose boxes miss the swept box itself (wallContacts.ts earliestWall, with the same
 * pad): true for a touch, its t in out.t.
 */
export function capsuleTouchNear(out: Touch, startOnly: boolean): boolean {
  const px = out.px;
  const py = out.py;
  const r = out.r;
  const mx = out.mx;
  const my = out.my;
  const ax = out.ax;
  const ay = out.ay;
  const bx = out.bx;
  const by = out.by;
  const dx = bx - ax;
  const dy = by - ay;
  const dd = dx * dx + dy * dy;
  // û = d/|d| (near-subnormal squares take the careful unit vector); s0 = û × (p − a) is the
  // signed distance from the line (positive on the left of a → b), sm its rate along m.
  let ux = 0;
  let uy = 0;
  let s0 = 0;
  let sm = 0;
  if (dd > 0) {
    const unit = dd > TINY_SQUARED_LENGTH ? null : unitOrNull(dx, dy)!;
    const len = Math.sqrt(dd);
    ux = unit ? unit.x : dx / len;
    uy = unit ? unit.y : dy / len;
    s0 = ux * (py - ay) - uy * (px - ax);
    sm = ux * my - uy * mx;
  }

  const u0 = dd > 0 ? ((px - ax) * dx + (py - ay) * dy) / dd : 0;
  if (u0 > 0 && u0 < 1) {
    if (Math.abs(s0) <= r) {
      const side = s0 > 0 ? 1 : s0 < 0 ? -1 : sm > 0 ? -1 : 1;
      return face(out, 0, px, py, -side * uy, side * ux, ax + u0 * dx, ay + u0 * dy);
    }
  } else {
    const atA = u0 <= 0;
    const ex = atA ? ax : bx;
    const ey = atA ? ay : by;
    const fx = px - ex;
    const fy = py - ey;
    if (fx * fx + fy * fy - r * r <= 0) return end(out, 0, atA ? END_A : END_B, px, py, ex, ey);
  }
  if (startOnly) return false;

  // The flat side the centre is outside of, and where (along the wall) it would be crossed.
  let tFace = -1;
  let uFace = 0;
  let sideFace = 0;
  if (dd > 0 && Math.abs(s0) > r) {
    const side = s0 > 0 ? 1 : -1;
    if (sm * side < 0) {
      const t = (side * r - s0) / sm;
      if (t <= 1) {
        const hx = px + t * mx;
        const hy = py + t * my;
        const u = ((hx - ax) * dx + (hy - ay) * dy) / dd;
        if (u >= 0 && u <= 1) {
          return face(out, t, hx, hy, -side * uy, side * ux, ax + u * dx, ay + u * dy);
        }
        tFace = t;
        uFace = u;
        sideFace = side;
      }
    }
  }

  // The end discs: the first entry into the capsule is the earlier entry into either
  // (rayEntersCircle's maths on a record: enterTime).
  const ray = rayScratch;
  ray.ax = px;
  ray.ay = py;
  ray.max = mx;
  ray.may = my;
  ray.mbx = 0;
  ray.mby = 0;
  ray.ra = r;
  ray.rb = 0;
  ray.bx = ax;
  ray.by = ay;
  enterTime(ray);
  const ta = ray.t;
  let tb = Infinity;
  if (dd > 0) {
    ray.bx = bx;
    ray.by = by;
    enterTime(ray);
    tb = ray.t;
  }
  if (tFace >= 0) {
    // Past the end by |u|·|d| (or (u − 1)·|d|) while that end's disc is missed, or the ball is
    // a point (its "disc" is the end point itself, met only by a path through it, which in
    // real numbers crosses the face at its very end): the face's, within λ (FACE_END_MARGIN,
    // tolerance.ts).
    const over = (uFace < 0 ? -uFace : uFace - 1) * Math.sqrt(dd);
    const M = Math.abs(mx) + Math.abs(my);
    const S =
      Math.abs(px) + Math.abs(py) + Math.abs(ax) + Math.abs(ay) + Math.abs(bx) + Math.abs(by);
    const D = Math.abs(px - ax) + Math.abs(py - ay);
    const lambda = FACE_END_MARGIN * (S + M + (D + r + tFace * M) * (M / Math.abs(sm)));
    const missed = (uFace < 0 ? ta : tb) === Infinity || isPoint(r, S);
    if (missed && over <= lambda) {
      const qx = uFace < 0 ? ax : bx;
      const qy = uFace < 0 ? ay : by;
      return face(
        out,
        tFace,
        px + tFace * mx,
        py + tFace * my,
        -sideFace * uy,
        sideFace * ux,
        qx,
        qy,
      );
    }
  }
  const t = ta <= tb ? ta : tb;
  if (t === Infinity) return false;
  const atA = ta <= tb;
  return end(out, t, atA ? END_A : END_B, px + t * mx, py + t * my, atA ? ax : bx, atA ? ay : by);
}

/**
 * A ball too small for its cap to have a direction: r at or below the rounding of the side test
 * at these coordinates (SURFACE_OFFSET of the sizes S; tolerance.ts), radius 0 included. Its
 * touch of a wall's end has no normal of its own: the face's (just past the end) or, head-on,
 * −m (joints.ts).
 */
export function isPoint(r: number, S: number): boolean {
  return r <= SURFACE_OFFSET * S;
}

function face(
  out: Touch,
  t: number,
  cx: number,
  cy: number,
  nx: number,
  ny: number,
  qx: number,
  qy: number,
): boolean {
  out.t = t;
  out.feature = FACE;
  out.cx = cx;
  out.cy = cy;
  out.nx = nx;
  out.ny = ny;
  out.qx = qx;
  out.qy = qy;
  return true;
}

function end(
  out: Touch,
  t: number,
  feature: number,
  cx: number,
  cy: number,
  qx: number,
  qy: number,
): boolean {
  out.t = t;
  out.feature = feature;
  out.cx = cx;
  out.cy = cy;
  out.nx = 0;
  out.ny = 0;
  out.qx = qx;
  out.qy = qy;
  return true;
}

const rayScratch: CircleContact = newCircleContact();
