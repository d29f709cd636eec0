/**
 * The one swept time-of-impact loop: an event-driven step (the classic hard-disc event loop of
 * molecular dynamics, Alder & Wainwright 1959; the invalidation by per-ball event counters is
 * the one in Sedgewick & Wayne, Algorithms 4th ed., §6.1 "event-driven simulation"). advanceBall
 * ('swept', one ball, with Pong's movers), advanceBalls ('swept') and a BallWorld all run on it,
 * so a contact is found, decided and resolved one way for all of them.
 *
 * Each ball keeps its position at its own last event time tl[i] and moves in a straight line
 * from there, so the ball is at p + v·(t − tl) at any t until its next event. Predicted
 * contacts (ball–wall, ball–ball, ball–mover, ball–sensor), each with the event counters of its
 * balls at prediction time, go into a priority queue by time (eventHeap.ts). The loop pops the
 * earliest; if a counter has moved on since, a later contact of that ball changed its path, so
 * the event is stale and skipped. Otherwise the balls involved are moved to the time, resolved
 * (resolve.ts), their counters bumped, and only they are predicted again: against the walls
 * (every wall, or the index's cells, for one ball; the walls listed in its cell for many), the
 * movers, the sensors, and the balls in the 3×3 cells around its own (cellGrid.ts). Every
 * contact is resolved at its own time of impact, so nothing tunnels.
 *
 * Cells (the cell-crossing scheme of event-driven molecular dynamics; Rapaport, The Art of
 * Molecular Dynamics Simulation, §14.3; Marín, Risso & Cordero, J. Comput. Phys. 109, 1993).
 * Every ball is in exactly one cell of a grid whose cells are at least 2·rmax wide, the cell
 * its position is in, and moves to the next one by an event of its own (CROSS) when its path
 * reaches the cell's side. Two touching balls are at most 2·rmax apart, so in the same or
 * adjacent cells. So: after a contact a ball is predicted against the balls of the 3×3 cells
 * around its own; after a crossing only against the cells that just became adjacent (one row
 * or column of three); and a pair, once tested, stays predicted however the two move between
 * cells, since a crossing does not change a path (no counter moves). Pair predictions
 * therefore have no time limit but the step's (one call) or PAIR_SPAN (a world: 2^20 s, a
 * power of two, so the motion v·PAIR_SPAN is exact and the pair's time is the one v·1 would
 * give). The walls and sensors a ball may meet while in a cell are predicted until it leaves
 * the cell (each cell lists the walls within rmax of it), and again in the next.
 *
 * A step stops at maxEvents contacts: the balls wait where they are at the next contact's time
 * (`capped`, with `timeLeft`), so a trapped, Zeno-like state costs bounded work and says so.
 *
 * The solver is a class holding every buffer (bodies, event store, heap, cells, hit log) as
 * typed arrays grown by doubling, so a step allocates nothing while it runs; advanceBall and
 * advanceBalls reuse one module-level solver (sweptStep.ts), a world owns its own.
 */
import { CellGrid } from './cellGrid';
import { type CircleContact, cannotTouch, circlesContact, newCircleContact } from './circleContact';
import { CalendarQueue } from './calendarQueue';
import { EventHeap } from './eventHeap';
import { type MoverTouch, moverTouch } from './movers';
import { Resolver, type SweptScene } from './resolve';
import { sensorCrossing } from './sensors';
import { sweepCircles } from './sweep';
import { earliestAmong, earliestWall, newWallTouch } from './wallContacts';
import { WallList } from './wallIndex';

/** Kinds of event, stored in `other`: ≥ 0 another ball; WALL; SENSOR; MOVER; CROSS. */
export const WALL = -1;
export const SENSOR = -2;
export const MOVER = -3;
export const CROSS = -4;

/**
 * A world's pair predictions reach this far (seconds): far past any step and any epoch
 * (world.ts rebuilds within 256 steps), and a power of two, so v·PAIR_SPAN is exact.
 */
export const PAIR_SPAN = 2 ** 20;

/** Doubles (besides its time) and integers an event takes in the store. */
const EF = 4;
const EI = 5;

