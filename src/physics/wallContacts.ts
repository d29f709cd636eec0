/**
 * The ball–wall pieces shared by advanceBall (one ball) and advanceBalls (many): the discrete
 * overlap test and bounce, and the earliest time of impact over the walls, for a plain wall
 * array (every wall, each rejected by its box first) or a WallIndex (only the walls in the cells
 * the ball can reach, with smooth joints).
 */
import { closestPointOnSegment } from './closest';
import { capHidden, endAt, faceNormalToward, sweepWallSmooth } from './joints';
import type { Segment } from './shapes';
import { type Hit, sweepCircleSegment } from './sweep';
import { bounce, unitOrNull, type Vec2 } from './vec2';
import { queryWalls, type WallIndex } from './wallIndex';

/** A ball's state while a step works on it. */
export type Probe = { px: number; py: number; vx: number; vy: number; r: number };

/** What a discrete contact did: which wall, where, which way, and the velocity before. */
export type WallContact = Readonly<{ wall: number; point: Vec2; normal: Vec2; before: Vec2 }>;

/**
 * Round-off margin for a box reject: sums of coordinates of size |p| + r carry an error of a few
 * ulp of that size, and 1e-12 of it is far above that (2.2e-16 per ulp) yet far below any gap a
 * reject could wrongly accept as a miss.
 */
export function boxPad(r: number, size: number): number {
  return r + 1e-12 * (size + r);
}

/** The unit normal of `wall` on the side facing against velocity (vx, vy); for a point wall, −v̂. */
export function faceNormalAgainst(wall: Segment, vx: number, vy: number): Vec2 | null {
  const dx = wall.b.x - wall.a.x;
  const dy = wall.b.y - wall.a.y;
  let nx = -dy;
  let ny = dx;
  if (nx === 0 && ny === 0) {
    nx = -vx;
    ny = -vy;
  } else if (nx * vx + ny * vy > 0) {
    nx = -nx;
    ny = -ny;
  }
  return unitOrNull(nx, ny);
}

/**
 * The worksheet's check against one wall, after the move: if the ball overlaps it (distance from
 * the centre to the closest point q ≤ r) and approaches (v·n < 0, n from q toward the centre),
 * bounce with v' = bounce(v, n, e); with `pushOut`, also set the centre to q + r·n. A centre on
 * the wall takes the face normal facing against v; a closest point inside the face takes the
 * face normal on the centre's side (the same direction in exact arithmetic). With an index, a contact at a hidden cap (see
 * joints.ts) is skipped: the neighbour wall's face decides it.
 */
export function discreteWall(
  walls: readonly Segment[],
  index: WallIndex | null,
  k: number,
  b: Probe,
  e: number,
  pushOut: boolean,
): WallContact | null {
  const wall = walls[k]!;
  const ax = wall.a.x;
  const ay = wall.a.y;
  const bx = wall.b.x;
  const by = wall.b.y;
  const { px, py, r } = b;
  // Broad phase: the ball's box against the wall's.
  const pad = boxPad(r, Math.abs(px) + Math.abs(py));
  if (
    px - pad > (ax > bx ? ax : bx) ||
    px + pad < (ax < bx ? ax : bx) ||
    py - pad > (ay > by ? ay : by) ||
    py + pad < (ay < by ? ay : by)
  ) {
    return null;
  }
  const q = closestPointOnSegment({ x: px, y: py }, wall);
  const ox = px - q.x;
  const oy = py - q.y;
  const dist = Math.sqrt(ox * ox + oy * oy);
  if (dist > r) return null;
  const end = endAt(wall, q);
  if (end !== null && index !== null && capHidden(index, k, end, px, py)) return null;
  // On the face, the normal is the face's (exact for axis-aligned walls), not the direction to
  // q, which round-off tilts by an ulp (and a tilt makes a sliding ball "approach").
  const n =
    (end === null ? faceNormalToward(wall, ox, oy) : dist > 0 ? unitOrNull(ox, oy) : null) ??
    (dist > 0 ? unitOrNull(ox, oy) : faceNormalAgainst(wall, b.vx, b.vy));
  if (n === null) return null;
  if (b.vx * n.x + b.vy * n.y >= 0) return null; // not approaching: no bounce (stops sticking)
  const before = { x: b.vx, y: b.vy };
  const v = bounce(before, n, e);
  b.vx = v.x;
  b.vy = v.y;
  if (pushOut) {
    b.px = q.x + n.x * r;
    b.py = q.y + n.y * r;
  }
  return { wall: k, point: q, normal: n, before };
}

