/**
 * Swept (continuous) tests: the first moment t ∈ [0, 1] at which a moving circle touches a
 * shape. Conventions, relied on everywhere:
 * - the circle's centre moves from `center` to `center + motion` as t goes from 0 to 1;
 * - `point` lies on the shape (for sweepCircles, on circle b) at the moment of touch;
 * - `normal` is unit length and points from the shape toward the circle's centre;
 * - a touch at which the circle is not approaching (relative motion · normal ≥ 0) is no hit, so
 *   a circle that starts touching or overlapping and moves away, or slides along, is not hit
 *   again (this is what stops balls sticking); one that starts overlapping and approaches gets
 *   t = 0.
 *
 * The trick for all three (Ericson, Real-Time Collision Detection, §5.3.7 and §5.5.7): grow the
 * shape by the radius (its Minkowski sum with the circle) and shoot the centre as a ray at it.
 * A segment grows into a capsule, a box into a rounded box, a circle into a bigger circle.
 */
import { closestPointOnAabb } from './closest';
import type { Aabb, Circle, Segment } from './shapes';
import { type Vec2, unitOrNull } from './vec2';

/** A time of impact: when (t ∈ [0, 1] of the motion), where (on the shape) and which way (unit, shape → circle). */
export type Hit = Readonly<{ t: number; point: Vec2; normal: Vec2 }>;

/**
 * The time t ∈ [0, 1] at which a point p moving by m first enters the circle (c, R), for p
 * outside it; Infinity when it does not enter while approaching.
 * Solve |f + t·m|² = R² with f = p − c: (m·m)t² + 2(f·m)t + (f·f − R²) = 0. With the half
 * coefficient h = f·m, the first root is t = (−h − √(h² − (m·m)(f·f − R²))) / (m·m), computed as
 * (f·f − R²) / (−h + √disc) to avoid cancellation (Numerical Recipes §5.6). h ≥ 0 means the
 * distance is not decreasing (moving away), and disc ≤ 0 means a miss or a graze (a tangent touch,
 * not approaching): neither is a hit.
 */
function rayEntersCircle(
  px: number,
  py: number,
  mx: number,
  my: number,
  cx: number,
  cy: number,
  radius: number,
): number {
  const fx = px - cx;
  const fy = py - cy;
  const h = fx * mx + fy * my;
  if (h >= 0) return Infinity;
  const mm = mx * mx + my * my;
  const c = fx * fx + fy * fy - radius * radius;
  const disc = h * h - mm * c;
  if (disc <= 0) return Infinity;
  const t = c / (-h + Math.sqrt(disc));
  if (t > 1) return Infinity;
  return t > 0 ? t : 0;
}

/**
 * The first touch of a circle moving by `motion` with segment s, treated as a capsule (round
 * ends, so a hit near an end gets the normal from that end to the centre). A zero-length segment
 * is a point. Null when nothing is touched in [0, 1] while approaching.
 */
