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
import { capsuleTouch, newTouch } from './capsule';
import { closestPointOnAabb } from './closest';
import { type CircleContact, circlesContact, newCircleContact } from './circleContact';
import { decideTouch, newDecided } from './joints';
import type { Aabb, Circle, Segment } from './shapes';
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
 *
 * The touch is found by capsule.ts and decided by joints.ts, the very code every stepping path
 * uses (a lone segment is a wall with no neighbours), so this sweep and advanceBall agree.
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

  const wall = [s];
  if (!capsuleTouch(px, py, r, mx, my, ax, ay, bx, by, touch)) return null;
  if (!decideTouch(wall, null, 0, touch, decided)) return null;
  return {
    t: touch.t,
    point: { x: decided.qx, y: decided.qy },
    normal: { x: decided.nx, y: decided.ny },
  };
}

const touch = newTouch();
const decided = newDecided();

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
  out.ax = ax;
  out.ay = ay;
  out.ra = ra;
  out.max = motionA.x;
  out.may = motionA.y;
  out.bx = bx;
  out.by = by;
  out.rb = rb;
  out.mbx = motionB.x;
  out.mby = motionB.y;
  if (!circlesContact(out)) return null;
  const t = out.t;
  return { t, point: { x: out.px, y: out.py }, normal: { x: out.nx, y: out.ny } };
}

const contactScratch: CircleContact = newCircleContact();
