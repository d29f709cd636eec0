/**
 * Smooth joints (Box2D's chain shapes and their "ghost vertices", for plain segments): where two
 * walls share an end point V, the round cap at V only counts where it is exposed.
 *
 * Derivation. A ball of radius r touching the cap at V has its centre at C = V + r·n. For a
 * neighbour wall from V to M, if (C − V)·(M − V) > 0 the centre projects onto the neighbour's
 * inside, so the neighbour's closest point to C is nearer than V: the neighbour is already
 * touched (or overlapped) there, and its own face decides the contact. So the cap is hidden;
 * it is exposed only when (C − V)·(M − V) ≤ 0 for every neighbour. Consequences:
 * - collinear pieces: C − V points off the line, and any component along the line points into a
 *   neighbour, so a ball sliding along never gets a cap hit (its vy stays exactly 0);
 * - a concave joint: every direction off V into the open side points into one of the two walls:
 *   the cap never counts;
 * - a convex corner: normals between the two face normals point away from both walls: the cap
 *   bounces as before.
 * The shared end points are found once, by exact equality, in createWallIndex.
 */
import { sweepCircleSegment, type Hit } from './sweep';
import type { Segment } from './shapes';
import { unitOrNull, type Vec2 } from './vec2';
import type { WallIndex } from './wallIndex';

/**
 * True when the cap of wall `k` at end `end` is hidden for a centre at (cx, cy): some neighbour
 * at that end has (C − V)·(M − V) > 0 (see above).
 */
export function capHidden(
  index: WallIndex,
  k: number,
  end: 'a' | 'b',
  cx: number,
  cy: number,
): boolean {
  const joints = end === 'a' ? index.jointsA[k] : index.jointsB[k];
  if (joints === undefined || joints.length === 0) return false;
  const w = index.walls[k]!;
  const v = end === 'a' ? w.a : w.b;
  const ox = cx - v.x;
  const oy = cy - v.y;
  for (const m of joints) {
    if (ox * (m.x - v.x) + oy * (m.y - v.y) > 0) return true;
  }
  return false;
}

/** Which end of `w` the point p is (exactly), or null. */
export function endAt(w: Segment, p: Vec2): 'a' | 'b' | null {
  if (p.x === w.a.x && p.y === w.a.y) return 'a';
  if (p.x === w.b.x && p.y === w.b.y) return 'b';
  return null;
}

/**
 * True when a cap contact of wall `k` at end `end`, with the centre at (cx, cy), is not a real
 * cap contact: either the centre projects onto the wall's own inside, (C − V)·(W − V) > 0 with W
 * the wall's other end (then the closest point is on the face, not at V, and the face test
 * decides; a cap "touch" there is round-off: the ball sliding at exactly r got its
 * (−1.1e-8, 1) normal this way), or a neighbour hides the cap (capHidden).
 */
export function capRejected(
  index: WallIndex,
  k: number,
  end: 'a' | 'b',
  cx: number,
  cy: number,
): boolean {
  const w = index.walls[k]!;
  const v = end === 'a' ? w.a : w.b;
  const o = end === 'a' ? w.b : w.a;
  if ((cx - v.x) * (o.x - v.x) + (cy - v.y) * (o.y - v.y) > 0) return true;
  return capHidden(index, k, end, cx, cy);
}

/**
 * The face normal of wall w (unit, exact for axis-aligned walls) on the side of (ox, oy), or
 * null when (ox, oy) lies along the wall or the wall has no length.
 */
export function faceNormalToward(w: Segment, ox: number, oy: number): Vec2 | null {
  const u = unitOrNull(-(w.b.y - w.a.y), w.b.x - w.a.x);
  if (u === null) return null;
  const side = ox * u.x + oy * u.y;
  if (side === 0) return null;
  return side > 0 ? u : { x: -u.x, y: -u.y };
}

/**
 * sweepCircleSegment against wall `k` of the index, with smooth joints:
 * - a touch at an end that capRejected refuses is dropped, and the wall's other end is tried as
 *   a lone cap (a zero-length segment), kept only if that cap is a real, exposed one. (The face
 *   cannot be entered later in the same sweep: a line enters a convex capsule once.)
 * - a touch at t = 0 on the face (the ball starts overlapping it) takes the exact face normal
 *   rather than the direction to the computed closest point, which round-off tilts by an ulp
 *   (a ball sliding along at r − δ would otherwise be "approaching" and deflected); it is no
 *   hit when the motion does not approach that face.
 */
export function sweepWallSmooth(
  index: WallIndex,
  k: number,
  cx: number,
  cy: number,
  r: number,
  mx: number,
  my: number,
): Hit | null {
  const w = index.walls[k]!;
  const circle = { center: { x: cx, y: cy }, radius: r };
  const motion = { x: mx, y: my };
  const hit = sweepCircleSegment(circle, motion, w);
  if (hit === null) return null;
  const end = endAt(w, hit.point);
  if (end === null) {
    if (hit.t !== 0) return hit;
    const n = faceNormalToward(w, hit.normal.x, hit.normal.y);
    if (n === null) return hit;
    return n.x * mx + n.y * my < 0 ? { t: 0, point: hit.point, normal: n } : null;
  }
  if (!capRejected(index, k, end, cx + hit.t * mx, cy + hit.t * my)) return hit;
  const other = end === 'a' ? w.b : w.a;
  if (other.x === w.a.x && other.y === w.a.y && other.x === w.b.x && other.y === w.b.y) {
    return null;
  }
  const alone = sweepCircleSegment(circle, motion, { a: other, b: other });
  if (alone === null) return null;
  const otherEnd = end === 'a' ? 'b' : 'a';
  return capRejected(index, k, otherEnd, cx + alone.t * mx, cy + alone.t * my) ? null : alone;
}

/**
 * The segments of the polyline through `points` (closed: also from the last point back to the
 * first). Consecutive segments share their end points exactly, so createWallIndex finds the
 * joints and a ball slides smoothly along them.
 */
export function chain(points: readonly Vec2[], options: { closed?: boolean } = {}): Segment[] {
  const out: Segment[] = [];
  for (let i = 0; i + 1 < points.length; i++) out.push({ a: points[i]!, b: points[i + 1]! });
  if (options.closed === true && points.length > 2) {
    out.push({ a: points[points.length - 1]!, b: points[0]! });
  }
  return out;
}
