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
 * Each ball's predictions cover a window [its prediction time, until[i]]. advanceBalls uses one
 * step's window (until = the step's end); a BallWorld (world.ts) looks a few steps ahead and
 * keeps the queue between steps, so a step re-predicts only the balls an event touched and the
 * balls whose window ends within it. Why no contact is missed: every live ball's window covers
 * the step being simulated (windows are renewed at a step's start when they end within it, and
 * an event's new window reaches at least the step's end); a contact of i and j at t* is found by
 * the later of their last predictions before t* (at tp ≤ t*), whose own window contains t*, and
 * whose grid query meets the other ball, listed over [its prediction time, its until] ∋ t*.
 *
 * A step stops at maxEvents contacts: the balls wait where they are at the next contact's time
 * (`capped`, with `timeLeft`), so a trapped, Zeno-like state costs bounded work and says so.
 * Degenerate contact: a centre exactly on a wall (distance 0 to the contact point) is moved
 * out along the contact normal after its bounce, to just touching, as in advanceBall.
 *
 * The solver is a class holding every buffer (event store, queue, grid, scratch lists), so a
 * step allocates only what it returns; advanceBalls reuses one module-level solver.
 */
import FlatQueue from 'flatqueue';
import { BallGrid } from './ballGrid';
import { type BallHit, type Bodies, type Capture, bouncePair } from './ballsTypes';
import { sensorCrossing } from './sensors';
import type { Segment } from './shapes';
import { type CircleContact, cannotTouch, circlesContact } from './circleContact';
import { sweepCircles } from './sweep';

/** Where circlesContact leaves a pair's contact (read at once, before the next call). */
const contact: CircleContact = { nx: 0, ny: 0, px: 0, py: 0 };
import { bounce } from './vec2';
import { boxPad, earliestWall } from './wallContacts';
import type { WallIndex } from './wallIndex';

/** Kinds of event, stored in `other`: ≥ 0 another ball; WALL a wall; SENSOR a sensor. */
const WALL = -1;
const SENSOR = -2;

export type SweptStep = { hits: BallHit[]; captured: Capture[]; capped: boolean; timeLeft: number };

export class SweptSolver {
  b!: Bodies;
  index!: WallIndex;
  walls!: readonly Segment[];
  sensors: readonly Segment[] = [];
  wallE = 1;
  ballE = 1;
  /** Each ball's last event time, and the end of its prediction window (absolute times). */
  readonly tl: number[] = [];
  readonly until: number[] = [];
  readonly count: number[] = [];
  // The event store: parallel arrays indexed by event id; the queue holds ids.
  private readonly evTime: number[] = [];
  private readonly evA: number[] = [];
  private readonly evB: number[] = [];
  private readonly evWhich: number[] = []; // the wall or sensor index
  private readonly evCA: number[] = [];
  private readonly evCB: number[] = [];
  private readonly evNX: number[] = [];
  private readonly evNY: number[] = [];
  private readonly evQX: number[] = [];
  private readonly evQY: number[] = [];
  /** Ids of popped events, reused by later pushes (a persistent queue would grow otherwise). */
  private readonly free: number[] = [];
  private evCount = 0;
  readonly queue = new FlatQueue<number>();
  readonly grid = new BallGrid(0, 0, 0, 0, 0, 1);
  useGrid = false;
  private readonly scratch: number[] = [];
  private readonly cands: number[] = [];

  /** Starts over with bodies `b` (positions at time 0): empty queue, every counter 0. */
  reset(
    b: Bodies,
    index: WallIndex,
    wallE: number,
    ballE: number,
    sensors: readonly Segment[],
  ): void {
    this.b = b;
    this.index = index;
    this.walls = index.walls;
    this.wallE = wallE;
    this.ballE = ballE;
    this.sensors = sensors;
    const n = b.n;
    zero(this.tl, n);
    zero(this.until, n);
    zero(this.count, n);
    this.queue.clear();
    this.free.length = 0;
    this.evCount = 0;
  }

  /**
   * Lays the grid out over [minX, maxX] × [minY, maxY] (later boxes are clamped to it) with
   * cells at least `minCell` wide; no grid for a single ball.
   */
  layGrid(minX: number, minY: number, maxX: number, maxY: number, minCell: number): void {
    this.useGrid = this.b.n > 1;
    if (this.useGrid) this.grid.reset(this.b.n, minX, minY, maxX, maxY, minCell);
  }

