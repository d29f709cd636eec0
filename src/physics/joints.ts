/**
 * The one contact decision: given a touch of wall k's capsule (capsule.ts), which feature of the
 * walls it belongs to, its normal, and whether it is a hit. Smooth joints follow Box2D's chain
 * shapes and their ghost vertices (b2CollideChainSegmentAndCircle in Box2D v3's manifold.c: a
 * vertex is a contact only outside the neighbouring edge's region; inside it, the neighbour's
 * face is), made exhaustive for a swept test.
 *
 * The rule, for a touch of the cap at wall k's end V with the centre at C (direction g = C − V;
 * for a ball too small for C − V to have a direction, radius 0 included (capsule.ts isPoint),
 * or a centre exactly at V, g = −m, where it came from). J is the set of walls with an end exactly at V: k and its neighbours (shared end points
 * found by exact equality; zero-length walls join nothing). For each j ∈ J with far end W_j,
 * p_j = g·(W_j − V):
 * - every p_j ≤ 0: C projects onto no wall at V, so V is the closest point of all of them: the
 *   cap is exposed and decides, normal g/|g|;
 * - some p_j > 0: C projects onto wall j's inside, so j's face is nearer than V (in real
 *   numbers the ball then already overlaps j: this is a ghost vertex, or the rounding of a
 *   touch at j's end). The face of j decides, normal j's face normal on C's side (the nearest
 *   such face, from C, when several; the lower wall index on a tie).
 * Either way the touch is a hit exactly when the motion approaches that normal. Nothing is ever
 * dropped: a touch the face does not claim goes to the cap (capsule.ts makes that hand-over
 * gapless), and a cap that is hidden is decided by the face that hides it. Consequences:
 * - collinear pieces: g points off the line, any component along it points into a neighbour,
 *   so a ball sliding along is decided by the neighbour's face, which it does not approach;
 * - a concave joint: every g into the open side points into one of the two walls;
 * - a convex corner: g between the two face normals points away from both: the cap bounces;
 * - a lone segment: J = {k}, so a cap touch that rounding put a hair inside the face's extent
 *   is decided by the face itself, never refused (which let balls through the end).
 * An array and a WallIndex give the same J in the same order (neighboursAt), so the same
 * decision.
 */
import { type Touch, END_A, FACE, isPoint } from './capsule';
import type { Segment } from './shapes';
import { TINY_SQUARED_LENGTH } from './tolerance';
import { unitOrNull } from './vec2';
import type { WallIndex } from './wallIndex';

/** A decided contact: unit normal toward the centre, point on the wall, the wall that decided. */
export type Decided = { nx: number; ny: number; qx: number; qy: number; wall: number };

export function newDecided(): Decided {
  return { nx: 0, ny: 0, qx: 0, qy: 0, wall: -1 };
}

/**
 * The walls other than k with an end exactly at wall k's end a (atA) or b, in increasing order,
 * into `out` (cleared first): the index's joint lists, or a scan of a plain array for the same
 * equality (zero-length walls excluded on both sides), so both give the same list.
 */
export function neighboursAt(
  walls: readonly Segment[],
  index: WallIndex | null,
  k: number,
  atA: boolean,
  out: number[],
): number[] {
  out.length = 0;
  if (index !== null) {
    const list = atA ? index.jointWallsA[k]! : index.jointWallsB[k]!;
    for (let i = 0; i < list.length; i++) out.push(list[i]!);
    return out;
  }
  const w = walls[k]!;
  if (w.a.x === w.b.x && w.a.y === w.b.y) return out;
  const v = atA ? w.a : w.b;
  for (let j = 0; j < walls.length; j++) {
    if (j === k) continue;
    const o = walls[j]!;
    if (o.a.x === o.b.x && o.a.y === o.b.y) continue;
    if ((o.a.x === v.x && o.a.y === v.y) || (o.b.x === v.x && o.b.y === v.y)) out.push(j);
  }
  return out;
}

const joined: number[] = [];

/**
 * Decides capsuleTouch's `touch` of wall k (the ball's radius r and motion (mx, my) are the
 * touch's inputs): writes the contact into `out` and returns true for a hit (approaching), false
 * for none. See the module comment for the rule.
 */