/** A crossing's direction, stored in `which`: the side of the cell the ball leaves by. */
const EAST = 0;
const WEST = 1;
const NORTH = 2;
const SOUTH = 3;
/** Not a crossing: the window's time limit (maxWindow) ends first, and the ball stays put. */
const STAY = 4;

const contact: CircleContact = newCircleContact();
const moverHit: MoverTouch = { t: 0, qx: 0, qy: 0, nx: 0, ny: 0 };

function grown(a: Float64Array<ArrayBuffer>, n: number): Float64Array<ArrayBuffer> {
  if (a.length >= n) return a;
  const b = new Float64Array(Math.max(n, 2 * a.length, 16));
  b.set(a);
  return b;
}

function grownInt(a: Int32Array<ArrayBuffer>, n: number): Int32Array<ArrayBuffer> {
  if (a.length >= n) return a;
  const b = new Int32Array(Math.max(n, 2 * a.length, 16));
  b.set(a);
  return b;
}

export class SweptSolver extends Resolver {
  /** Each ball's last event time, and when it next leaves its cell (absolute times). */
  tl = new Float64Array(0);
  until = new Float64Array(0);
  count = new Int32Array(0);
  // The event store, indexed by event id (the queue holds ids): its time (shared with the
  // queue, which reads keys from it), four doubles (normal, point) and five integers (ball,
  // other, which: the wall, sensor, mover or crossing side, and the two counters at
  // prediction), each group side by side so an event is read from few cache lines. Doubles
  // are written into these arrays by the callers of newEvent, never passed as arguments: a
  // call the engine does not inline boxes each double argument into a heap number.
  readonly times = { of: new Float64Array(64) };
  private evF = new Float64Array(64 * EF);
  private evI = new Int32Array(64 * EI);
  private evCap = 64;
  /** Ids of popped events, reused by later pushes (a persistent queue would grow otherwise). */
  private free = new Int32Array(64);
  private freeTop = 0;
  private evCount = 0;
  /** The queue: a binary heap for one step's few events, a calendar for a world's many. */
  readonly heap: EventHeap | CalendarQueue;

  constructor(calendar = false) {
    super();
    this.heap = calendar ? new CalendarQueue(this.times) : new EventHeap(this.times);
  }
  readonly cells = new CellGrid();
  /** Whether the balls are in the cells (several balls); one ball has no partners to find. */
  useCells = false;
  /** The end of every window the current run hands out (the step's end for one step). */
  horizon = Infinity;
  /**
   * How long the wall and sensor window of a ball that leaves its cell by no side lasts (one
   * ball, a border cell, at rest): a world's few steps, a step's dt.
   */
  maxWindow = Infinity;
  /** Counters for the benches: predictions, pair tests, crossings. */
  predictions = 0;
  pairTests = 0;
  crossings = 0;
  private readonly scratch = new WallList();
  private readonly wallHit = newWallTouch();
  /** What the last run did: stopped by the cap, and when it stopped. */
  capped = false;
  stoppedAt = 0;

  /**
   * Starts over with the balls in `this.b` (positions at time 0) among `scene`: empty queue and
   * hit log, every counter 0, no previous contact, no cells (layCells lays them).
   */
  reset(scene: SweptScene): void {
    this.scene = scene;
    const n = this.b.n;
    if (this.tl.length < n) {
      this.tl = grown(this.tl, n);
      this.until = grown(this.until, n);
      this.last = grown(this.last, n);
      this.count = grownInt(this.count, n);
    }
    const { tl, until, last, count } = this;
    for (let i = 0; i < n; i++) {
      tl[i] = 0;
      until[i] = 0;
      last[i] = -Infinity;
      count[i] = 0;
    }
    this.heap.clear();
    this.freeTop = 0;
    this.evCount = 0;
    this.log.clear();
    if (this.captures.length > 0) this.captures.length = 0;
    this.useCells = false;
  }