/** The earliest wall hit of a ball at (px, py) moving by (mx, my): the hit and the wall, or null. */
export type WallHit = { hit: Hit; wall: number };

/**
 * The earliest touch over the walls while the centre moves from (px, py) by (mx, my) (a
 * sweepCircleSegment per wall; with an index, only the walls in the cells of the swept box,
 * through sweepWallSmooth). `scratch` holds the candidate list between calls.
 */
export function earliestWall(
  walls: readonly Segment[],
  index: WallIndex | null,
  px: number,
  py: number,
  r: number,
  mx: number,
  my: number,
  scratch: number[],
): WallHit | null {
  let best: Hit | null = null;
  let bestWall = -1;
  if (index === null) {
    const circle = { center: { x: px, y: py }, radius: r };
    const motion = { x: mx, y: my };
    for (let k = 0; k < walls.length; k++) {
      const hit = sweepCircleSegment(circle, motion, walls[k]!);
      if (hit !== null && (best === null || hit.t < best.t)) {
        best = hit;
        bestWall = k;
        if (hit.t === 0) break;
      }
    }
  } else {
    const pad = boxPad(r, Math.abs(px) + Math.abs(py) + Math.abs(mx) + Math.abs(my));
    const x0 = (mx < 0 ? px + mx : px) - pad;
    const x1 = (mx < 0 ? px : px + mx) + pad;
    const y0 = (my < 0 ? py + my : py) - pad;
    const y1 = (my < 0 ? py : py + my) + pad;
    const cands = queryWalls(index, x0, y0, x1, y1, scratch);
    for (let c = 0; c < cands.length; c++) {
      const k = cands[c]!;
      // Box reject: the swept disc lies inside [x0, x1] × [y0, y1] (padded by r and the
      // round-off margin), so a wall whose own box misses it cannot be touched (a cell shared
      // is not enough); the sweep would return null, so the result is the same, only cheaper.
      const w = index.walls[k]!;
      if (
        (w.a.x < w.b.x ? w.a.x : w.b.x) > x1 ||
        (w.a.x > w.b.x ? w.a.x : w.b.x) < x0 ||
        (w.a.y < w.b.y ? w.a.y : w.b.y) > y1 ||
        (w.a.y > w.b.y ? w.a.y : w.b.y) < y0
      ) {
        continue;
      }
      const hit = sweepWallSmooth(index, k, px, py, r, mx, my);
      if (hit !== null && (best === null || hit.t < best.t)) {
        best = hit;
        bestWall = k;
        if (hit.t === 0) break;
      }
    }
  }
  return best === null ? null : { hit: best, wall: bestWall };
}

/**
 * Candidate walls near a ball box for the discrete family: every wall (a plain array) or the
 * index's cells around the centre, in increasing order either way.
 */
export function wallsNear(
  walls: readonly Segment[],
  index: WallIndex | null,
  b: Probe,
  scratch: number[],
): readonly number[] | null {
  if (index === null) return null;
  // 2r: a pushout moves the centre by up to r within the pass, toward walls met after.
  const pad = boxPad(2 * b.r, Math.abs(b.px) + Math.abs(b.py));
  return queryWalls(index, b.px - pad, b.py - pad, b.px + pad, b.py + pad, scratch);
}
