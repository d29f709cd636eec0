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
import { type CircleContact, circlesContact, rayEntersCircle } from './circleContact';
import type { Aabb, Circle, Segment } from './shapes';
import { BROAD_PHASE_MARGIN, TINY_SQUARED_LENGTH } from './tolerance';
import { requireNonNegative, requireVec } from './validate';
import { type Vec2, unitOrNull } from './vec2';

/** A time of impact: when (t ∈ [0, 1] of the motion), where (on the shape) and which way (unit, shape → circle). */
export type Hit = Readonly<{ t: number; point: Vec2; normal: Vec2 }>;

/**
 * Bad input to a sweep (a negative or NaN radius, a NaN or infinite coordinate) throws a
 * RangeError naming the field; the sweeps call this only once a cheap test has failed.
 */
function refuse(radii: [string, number][], vectors: [string, unknown][]): never {
  for (const [field, r] of radii) requireNonNegative(field, r);
  for (const [field, v] of vectors) requireVec(field, v);
  const names = vectors.map(([f]) => f).join(', ');
  throw new RangeError(`the coordinates of ${names} are too large to sweep (their sum overflows)`);
}

/**
 * The first touch of a circle moving by `motion` with segment s, treated as a capsule (round
 * ends, so a hit near an end gets the normal from that end to the centre). A zero-length segment
 * is a point. Null when nothing is touched in [0, 1] while approaching.
 *
 * Radius 0 is a point particle and is handled, not refused: it hits the segment where its path
 * crosses it, and one moving along the segment's own line hits the near end head-on (normal
 * −motion/|motion|). A negative or NaN radius, or a non-finite coordinate, is a RangeError.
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
  if (!(r >= 0) || !Number.isFinite(px + py + mx + my + ax + ay + bx + by + r)) {
    refuse(
      [['circle.radius', r]],
      [
        ['circle.center', c.center],
        ['motion', motion],
        ['segment.a', s.a],
        ['segment.b', s.b],
      ],
    );
  }

  // Broad phase: the box around the whole swept circle against the segment's box. Disjoint
  // boxes cannot touch, and most walls are far from a ball, so this skips them in four
  // comparisons. `pad` is r plus a margin for the round-off of the sums, so no touch is lost.
  const pad =
    r + BROAD_PHASE_MARGIN * (Math.abs(px) + Math.abs(py) + Math.abs(mx) + Math.abs(my) + r);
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
  // û = d/|d|; near subnormal squares take the careful unit vector. s0 = cross(û, p − a) is the
  // signed distance from the line (positive on the left of a → b), sm its rate along the motion.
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

  // Starting touched or overlapped: a hit at t = 0 only if approaching. The nearest feature is
  // found by u0 = dot(p − a, d) / dot(d, d) (Ericson §5.1.2): over the interior (0 < u0 < 1) the
  // distance is |s0|; otherwise it is the distance to the nearer end, tested as |p − e|² − r² ≤ 0,
  // the very expression rayEntersCircle uses, so each touch is decided by one computation only.
  const u0 = dd > 0 ? ((px - ax) * dx + (py - ay) * dy) / dd : 0;
  if (u0 > 0 && u0 < 1) {
    if (Math.abs(s0) <= r) {
      // n = ±(−uy, ux): toward the centre's side; a centre on the line takes the side it came from.
      const side = s0 > 0 ? 1 : s0 < 0 ? -1 : sm > 0 ? -1 : 1;
      const nx = -side * uy;
      const ny = side * ux;
      if (nx * mx + ny * my >= 0) return null;
      return { t: 0, point: { x: ax + u0 * dx, y: ay + u0 * dy }, normal: { x: nx, y: ny } };
    }
  } else {
    const end = u0 <= 0 ? s.a : s.b;
    const fx = px - end.x;
    const fy = py - end.y;
    if (fx * fx + fy * fy - r * r <= 0) {
      let n: Vec2 | null;
      if (fx !== 0 || fy !== 0) n = unitOrNull(fx, fy);
      else if (dd > 0) {
        const side = sm > 0 ? -1 : 1;
        n = { x: -side * uy, y: side * ux };
      } else n = unitOrNull(-mx, -my);
      if (n === null || n.x * mx + n.y * my >= 0) return null;
      return { t: 0, point: end, normal: n };
    }
  }

  if (dd > 0 && Math.abs(s0) > r) {
    // interior: the capsule's flat sides are the lines at signed distance ±r from the wall.
    // s0 + t·sm = side·r gives t; the touch is in the interior region when its parameter
    // u = dot(p(t) − a, d) / dot(d, d) is in [0, 1]. Entering through a flat side is then the
    // first touch of the whole (convex) capsule, so the ends need not be tried.
    const side = s0 > 0 ? 1 : -1;
    if (sm * side < 0) {
      const t = (side * r - s0) / sm;
      if (t <= 1) {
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
  }

  // end a and end b: the capsule's round caps are circles of radius r about each end point.
  // The first entry into the capsule is the earlier entry into either cap (Ericson §5.3.7).
  const ta = rayEntersCircle(px, py, ax, ay, mx, my, 0, 0, r, 0);
  const tb = dd > 0 ? rayEntersCircle(px, py, bx, by, mx, my, 0, 0, r, 0) : Infinity;
  const t = ta <= tb ? ta : tb;
  if (t === Infinity) return null;
  const end = ta <= tb ? s.a : s.b;
  const n = r > 0 ? unitOrNull(px + t * mx - end.x, py + t * my - end.y) : unitOrNull(-mx, -my);
  if (n === null) return null;
  return { t, point: end, normal: n };
}

/**
 * The first touch of a circle moving by `motion` with an axis-aligned box (a rounded box once
 * grown by the radius). Null when nothing is touched in [0, 1] while approaching. A box with
 * min > max on an axis, a negative or NaN radius, or a non-finite coordinate is a RangeError.
 *
 * Derivation: outside the box, the rounded box is the union of the four edges' capsules and the
 * box itself, and a centre reaches the box only through a capsule, so the first touch is the
 * earliest of the four edge sweeps (Ericson §5.5.7 does the same with slabs and corner tests).
 * The starting test is the edges' own: beside a face the distance is the one coordinate
 * difference |o| (which is the edge's s0 exactly, as an axis-aligned û is exact), beside a
 * corner it is |o|² − r² ≤ 0, the edge's end test, so the box and its edges never disagree.
 */