  /**
   * A fresh epoch at time `now`: every live ball moved to `now`, then every time measured from
   * there (the TC model's last contacts kept, re-based), the queue emptied. The bodies and the
   * scene stay; the caller lays the cells and predicts every ball again.
   */
  rebase(now: number): void {
    const n = this.b.n;
    for (let i = 0; i < n; i++) {
      if (this.b.live[i]) this.moveTo(i, now);
      this.tl[i] = 0;
      this.until[i] = 0;
      this.last[i] = this.last[i]! - now;
    }
    this.heap.clear();
    this.freeTop = 0;
    this.evCount = 0;
  }

  /**
   * Lays the cells over [minX, maxX] × [minY, maxY] (cells 2·rmax wide and a margin for the
   * rounding of the crossing times, cellGrid.ts), lists every live ball in the cell of its
   * position and every wall in the cells within rmax of it; one ball gets no cells. Windows end
   * by `horizon` (absolute) and last at most maxWindow.
   */
  layCells(
    minX: number,
    minY: number,
    maxX: number,
    maxY: number,
    horizon: number,
    maxWindow: number,
  ): void {
    const b = this.b;
    this.horizon = horizon;
    this.maxWindow = maxWindow;
    this.useCells = b.n > 1;
    if (!this.useCells) return;
    let rmax = 0;
    for (let i = 0; i < b.n; i++) if (b.r[i]! > rmax) rmax = b.r[i]!;
    this.cells.lay(minX, minY, maxX, maxY, rmax, b.n, this.scene.walls);
    for (let i = 0; i < b.n; i++) if (b.live[i]) this.cells.place(i, b.px[i]!, b.py[i]!);
  }

  /**
   * When ball i, at its position at `now`, next leaves its cell, and by which side (into
   * `crossSide`); for a ball that leaves by no side, maxWindow from now (STAY); the horizon
   * (and −1) when that comes first.
   */
  private crossing(i: number, now: number): number {
    this.crossSide = STAY;
    let t = Infinity;
    if (this.useCells) {
      const b = this.b;
      const cells = this.cells;
      const c = cells.cellOf[i]!;
      const ci = c % cells.nx;
      const cj = (c - ci) / cells.nx;
      const vx = b.vx[i]!;
      const vy = b.vy[i]!;
      // The sides between cells only: a border cell reaches out for ever (cellGrid.ts).
      if (vx > 0 && ci < cells.nx - 1) {
        const tx = (cells.minX + (ci + 1) * cells.cell - b.px[i]!) / vx;
        if (tx < t) {
          t = tx;
          this.crossSide = EAST;
        }
      } else if (vx < 0 && ci > 0) {
        const tx = (cells.minX + ci * cells.cell - b.px[i]!) / vx;
        if (tx < t) {
          t = tx;
          this.crossSide = WEST;
        }
      }
      if (vy > 0 && cj < cells.ny - 1) {
        const ty = (cells.minY + (cj + 1) * cells.cell - b.py[i]!) / vy;
        if (ty < t) {
          t = ty;
          this.crossSide = NORTH;
        }
      } else if (vy < 0 && cj > 0) {
        const ty = (cells.minY + cj * cells.cell - b.py[i]!) / vy;
        if (ty < t) {
          t = ty;
          this.crossSide = SOUTH;
        }
      }
    }
    // A ball that leaves by no side (one ball, a border cell, at rest) waits maxWindow. A
    // position a rounding past the side crosses at once.
    if (t === Infinity) {
      t = this.maxWindow;
      this.crossSide = STAY;
    }
    const at = now + (t > 0 ? t : 0);
    if (!(at < this.horizon)) {
      this.crossSide = -1;
      return this.horizon;
    }
    return at;
  }

  private crossSide = -1;

  /**
   * A new event of ball a with `other` (a ball, or WALL …) and `which`, its counters as they
   * are now; returns its id. The caller writes its time (times.of[id]) and its normal and point
   * (evF) and then queues it (heap.push(id)).
   */
  private newEvent(a: number, other: number, which: number): number {
    let id: number;
    if (this.freeTop > 0) id = this.free[--this.freeTop]!;
    else {
      id = this.evCount++;
      if (id >= this.evCap) this.growEvents();
    }
    const e = this.evI;
    const m = id * EI;
    e[m] = a;
    e[m + 1] = other;
    e[m + 2] = which;
    e[m + 3] = this.count[a]!;
    e[m + 4] = other >= 0 ? this.count[other]! : 0;
    return id;
  }

