/**
 * advanceBalls' 'swept': an event-driven step (the classic hard-disc event loop of molecular
 * dynamics, Alder & Wainwright 1959; the invalidation by per-ball event counters is the one in
 * Sedgewick & Wayne, Algorithms 4th ed., §6.1 "event-driven simulation").
 *
 * Each ball keeps its position at its own last event time tl[i] and moves in a straight line
 * from there, so the ball is at p + v·(t − tl) at any t until its next event. Predicted
 * contacts (ball–wall, ball–ball, ball–sensor), each with the event counters of its balls at
 * prediction time, go into a priority queue by time. The loop pops the earliest; if a counter
 * has moved on since, a later contact of that ball changed its path, so the event is stale and
 * skipped. Otherwise the balls involved are moved to the time, bounced, their counters bumped,
 * and only they are predicted again: against the walls in the cells their swept box reaches
 * (the WallIndex) and the balls in the grid cells it covers (BallGrid). Every contact is thus
 * resolved at its own time of impact (sweepCircleSegment / sweepCircles), so nothing tunnels.
 *
 * A step stops at maxEvents contacts: the balls wait where they are at the next contact's time
 * (`capped`, with `timeLeft`), so a trapped, Zeno-like state costs bounded work and says so.
 * Degenerate contact: a centre exactly on a wall (distance 0 to the contact point) is moved
 * out along the contact normal after its bounce, to just touching, as in advanceBall.
 */
import FlatQueue from 'flatqueue';
import { BallGrid } from './ballGrid';
import { type BallHit, type Bodies, type Capture, bouncePair } from './ballsTypes';
import { sensorCrossing } from './sensors';
import type { Segment } from './shapes';
import { sweepCircles } from './sweep';
import { bounce } from './vec2';
import { boxPad, earliestWall } from './wallContacts';
import type { WallIndex } from './wallIndex';

/** Kinds of event, stored in `other`: ≥ 0 another ball; WALL a wall; SENSOR a sensor. */
const WALL = -1;
const SENSOR = -2;