  private push(
    t: number,
    a: number,
    other: number,
    which: number,
    nx: number,
    ny: number,
    qx: number,
    qy: number,
  ): void {
    const id = this.free.length > 0 ? this.free.pop()! : this.evCount++;
    this.evTime[id] = t;
    this.evA[id] = a;
    this.evB[id] = other;
    this.evWhich[id] = which;
    this.evCA[id] = this.count[a]!;
    this.evCB[id] = other >= 0 ? this.count[other]! : 0;
    this.evNX[id] = nx;
    this.evNY[id] = ny;
    this.evQX[id] = qx;
    this.evQY[id] = qy;
    this.queue.push(id, t);
  }

  /** Lists ball i in the grid over its straight path from `now` to until[i]. */
  place(i: number, now: number): void {
    if (!this.useGrid) return;
    const b = this.b;
    const left = this.until[i]! - now;
    const mx = b.vx[i]! * left;
    const my = b.vy[i]! * left;
    const px = b.px[i]!;
    const py = b.py[i]!;
    const pad = boxPad(b.r[i]!, Math.abs(px) + Math.abs(py) + Math.abs(mx) + Math.abs(my));
    this.grid.insert(
      i,
      (mx < 0 ? px + mx : px) - pad,
      (my < 0 ? py + my : py) - pad,
      (mx < 0 ? px : px + mx) + pad,
      (my < 0 ? py : py + my) + pad,
    );
  }