export function decideTouch(
  walls: readonly Segment[],
  index: WallIndex | null,
  k: number,
  touch: Touch,
  out: Decided,
): boolean {
  const r = touch.r;
  const mx = touch.mx;
  const my = touch.my;
  if (touch.feature === FACE) {
    out.nx = touch.nx;
    out.ny = touch.ny;
    out.qx = touch.qx;
    out.qy = touch.qy;
    out.wall = k;
    return touch.nx * mx + touch.ny * my < 0;
  }
  const vx = touch.qx;
  const vy = touch.qy;
  const point = isPoint(r, Math.abs(vx) + Math.abs(vy) + Math.abs(touch.cx) + Math.abs(touch.cy));
  let gx = point ? -mx : touch.cx - vx;
  let gy = point ? -my : touch.cy - vy;
  if (gx === 0 && gy === 0) {
    gx = -mx;
    gy = -my;
  }
  if (gx === 0 && gy === 0) return false; // at the end point and not moving
  const atA = touch.feature === END_A;
  const list = neighboursAt(walls, index, k, atA, joined);
  // The nearest face C projects onto, over J = {k} ∪ neighbours (lower index on a tie, so the
  // order J is read in does not matter).
  let bestWall = -1;
  let bestDist = Infinity;
  for (let m = -1; m < list.length; m++) {
    const j = m < 0 ? k : list[m]!;
    const w = walls[j]!;
    const far = w.a.x === vx && w.a.y === vy ? w.b : w.a;
    const ex = far.x - vx;
    const ey = far.y - vy;
    if (!(gx * ex + gy * ey > 0)) continue;
    // Distance² from V + g to j's line, over |g|²: (e × g)² / |e|².
    const c = ex * gy - ey * gx;
    const dist = (c * c) / (ex * ex + ey * ey);
    if (dist < bestDist || (dist === bestDist && j < bestWall)) {
      bestDist = dist;
      bestWall = j;
    }
  }
  if (bestWall < 0) {
    const n = unitOrNull(gx, gy);
    if (n === null) return false;
    out.nx = n.x;
    out.ny = n.y;
    out.qx = vx;
    out.qy = vy;
    out.wall = k;
    return n.x * mx + n.y * my < 0;
  }
  return faceOf(walls[bestWall]!, bestWall, vx, vy, gx, gy, touch.cx, touch.cy, mx, my, out);
}

/**
 * Wall j's face decides a touch at its end V = (vx, vy), the centre toward g: the face normal on
 * g's side (computed as capsuleTouch computes a face normal, û = d/|d| turned left, so a face
 * gives the same bits whichever way it is reached; a g along the wall's line takes the side
 * facing against the motion), the contact point at the foot of the centre (cx, cy) on the wall.
 */
function faceOf(
  w: Segment,
  j: number,
  vx: number,
  vy: number,
  gx: number,
  gy: number,
  cx: number,
  cy: number,
  mx: number,
  my: number,
  out: Decided,
): boolean {
  const dx = w.b.x - w.a.x;
  const dy = w.b.y - w.a.y;
  const dd = dx * dx + dy * dy;
  const unit = dd > TINY_SQUARED_LENGTH ? null : unitOrNull(dx, dy)!;
  const len = Math.sqrt(dd);
  const ux = unit ? unit.x : dx / len;
  const uy = unit ? unit.y : dy / len;
  const s = -uy * gx + ux * gy;
  const side = s > 0 ? 1 : s < 0 ? -1 : -uy * mx + ux * my > 0 ? -1 : 1;
  out.nx = -side * uy;
  out.ny = side * ux;
  // The foot of the centre on the wall, from V along it (e = ±d away from V), within the wall.
  const atA = w.a.x === vx && w.a.y === vy;
  const p = atA ? (cx - vx) * dx + (cy - vy) * dy : -((cx - vx) * dx + (cy - vy) * dy);
  const f = p > 0 ? Math.min(1, p / dd) : 0;
  out.qx = atA ? vx + f * dx : vx - f * dx;
  out.qy = atA ? vy + f * dy : vy - f * dy;
  out.wall = j;
  return out.nx * mx + out.ny * my < 0;
}

/**
 * True when the cap of wall `k` at end `end` is hidden for a centre at (cx, cy): some other wall
 * sharing that end has (C − V)·(M − V) > 0, M its far end (the rule above: its face, not the
 * cap, decides a touch there). Walls as an array or a WallIndex, with the same answer.
 */
export function capHidden(
  walls: readonly Segment[] | WallIndex,
  k: number,
  end: 'a' | 'b',
  cx: number,
  cy: number,
): boolean {
  const index = Array.isArray(walls) ? null : (walls as WallIndex);
  const list = index === null ? (walls as readonly Segment[]) : index.walls;
  const w = list[k]!;
  const v = end === 'a' ? w.a : w.b;
  for (const j of neighboursAt(list, index, k, end === 'a', [])) {
    const o = list[j]!;
    const far = o.a.x === v.x && o.a.y === v.y ? o.b : o.a;
    if ((cx - v.x) * (far.x - v.x) + (cy - v.y) * (far.y - v.y) > 0) return true;
  }
  return false;
}

/**
 * The segments of the polyline through `points` (closed: also from the last point back to the
 * first). Consecutive segments share their end points exactly, so the walls' joints are found
 * (as an array or a WallIndex alike) and a ball slides smoothly along them.
 */
export function chain(points: readonly Vec2Like[], options: { closed?: boolean } = {}): Segment[] {
  const out: Segment[] = [];
  for (let i = 0; i + 1 < points.length; i++) out.push({ a: points[i]!, b: points[i + 1]! });
  if (options.closed === true && points.length > 2) {
    out.push({ a: points[points.length - 1]!, b: points[0]! });
  }
  return out;
}

type Vec2Like = Segment['a'];