export function sweepCircleSegment(c: Circle, motion: Vec2, s: Segment): Hit | null {
  const r = c.radius;
  const px = c.center.x;
  const py = c.center.y;
  const mx = motion.x;
  const my = motion.y;
  const ax = s.a.x;
  const ay = s.a.y;
  const bx = s.b.x;
  const by = s.b.y;

  // Broad phase: the box around the whole swept circle against the segment's box. Disjoint
  // boxes cannot touch, and most walls are far from a ball, so this skips them in four
  // comparisons. `pad` is r plus a margin for the round-off of the sums, so no touch is lost.
  const pad = r + 1e-12 * (Math.abs(px) + Math.abs(py) + Math.abs(mx) + Math.abs(my) + r);
  if (
    (mx < 0 ? px + mx : px) - pad > (ax > bx ? ax : bx) ||
    (mx < 0 ? px : px + mx) + pad < (ax < bx ? ax : bx) ||
    (my < 0 ? py + my : py) - pad > (ay > by ? ay : by) ||
    (my < 0 ? py : py + my) + pad < (ay < by ? ay : by)
  ) {
    return null;
  }

  const dx = bx - ax;
  const dy = by - ay;
  const dd = dx * dx + dy * dy;

  // Starting touched or overlapped: a hit at t = 0 only if approaching. The closest point is
  // a + u·d with u = clamp(dot(p − a, d) / dot(d, d), 0, 1) (Ericson §5.1.2).
  let u0 = dd > 0 ? ((px - ax) * dx + (py - ay) * dy) / dd : 0;
  u0 = u0 < 0 ? 0 : u0 > 1 ? 1 : u0;
  const qx = ax + u0 * dx;
  const qy = ay + u0 * dy;
  const ox = px - qx;
  const oy = py - qy;
  const dist = Math.sqrt(ox * ox + oy * oy);
  if (dist <= r) {
    const q = { x: qx, y: qy };
    let n: Vec2 | null;
    if (dist > 0) {
      n = unitOrNull(ox, oy);
    } else if (dx !== 0 || dy !== 0) {
      // The centre is on the segment itself: take the face normal on the side it came from.
      n = -dy * mx + dx * my > 0 ? unitOrNull(dy, -dx) : unitOrNull(-dy, dx);
    } else {
      n = unitOrNull(-mx, -my);
    }
    if (n === null || n.x * mx + n.y * my >= 0) return null;
    return { t: 0, point: q, normal: n };
  }

  if (dd > 0) {
    // interior: the capsule's flat sides are the lines at signed distance ±r from the wall.
    // s(t) = cross(û, p + t·m − a) is the signed distance (positive on the normal's side), so
    // s0 + t·sm = side·r gives t; the touch is in the interior region when its parameter
    // u = dot(p(t) − a, d) / dot(d, d) is in [0, 1]. Entering through a flat side is then the
    // first touch of the whole (convex) capsule, so the ends need not be tried.
    // û = d/|d|; below 1e-200 the squares are subnormal, so take the careful unit vector.
    const len = Math.sqrt(dd);
    const unit = dd > 1e-200 ? null : unitOrNull(dx, dy)!;
    const ux = unit ? unit.x : dx / len;
    const uy = unit ? unit.y : dy / len;
    const s0 = ux * (py - ay) - uy * (px - ax);
    const sm = ux * my - uy * mx;
    const side = s0 > 0 ? 1 : -1;
    if (Math.abs(s0) > r) {
      if (sm * side < 0) {
        let t = (side * r - s0) / sm;
        if (t <= 1) {
          if (t < 0) t = 0;
          const hx = px + t * mx;
          const hy = py + t * my;
          const u = ((hx - ax) * dx + (hy - ay) * dy) / dd;
          if (u >= 0 && u <= 1) {
            return {
              t,
              point: { x: ax + u * dx, y: ay + u * dy },
              normal: { x: -side * uy, y: side * ux },
            };
          }
        }
      }
    } else {
      // Within r of the line although the closest-point test above found the ball just out of
      // reach: the two roundings disagree at the boundary. Over the interior that is a touch
      // now; taking it as one keeps a ball wedged in a corner from slipping through.
      const u0 = ((px - ax) * dx + (py - ay) * dy) / dd;
      if (u0 >= 0 && u0 <= 1) {
        if (sm * side >= 0) return null; // leaving or sliding: the distance cannot shrink
        return {
          t: 0,
          point: { x: ax + u0 * dx, y: ay + u0 * dy },
          normal: { x: -side * uy, y: side * ux },
        };
      }
    }
  }

  // end a and end b: the capsule's round caps are circles of radius r about each end point.
  // The first entry into the capsule is the earlier entry into either cap (Ericson §5.3.7).
  const ta = rayEntersCircle(px, py, mx, my, ax, ay, r);
  const tb = dd > 0 ? rayEntersCircle(px, py, mx, my, bx, by, r) : Infinity;
  const t = ta <= tb ? ta : tb;
  if (t === Infinity) return null;
  const end = ta <= tb ? s.a : s.b;
  const n = unitOrNull(px + t * mx - end.x, py + t * my - end.y);
  if (n === null) return null;
  return { t, point: end, normal: n };
}