  private growEvents(): void {
    this.evCap *= 2;
    const times = new Float64Array(this.evCap);
    times.set(this.times.of);
    this.times.of = times;
    const f = new Float64Array(this.evCap * EF);
    f.set(this.evF);
    this.evF = f;
    const e = new Int32Array(this.evCap * EI);
    e.set(this.evI);
    this.evI = e;
    this.free = grownInt(this.free, this.evCap);
  }

  /**
   * Predicts ball i (its position is at `now`, it is in its cell): walls, sensors and movers
   * until it leaves the cell (until[i], set here) or the horizon, its crossing then, and the
   * balls in cells [i0, i1] × [j0, j1] (all of the 3×3 block around it after a contact; the
   * newly adjacent row or column after a crossing; none with −1) until the horizon or
   * PAIR_SPAN. `skip` is not tried; with `onlyAbove`, only balls of larger index (the first
   * prediction of every ball).
   */
  predict(
    i: number,
    now: number,
    skip: number,
    onlyAbove: boolean,
    i0: number,
    i1: number,
    j0: number,
    j1: number,
  ): void {
    const b = this.b;
    const scene = this.scene;
    this.predictions++;
    const end = this.crossing(i, now);
    const side = this.crossSide;
    this.until[i] = end;
    const left = end - now;
    const vx = b.vx[i]!;
    const vy = b.vy[i]!;
    const moving = vx !== 0 || vy !== 0;
    // The ball's own next event: the earliest of its wall, sensor and mover contacts in the
    // window and the window's end (its crossing). Only that one is pushed: whichever it is, the
    // ball is predicted again then, and the others' windows would end with it.
    let selfT = end;
    let selfKind = side >= 0 ? CROSS : 0;
    let selfWhich = side;
    let snx = 0;
    let sny = 0;
    let sqx = 0;
    let sqy = 0;
    if (moving && left > 0) {
      const px = b.px[i]!;
      const py = b.py[i]!;
      const r = b.r[i]!;
      const mx = vx * left;
      const my = vy * left;
      const w = this.wallHit;
      let t: number;
      if (this.useCells) {
        const cells = this.cells;
        const c = cells.cellOf[i]!;
        const from = cells.wallStart[c]!;
        const to = cells.wallStart[c + 1]!;
        t =
          to > from
            ? earliestAmong(
                scene.walls,
                scene.index,
                cells.wallIds,
                from,
                to,
                px,
                py,
                r,
                mx,
                my,
                null,
                w,
              )
            : -1;
      } else t = earliestWall(scene.walls, scene.index, px, py, r, mx, my, this.scratch, w);
      if (t >= 0 && now + t * left <= selfT) {
        selfT = now + t * left;
        selfKind = WALL;
        selfWhich = w.wall;
        snx = w.nx;
        sny = w.ny;
        sqx = w.qx;
        sqy = w.qy;
      }
      if (scene.sensors.length > 0) {
        const c = sensorCrossing(scene.sensors, px, py, mx, my);
        if (c !== null && now + c.s * left <= selfT) {
          selfT = now + c.s * left;
          selfKind = SENSOR;
          selfWhich = c.sensor;
          snx = 0;
          sny = 0;
          sqx = c.x;
          sqy = c.y;
        }
      }
      for (let k = 0; k < scene.movers.length; k++) {
        const m = scene.movers[k]!;
        const tm = moverTouch(m, px, py, r, mx, my, now, left, moverHit);
        if (tm >= 0 && now + tm * left < selfT) {
          const h = moverHit;
          selfT = now + tm * left;
          selfKind = MOVER;
          selfWhich = k;
          snx = h.nx;
          sny = h.ny;
          sqx = h.qx;
          sqy = h.qy;
        }
      }
    }
    if (selfKind !== 0) {
      const id = this.newEvent(i, selfKind, selfWhich);
      this.times.of[id] = selfT;
      const f = this.evF;
      const k = id * EF;
      f[k] = snx;
      f[k + 1] = sny;
      f[k + 2] = sqx;
      f[k + 3] = sqy;
      this.heap.push(id);
    }
    if (this.useCells && i0 >= 0) this.predictPairs(i, now, skip, onlyAbove, i0, i1, j0, j1);
  }

