/**
 * The ball–wall pieces every path shares: the earliest decided wall touch of a moving ball (the
 * swept event loop, events.ts, for advanceBall, advanceBalls, a BallWorld and Pong's ball alike)
 * and the discrete overlap test and bounce (the worksheet's check). Walls come as a plain array
 * (every wall is asked) or as a WallIndex (only the walls in the cells the ball can reach are
 * asked); either way each wall's touch is found by capsule.ts and decided by joints.ts, so the
 * index only chooses which walls to ask, never how a touch is decided.
 */
import { type Touch, capsuleTouch, capsuleTouchNear, newTouch } from './capsule';
import { type Decided, decideTouch, newDecided } from './joints';
import type { Segment } from './shapes';
import { BROAD_PHASE_MARGIN } from './tolerance';
import { bounce, type Vec2 } from './vec2';
import { type WallIndex, WallList, queryWalls } from './wallIndex';

/** A ball's state while a discrete step works on it. */
export type Probe = { px: number; py: number; vx: number; vy: number; r: number };

/** What a discrete contact did: which wall, where, which way, and the velocity before. */
export type WallContact = Readonly<{ wall: number; point: Vec2; normal: Vec2; before: Vec2 }>;

/**
 * A box reject's pad: r plus BROAD_PHASE_MARGIN of the sizes summed (tolerance.ts), so a touch
 * is never lost to the round-off of the sums.
 */
export function boxPad(r: number, size: number): number {
  return r + BROAD_PHASE_MARGIN * (size + r);
}

/**
 * Up to this many walls an index's grid is not consulted: every wall is asked, as for a plain
 * array (the same walls in the same increasing order, so the same answer), because below it
 * the box rejects of every wall cost less than the grid query that would skip some. Measured
 * (one ball among n short walls spread over a box, µs of CPU a step, grid / every wall): 0.122
 * / 0.112 at 12 walls, 0.127 / 0.135 at 20, 0.108 / 0.171 at 36; and in the lab's single-ball
 * scenes of 4 to 12 walls every wall was 8–20 % cheaper.
 */
const ASK_EVERY_WALL = 16;

const touch: Touch = newTouch();
const decided: Decided = newDecided();

/**
 * The worksheet's check against wall k, after the move: if the ball overlaps it (capsule.ts's
 * start test) and the decided contact (joints.ts) is approached (v·n < 0), bounce with
 * v' = bounce(v, n, e); with `pushOut`, also set the centre to q + r·n. A centre exactly on the
 * wall takes the face facing against v.
 */
export function discreteWall(
  walls: readonly Segment[],
  index: WallIndex | null,
  k: number,
  b: Probe,
  e: number,
  pushOut: boolean,
): WallContact | null {
  const w = walls[k]!;
  const { px, py, r } = b;
  if (!capsuleTouch(px, py, r, b.vx, b.vy, w.a.x, w.a.y, w.b.x, w.b.y, touch, true)) return null;
  if (!decideTouch(walls, index, k, touch, decided)) return null;
  const n = { x: decided.nx, y: decided.ny };
  const point = { x: decided.qx, y: decided.qy };
  const before = { x: b.vx, y: b.vy };
  const v = bounce(before, n, e);
  b.vx = v.x;
  b.vy = v.y;
  if (pushOut) {
    b.px = point.x + n.x * r;
    b.py = point.y + n.y * r;
  }
  return { wall: decided.wall, point, normal: n, before };
}

/** The earliest decided wall touch: t ∈ [0, 1] of the motion, and the contact. */
export type WallTouch = {
  t: number;
  wall: number;
  nx: number;
  ny: number;
  qx: number;
  qy: number;
};

export function newWallTouch(): WallTouch {
  return { t: -1, wall: -1, nx: 0, ny: 0, qx: 0, qy: 0 };
}