  /**
   * Predicts ball i's contacts over [now, until[i]] (its position is at `now`); `skip` is not
   * tried; with `onlyAbove`, only balls of larger index (the first prediction of every ball).
   */
  predict(i: number, now: number, skip: number, onlyAbove: boolean): void {
    const b = this.b;
    const left = this.until[i]! - now;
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
      const w = earliestWall(this.walls, this.index, px, py, r, mx, my, this.scratch);
      if (w !== null) {
        const { t, normal, point } = w.hit;
        this.push(now + t * left, i, WALL, w.wall, normal.x, normal.y, point.x, point.y);
      }
      if (this.sensors.length > 0) {
        const c = sensorCrossing(this.sensors, px, py, mx, my);
        if (c !== null) this.push(now + c.s * left, i, SENSOR, c.sensor, 0, 0, c.x, c.y);
      }
    }
    if (!this.useGrid) return;
    const cands = this.grid.query(i, this.cands, onlyAbove);
    const tl = this.tl;
    for (let c = 0; c < cands.length; c++) {
      const j = cands[c]!;
      if (j === skip || !b.live[j]) continue;
      const wx = b.vx[j]!;
      const wy = b.vy[j]!;
      if (!moving && wx === 0 && wy === 0) continue;
      const h = now - tl[j]!;
      const qx = b.px[j]! + wx * h;
      const qy = b.py[j]! + wy * h;
      const rj = b.r[j]!;
      const mjx = wx * left;
      const mjy = wy * left;
      // A cheap reject on circlesContact's own first quantities (circleContact.ts).
      if (cannotTouch(px - qx, py - qy, mx - mjx, my - mjy, r + rj)) continue;
      // sweepCircles without its objects (its check is done: bodies are finite); the sum
      // check guards the one case it still refuses, coordinates whose sum overflows.
      if (!Number.isFinite(px + py + qx + qy + mx + my + mjx + mjy + r + rj)) {
        sweepCircles(
          { center: { x: px, y: py }, radius: r },
          { x: mx, y: my },
          { center: { x: qx, y: qy }, radius: rj },
          { x: mjx, y: mjy },
        );
      }
      const t = circlesContact(px, py, r, mx, my, qx, qy, rj, mjx, mjy, contact);
      if (t >= 0) {
        this.push(now + t * left, i, j, -1, contact.nx, contact.ny, contact.px, contact.py);
      }
    }
  }

  /** Moves ball i to time t along its straight path. */
  moveTo(i: number, t: number): void {
    const b = this.b;
    const h = t - this.tl[i]!;
    if (h !== 0) {
      b.px[i] = b.px[i]! + b.vx[i]! * h;
      b.py[i] = b.py[i]! + b.vy[i]! * h;
    }
    this.tl[i] = t;
  }

  /**
   * Resolves every valid event with a time ≤ `limit`, at most maxEvents of them; hit and
   * capture times are reported as seconds after `start`, and a capped step's timeLeft is
   * `end` − the time it stopped at. An event's new predictions reach `window` (≥ end). Capped:
   * every ball is moved to the time of the contact it stopped at (`stoppedAt`); otherwise the
   * balls stay at their own last event times.
   */
  run(
    start: number,
    end: number,
    limit: number,
    window: number,
    maxEvents: number,
  ): SweptStep & { stoppedAt: number } {
    const b = this.b;
    const { queue, count, evTime, evA, evB, evNX, evNY, evQX, evQY, evWhich, evCA, evCB } = this;
    const hits: BallHit[] = [];
    const captured: Capture[] = [];
    let resolved = 0;
    let capped = false;
    let stoppedAt = end;
    while (queue.length > 0 && queue.peekValue()! <= limit) {
      const id = queue.pop()!;
      this.free.push(id);
      const a = evA[id]!;
      const other = evB[id]!;
      if (!b.live[a] || count[a] !== evCA[id]) continue;
      if (other >= 0 && (!b.live[other] || count[other] !== evCB[id])) continue;
      const t = evTime[id]!;
      if (resolved >= maxEvents) {
        capped = true;
        stoppedAt = t;
        break;
      }
      resolved++;
      this.moveTo(a, t);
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
        if (this.useGrid) this.grid.remove(a);
        captured.push({ ball: a, sensor: evWhich[id]!, time: t - start, position: point });
        continue;
      }
      if (other === WALL) {
        const normal = { x: nx, y: ny };
        const v = bounce(before, normal, this.wallE);
        b.vx[a] = v.x;
        b.vy[a] = v.y;
        if (position.x === point.x && position.y === point.y) {
          b.px[a] = point.x + nx * b.r[a]!;
          b.py[a] = point.y + ny * b.r[a]!;
        }
        hits.push({
          time: t - start,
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
        this.until[a] = window;
        this.place(a, t);
        this.predict(a, t, -1, false);
        continue;
      }
      this.moveTo(other, t);
      const otherBefore = { x: b.vx[other]!, y: b.vy[other]! };
      bouncePair(b, a, other, nx, ny, this.ballE);
      hits.push({
        time: t - start,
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
      this.until[a] = window;
      this.until[other] = window;
      this.place(a, t);
      this.place(other, t);
      this.predict(a, t, other, false);
      this.predict(other, t, a, false);
    }
    if (capped) for (let i = 0; i < b.n; i++) if (b.live[i]) this.moveTo(i, stoppedAt);
    return { hits, captured, capped, timeLeft: capped ? end - stoppedAt : 0, stoppedAt };
  }
}

function zero(a: number[], n: number): void {
  a.length = n;
  a.fill(0);
}

/** One solver for advanceBalls, reused call after call (calls never overlap: no re-entry). */
const shared = new SweptSolver();

/**
 * One swept step of `b` over [0, dt]: the grid spans every ball's box over the whole step, each
 * ball is predicted once (pairs with larger indices), and the events are resolved in time order.
 */
export function sweptBalls(
  b: Bodies,
  index: WallIndex,
  dt: number,
  wallE: number,
  ballE: number,
  maxEvents: number,
  sensors: readonly Segment[],
): SweptStep {
  const s = shared;
  s.reset(b, index, wallE, ballE, sensors);
  const n = b.n;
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
  s.layGrid(minX, minY, maxX, maxY, 2 * rmax);
  for (let i = 0; i < n; i++) s.until[i] = dt;
  for (let i = 0; i < n; i++) if (b.live[i]) s.place(i, 0);
  for (let i = 0; i < n; i++) if (b.live[i]) s.predict(i, 0, -1, true);
  // No time limit: a prediction now + t·(dt − now) may round an ulp past dt, and is resolved.
  const result = s.run(0, dt, Infinity, dt, maxEvents);
  for (let i = 0; i < n; i++) if (b.live[i]) s.moveTo(i, result.stoppedAt);
  s.b = EMPTY; // let the caller's bodies go
  return {
    hits: result.hits,
    captured: result.captured,
    capped: result.capped,
    timeLeft: result.timeLeft,
  };
}

const EMPTY: Bodies = { n: 0, px: [], py: [], vx: [], vy: [], r: [], live: [] };