  /** predict's ball–ball part over the cells [i0, i1] × [j0, j1]. */
  private predictPairs(
    i: number,
    now: number,
    skip: number,
    onlyAbove: boolean,
    i0: number,
    i1: number,
    j0: number,
    j1: number,
  ): void {
    const b = this.b;
    const { head, next, nx: cols } = this.cells;
    const { tl } = this;
    const left = this.horizon < Infinity ? this.horizon - now : PAIR_SPAN;
    if (!(left > 0)) return;
    const px = b.px[i]!;
    const py = b.py[i]!;
    const r = b.r[i]!;
    const vx = b.vx[i]!;
    const vy = b.vy[i]!;
    const mx = vx * left;
    const my = vy * left;
    const moving = vx !== 0 || vy !== 0;
    let tests = 0;
    for (let gj = j0; gj <= j1; gj++) {
      for (let gi = i0; gi <= i1; gi++) {
        for (let j = head[gj * cols + gi]!; j >= 0; j = next[j]!) {
          if (j === i || j === skip || (onlyAbove && j < i)) continue;
          const wx = b.vx[j]!;
          const wy = b.vy[j]!;
          if (!moving && wx === 0 && wy === 0) continue;
          tests++;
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
          const io = contact;
          io.ax = px;
          io.ay = py;
          io.ra = r;
          io.max = mx;
          io.may = my;
          io.bx = qx;
          io.by = qy;
          io.rb = rj;
          io.mbx = mjx;
          io.mby = mjy;
          const t = circlesContact(io);
          if (t >= 0) {
            const id = this.newEvent(i, j, -1);
            this.times.of[id] = now + t * left;
            const f = this.evF;
            const k = id * EF;
            f[k] = io.nx;
            f[k + 1] = io.ny;
            f[k + 2] = io.px;
            f[k + 3] = io.py;
            this.heap.push(id);
          }
        }
      }
    }
    this.pairTests += tests;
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

  /** Predicts ball i against everything around it (after a contact, or to start with). */
  predictAll(i: number, now: number, skip: number, onlyAbove: boolean): void {
    if (!this.useCells) {
      this.predict(i, now, skip, onlyAbove, -1, -1, -1, -1);
      return;
    }
    const cells = this.cells;
    const c = cells.cellOf[i]!;
    const ci = c % cells.nx;
    const cj = (c - ci) / cells.nx;
    const i0 = ci > 0 ? ci - 1 : 0;
    const i1 = ci < cells.nx - 1 ? ci + 1 : ci;
    const j0 = cj > 0 ? cj - 1 : 0;
    const j1 = cj < cells.ny - 1 ? cj + 1 : cj;
    this.predict(i, now, skip, onlyAbove, i0, i1, j0, j1);
  }

  /**
   * Ball a leaves its cell by `side` at t: moved into the next cell and predicted there, against
   * only the cells that have just become adjacent (its other pairs stay predicted).
   */
  private cross(a: number, side: number, t: number): void {
    this.crossings++;
    this.moveTo(a, t);
    if (side === STAY) {
      this.predict(a, t, -1, false, -1, -1, -1, -1);
      return;
    }
    const cells = this.cells;
    const c = cells.cellOf[a]!;
    const ci = c % cells.nx;
    const cj = (c - ci) / cells.nx;
    const ni = side === EAST ? ci + 1 : side === WEST ? ci - 1 : ci;
    const nj = side === NORTH ? cj + 1 : side === SOUTH ? cj - 1 : cj;
    cells.move(a, nj * cells.nx + ni);
    // The row or column two cells on, in the direction of travel, is the one newly adjacent.
    const fi = side === EAST ? ni + 1 : side === WEST ? ni - 1 : -1;
    const fj = side === NORTH ? nj + 1 : side === SOUTH ? nj - 1 : -1;
    if (fi >= 0 && fi < cells.nx) {
      this.predict(a, t, -1, false, fi, fi, nj > 0 ? nj - 1 : 0, nj < cells.ny - 1 ? nj + 1 : nj);
    } else if (fj >= 0 && fj < cells.ny) {
      this.predict(a, t, -1, false, ni > 0 ? ni - 1 : 0, ni < cells.nx - 1 ? ni + 1 : ni, fj, fj);
    } else this.predict(a, t, -1, false, -1, -1, -1, -1);
  }

  /**
   * Resolves every valid event with a time ≤ `limit`, at most maxEvents of them, into the hit
   * log (times absolute; a caller subtracts its step's start). Sets `capped` and `stoppedAt`
   * (the step's `end` when not capped). Capped: every ball is moved to the time of the contact
   * it stopped at; otherwise the balls stay at their own last event times.
   */
  run(end: number, limit: number, maxEvents: number): void {
    const b = this.b;
    const heap = this.heap;
    // The event store is read through `this`: a prediction made below may grow (replace) it.
    let resolved = 0;
    let capped = false;
    let stoppedAt = end;
    while (heap.length > 0 && heap.peek() <= limit) {
      const id = heap.pop();
      this.free[this.freeTop++] = id;
      const e = this.evI;
      const m = id * EI;
      const a = e[m]!;
      const other = e[m + 1]!;
      if (!b.live[a] || this.count[a] !== e[m + 3]) continue;
      if (other >= 0 && (!b.live[other] || this.count[other] !== e[m + 4])) continue;
      const which = e[m + 2]!;
      const f = this.evF;
      const k = id * EF;
      const t = this.times.of[id]!;
      if (other === CROSS) {
        // Only the last crossing predicted is live (a later prediction moves until[a]).
        if (t === this.until[a]) this.cross(a, which, t);
        continue;
      }
      if (other === SENSOR) {
        this.moveTo(a, t);
        this.capture(a, which, t, f[k + 2]!, f[k + 3]!);
        continue;
      }
      if (resolved >= maxEvents) {
        capped = true;
        stoppedAt = t;
        break;
      }
      resolved++;
      this.moveTo(a, t);
      const nx = f[k]!;
      const ny = f[k + 1]!;
      const qx = f[k + 2]!;
      const qy = f[k + 3]!;
      if (other === WALL || other === MOVER) {
        if (other === WALL) this.resolveWall(a, which, t, nx, ny, qx, qy);
        else this.resolveMover(a, which, t, nx, ny, qx, qy);
        this.count[a]!++;
        this.predictAll(a, t, -1, false);
        continue;
      }
      this.moveTo(other, t);
      if (other < a) {
        // Named lower index first (whichever ball's prediction found it): the normal turns
        // round, and the point is on the other ball, the one predicted here.
        this.resolvePair(other, a, t, -nx, -ny, b.px[a]! - nx * b.r[a]!, b.py[a]! - ny * b.r[a]!);
      } else this.resolvePair(a, other, t, nx, ny, qx, qy);
      this.count[a]!++;
      this.count[other]!++;
      this.predictAll(a, t, other, false);
      this.predictAll(other, t, a, false);
    }
    if (capped) for (let i = 0; i < b.n; i++) if (b.live[i]) this.moveTo(i, stoppedAt);
    this.capped = capped;
    this.stoppedAt = stoppedAt;
  }

  /** Ball a's centre crossed sensor s at time t at (x, y): it stops taking part there. */
  private capture(a: number, s: number, t: number, x: number, y: number): void {
    const b = this.b;
    b.live[a] = 0;
    b.px[a] = x;
    b.py[a] = y;
    this.count[a]!++;
    if (this.useCells) this.cells.remove(a);
    this.captures.push({ ball: a, sensor: s, time: t, position: { x, y } });
  }
}