/**
 * The earliest hit over the walls while the centre moves from (q.px, q.py) by (q.mx, q.my), a
 * ball of radius q.r (q is capsuleTouchNear's record, its wall fields and outputs overwritten
 * here): each wall's touch (capsuleTouch), decided (decideTouch), the earliest kept (the lower
 * wall on a tie, as the walls are asked in increasing order either way). Written into `out`;
 * true for a hit (its t in out.t), false for none. With an index of more than ASK_EVERY_WALL
 * walls, only the walls in the cells of the swept box are asked; `scratch` holds that list
 * (WallList, wallIndex.ts).
 */
export function earliestWall(
  walls: readonly Segment[],
  index: WallIndex | null,
  q: Touch,
  scratch: WallList,
  out: WallTouch,
): boolean {
  const box = sweptBox(q);
  if (index !== null && walls.length > ASK_EVERY_WALL) {
    const m = scratch.query(index, box.x0, box.y0, box.x1, box.y1);
    return earliestAmong(walls, index, scratch.ids, 0, m, q, box, out);
  }
  return earliestAmong(walls, index, null, 0, walls.length, q, box, out);
}

/** The swept box of a ball's move, padded by r and the round-off margin (boxPad). */
type Box = { x0: number; y0: number; x1: number; y1: number };
const boxScratch: Box = { x0: 0, y0: 0, x1: 0, y1: 0 };

function sweptBox(q: Touch): Box {
  const { px, py, mx, my } = q;
  const pad = boxPad(q.r, Math.abs(px) + Math.abs(py) + Math.abs(mx) + Math.abs(my));
  const b = boxScratch;
  b.x0 = (mx < 0 ? px + mx : px) - pad;
  b.x1 = (mx < 0 ? px : px + mx) + pad;
  b.y0 = (my < 0 ? py + my : py) - pad;
  b.y1 = (my < 0 ? py : py + my) + pad;
  return b;
}

/**
 * earliestWall over the walls ids[from … to) (increasing), or walls from … to − 1 when `ids` is
 * null: a wall whose own box misses the swept box cannot be touched (capsuleTouch's broad
 * phase, done here once), the others are swept, decided and the earliest kept.
 */
export function earliestAmong(
  walls: readonly Segment[],
  index: WallIndex | null,
  ids: Int32Array | null,
  from: number,
  to: number,
  q: Touch,
  box: Box | null,
  out: WallTouch,
): boolean {
  const b = box ?? sweptBox(q);
  const { x0, y0, x1, y1 } = b;
  let best = Infinity;
  for (let c = from; c < to; c++) {
    const k = ids === null ? c : ids[c]!;
    const w = walls[k]!;
    const ax = w.a.x;
    const ay = w.a.y;
    const bx = w.b.x;
    const by = w.b.y;
    if (
      (ax < bx ? ax : bx) > x1 ||
      (ax > bx ? ax : bx) < x0 ||
      (ay < by ? ay : by) > y1 ||
      (ay > by ? ay : by) < y0
    ) {
      continue;
    }
    q.ax = ax;
    q.ay = ay;
    q.bx = bx;
    q.by = by;
    if (!capsuleTouchNear(q, false)) continue;
    const t = q.t;
    if (!(t < best)) continue;
    if (!decideTouch(walls, index, k, q, decided)) continue;
    best = t;
    out.t = t;
    out.wall = decided.wall;
    out.nx = decided.nx;
    out.ny = decided.ny;
    out.qx = decided.qx;
    out.qy = decided.qy;
    if (t === 0) break;
  }
  return best !== Infinity;
}

/**
 * Candidate walls near a ball for the discrete family: every wall (a plain array: null) or the
 * index's cells around the centre, in increasing order either way.
 */
export function wallsNear(
  index: WallIndex | null,
  b: Probe,
  scratch: number[],
): readonly number[] | null {
  if (index === null) return null;
  // 2r: a pushout moves the centre by up to r within the pass, toward walls met after.
  const pad = boxPad(2 * b.r, Math.abs(b.px) + Math.abs(b.py));
  return queryWalls(index, b.px - pad, b.py - pad, b.px + pad, b.py + pad, scratch);
}