export function sweptBalls(
  b: Bodies,
  index: WallIndex,
  dt: number,
  wallE: number,
  ballE: number,
  maxEvents: number,
  sensors: readonly Segment[],
): { hits: BallHit[]; captured: Capture[]; capped: boolean; timeLeft: number } {
  const n = b.n;
  const hits: BallHit[] = [];
  const captured: Capture[] = [];
  const walls = index.walls;
  const tl = new Float64Array(n);
  const count = new Int32Array(n);
  // The event store: parallel arrays, the queue holds indices into them.
  const evTime: number[] = [];
  const evA: number[] = [];
  const evB: number[] = [];
  const evWhich: number[] = []; // the wall or sensor index
  const evCA: number[] = [];
  const evCB: number[] = [];
  const evNX: number[] = [];
  const evNY: number[] = [];
  const evQX: number[] = [];
  const evQY: number[] = [];
  const queue = new FlatQueue<number>();
  const push = (
    t: number,
    a: number,
    other: number,
    which: number,
    nx: number,
    ny: number,
    qx: number,
    qy: number,
  ) => {
    const id = evTime.length;
    evTime.push(t);
    evA.push(a);
    evB.push(other);
    evWhich.push(which);
    evCA.push(count[a]!);
    evCB.push(other >= 0 ? count[other]! : 0);
    evNX.push(nx);
    evNY.push(ny);
    evQX.push(qx);
    evQY.push(qy);
    queue.push(id, t);
  };

  // The grid spans every ball's box over the whole step; later boxes are clamped to it.
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let rmax = 0;
  for (let i = 0; i < n; i++) {
    const x1 = b.px[i]! + b.vx[i]! * dt;
    const y1 = b.py[i]! + b.vy[i]! * dt;
    minX = Math.min(minX, b.px[i]!, x1);
    maxX = Math.max(maxX, b.px[i]!, x1);
    minY = Math.min(minY, b.py[i]!, y1);
    maxY = Math.max(maxY, b.py[i]!, y1);
    rmax = Math.max(rmax, b.r[i]!);
  }
  const grid = n > 1 ? new BallGrid(n, minX, minY, maxX, maxY, 2 * rmax) : null;
  const scratch: number[] = [];
  const cands: number[] = [];

  /** Lists ball i in the grid over its straight path from `now` to the end of the step. */
  const place = (i: number, now: number) => {
    if (grid === null) return;
    const left = dt - now;
    const mx = b.vx[i]! * left;
    const my = b.vy[i]! * left;
    const px = b.px[i]!;
    const py = b.py[i]!;
    const pad = boxPad(b.r[i]!, Math.abs(px) + Math.abs(py) + Math.abs(mx) + Math.abs(my));
    grid.insert(
      i,
      (mx < 0 ? px + mx : px) - pad,
      (my < 0 ? py + my : py) - pad,
      (mx < 0 ? px : px + mx) + pad,
      (my < 0 ? py : py + my) + pad,
    );
  };

  /** Predicts ball i's contacts from `now` (its position is at `now`); `skip` is not tried. */
  const predict = (i: number, now: number, skip: number, onlyAbove: boolean) => {
    const left = dt - now;
    if (!(left > 0)) return;
    const px = b.px[i]!;
    const py = b.py[i]!;
    const vx = b.vx[i]!;
    const vy = b.vy[i]!;
    const r = b.r[i]!;
    const mx = vx * left;
    const my = vy * left;
    const moving = vx !== 0 || vy !== 0;
    if (moving) {
      const w = earliestWall(walls, index, px, py, r, mx, my, scratch);
      if (w !== null) {
        const { t, normal, point } = w.hit;
        push(now + t * left, i, WALL, w.wall, normal.x, normal.y, point.x, point.y);
      }
      if (sensors.length > 0) {
        const c = sensorCrossing(sensors, px, py, mx, my);
        if (c !== null) push(now + c.s * left, i, SENSOR, c.sensor, 0, 0, c.x, c.y);
      }
    }
    if (grid === null) return;
    grid.query(i, cands, onlyAbove);
    const speed = Math.hypot(vx, vy);
    for (let c = 0; c < cands.length; c++) {
      const j = cands[c]!;
      if (j === skip || !b.live[j]) continue;
      const wx = b.vx[j]!;
      const wy = b.vy[j]!;
      if (!moving && wx === 0 && wy === 0) continue;
      const h = now - tl[j]!;
      const qx = b.px[j]! + wx * h;
      const qy = b.py[j]! + wy * h;
      // Cheap reject: too far apart to meet within the time left.
      const reach = r + b.r[j]! + (speed + Math.hypot(wx, wy)) * left;
      const dx = px - qx;
      const dy = py - qy;
      if (dx * dx + dy * dy > reach * reach) continue;
      const hit = sweepCircles(
        { center: { x: px, y: py }, radius: r },
        { x: mx, y: my },
        { center: { x: qx, y: qy }, radius: b.r[j]! },
        { x: wx * left, y: wy * left },
      );
      if (hit !== null) {
        push(now + hit.t * left, i, j, -1, hit.normal.x, hit.normal.y, hit.point.x, hit.point.y);
      }
    }
  };

  /** Moves ball i to time t along its straight path. */
  const moveTo = (i: number, t: number) => {
    const h = t - tl[i]!;
    if (h !== 0) {
      b.px[i] = b.px[i]! + b.vx[i]! * h;
      b.py[i] = b.py[i]! + b.vy[i]! * h;
    }
    tl[i] = t;
  };

  for (let i = 0; i < n; i++) if (b.live[i]) place(i, 0);
  for (let i = 0; i < n; i++) if (b.live[i]) predict(i, 0, -1, true);

  let resolved = 0;
  let capped = false;
  let end = dt;
  while (queue.length > 0) {
    const id = queue.pop()!;
    const a = evA[id]!;
    const other = evB[id]!;
    if (!b.live[a] || count[a] !== evCA[id]) continue;
    if (other >= 0 && (!b.live[other] || count[other] !== evCB[id])) continue;
    const t = evTime[id]!;
    if (resolved >= maxEvents) {
      capped = true;
      end = t;
      break;
    }
    resolved++;
    moveTo(a, t);
    const before = { x: b.vx[a]!, y: b.vy[a]! };
    const position = { x: b.px[a]!, y: b.py[a]! };
    const nx = evNX[id]!;
    const ny = evNY[id]!;
    const point = { x: evQX[id]!, y: evQY[id]! };
    if (other === SENSOR) {
      b.live[a] = 0;
      b.px[a] = point.x;
      b.py[a] = point.y;
      count[a]!++;
      grid?.remove(a);
      captured.push({ ball: a, sensor: evWhich[id]!, time: t, position: point });
      continue;
    }
    if (other === WALL) {
      const normal = { x: nx, y: ny };
      const v = bounce(before, normal, wallE);
      b.vx[a] = v.x;
      b.vy[a] = v.y;
      if (position.x === point.x && position.y === point.y) {
        b.px[a] = point.x + nx * b.r[a]!;
        b.py[a] = point.y + ny * b.r[a]!;
      }
      hits.push({
        time: t,
        ball: a,
        kind: 'wall',
        index: evWhich[id]!,
        point,
        normal,
        position,
        before,
        after: v,
        otherPosition: null,
        otherBefore: null,
        otherAfter: null,
      });
      count[a]!++;
      place(a, t);
      predict(a, t, -1, false);
      continue;
    }
    moveTo(other, t);
    const otherBefore = { x: b.vx[other]!, y: b.vy[other]! };
    bouncePair(b, a, other, nx, ny, ballE);
    hits.push({
      time: t,
      ball: a,
      kind: 'ball',
      index: other,
      point,
      normal: { x: nx, y: ny },
      position,
      before,
      after: { x: b.vx[a]!, y: b.vy[a]! },
      otherPosition: { x: b.px[other]!, y: b.py[other]! },
      otherBefore,
      otherAfter: { x: b.vx[other]!, y: b.vy[other]! },
    });
    count[a]!++;
    count[other]!++;
    place(a, t);
    place(other, t);
    predict(a, t, other, false);
    predict(other, t, a, false);
  }
  for (let i = 0; i < n; i++) if (b.live[i]) moveTo(i, end);
  return { hits, captured, capped, timeLeft: capped ? dt - end : 0 };
}