/**
 * The first touch of a circle moving by `motion` with an axis-aligned box (a rounded box once
 * grown by the radius). Null when nothing is touched in [0, 1] while approaching.
 *
 * Derivation: outside the box, the rounded box is the union of the four edges' capsules and the
 * box itself, and a centre reaches the box only through a capsule, so the first touch is the
 * earliest of the four edge sweeps (Ericson §5.5.7 does the same with slabs and corner tests).
 */
export function sweepCircleAabb(c: Circle, motion: Vec2, box: Aabb): Hit | null {
  const r = c.radius;
  const p = c.center;
  const q = closestPointOnAabb(p, box);
  const ox = p.x - q.x;
  const oy = p.y - q.y;
  const dist = Math.hypot(ox, oy);
  if (dist <= r) {
    let n: Vec2;
    let point: Vec2;
    if (dist > 0) {
      n = unitOrNull(ox, oy)!;
      point = q;
    } else {
      // The centre is inside the box: push out through the nearest face (least penetration).
      const left = p.x - box.min.x;
      const right = box.max.x - p.x;
      const bottom = p.y - box.min.y;
      const top = box.max.y - p.y;
      const least = Math.min(left, right, bottom, top);
      if (least === left)
        [n, point] = [
          { x: -1, y: 0 },
          { x: box.min.x, y: p.y },
        ];
      else if (least === right)
        [n, point] = [
          { x: 1, y: 0 },
          { x: box.max.x, y: p.y },
        ];
      else if (least === bottom)
        [n, point] = [
          { x: 0, y: -1 },
          { x: p.x, y: box.min.y },
        ];
      else
        [n, point] = [
          { x: 0, y: 1 },
          { x: p.x, y: box.max.y },
        ];
    }
    if (n.x * motion.x + n.y * motion.y >= 0) return null;
    return { t: 0, point, normal: n };
  }
  const { min, max } = box;
  const corners: readonly Vec2[] = [min, { x: max.x, y: min.y }, max, { x: min.x, y: max.y }];
  let best: Hit | null = null;
  for (let i = 0; i < 4; i++) {
    const hit = sweepCircleSegment(c, motion, { a: corners[i]!, b: corners[(i + 1) % 4]! });
    if (hit !== null && (best === null || hit.t < best.t)) best = hit;
  }
  return best;
}

/**
 * The first touch of circle a moving by motionA with circle b moving by motionB. Work in b's
 * frame: a's centre moves by motionA − motionB as a ray against the circle of radius ra + rb
 * about b's centre. `point` is on b at that moment; `normal` points from b's centre to a's.
 * Null when they do not touch in [0, 1] while approaching.
 */
export function sweepCircles(a: Circle, motionA: Vec2, b: Circle, motionB: Vec2): Hit | null {
  const mx = motionA.x - motionB.x;
  const my = motionA.y - motionB.y;
  const R = a.radius + b.radius;
  const fx = a.center.x - b.center.x;
  const fy = a.center.y - b.center.y;
  const dist = Math.hypot(fx, fy);
  let t: number;
  let n: Vec2 | null;
  if (dist <= R) {
    // Starting touched or overlapped: a hit at t = 0 only if approaching.
    n = dist > 0 ? unitOrNull(fx, fy) : unitOrNull(-mx, -my);
    if (n === null || n.x * mx + n.y * my >= 0) return null;
    t = 0;
  } else {
    t = rayEntersCircle(a.center.x, a.center.y, mx, my, b.center.x, b.center.y, R);
    if (t === Infinity) return null;
    n = unitOrNull(fx + t * mx, fy + t * my);
    if (n === null) return null;
  }
  const bx = b.center.x + t * motionB.x;
  const by = b.center.y + t * motionB.y;
  return { t, point: { x: bx + n.x * b.radius, y: by + n.y * b.radius }, normal: n };
}