export function sweepCircleAabb(c: Circle, motion: Vec2, box: Aabb): Hit | null {
  const r = c.radius;
  const p = c.center;
  if (!(box.min.x <= box.max.x && box.min.y <= box.max.y)) {
    requireVec('box.min', box.min);
    requireVec('box.max', box.max);
    const axis = box.min.x <= box.max.x ? 'y' : 'x';
    throw new RangeError(
      `box.min.${axis} must be ≤ box.max.${axis} (got ${box.min[axis]} > ${box.max[axis]})`,
    );
  }
  if (!(r >= 0) || !Number.isFinite(p.x + p.y + motion.x + motion.y + r)) {
    refuse(
      [['circle.radius', r]],
      [
        ['circle.center', p],
        ['motion', motion],
        ['box.min', box.min],
        ['box.max', box.max],
      ],
    );
  }
  const q = closestPointOnAabb(p, box);
  const ox = p.x - q.x;
  const oy = p.y - q.y;
  const touching =
    ox === 0 ? Math.abs(oy) <= r : oy === 0 ? Math.abs(ox) <= r : ox * ox + oy * oy - r * r <= 0;
  if (touching) {
    let n: Vec2;
    let point: Vec2;
    if (ox !== 0 || oy !== 0) {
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
 * Null when they do not touch in [0, 1] while approaching. "Touching" is |f|² − R² ≤ 0, the
 * same expression the ray test uses. Two radius-0 circles are points: they meet only head-on
 * on one line, with the normal against the relative motion. A negative or NaN radius or a
 * non-finite coordinate is a RangeError.
 */
export function sweepCircles(a: Circle, motionA: Vec2, b: Circle, motionB: Vec2): Hit | null {
  const ra = a.radius;
  const rb = b.radius;
  const ax = a.center.x;
  const ay = a.center.y;
  const bx = b.center.x;
  const by = b.center.y;
  if (
    !(ra >= 0 && rb >= 0) ||
    !Number.isFinite(ax + ay + bx + by + motionA.x + motionA.y + motionB.x + motionB.y + ra + rb)
  ) {
    refuse(
      [
        ['a.radius', ra],
        ['b.radius', rb],
      ],
      [
        ['a.center', a.center],
        ['motionA', motionA],
        ['b.center', b.center],
        ['motionB', motionB],
      ],
    );
  }
  const out = contactScratch;
  const t = circlesContact(ax, ay, ra, motionA.x, motionA.y, bx, by, rb, motionB.x, motionB.y, out);
  if (t < 0) return null;
  return { t, point: { x: out.px, y: out.py }, normal: { x: out.nx, y: out.ny } };
}

const contactScratch: CircleContact = { nx: 0, ny: 0, px: 0, py: 0 };
