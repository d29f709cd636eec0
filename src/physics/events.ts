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
 * balls at prediction time, go into a priority queue by time. The loop pops the earliest; if a
 * counter has moved on since, a later contact of that ball changed its path, so the event is
 * stale and skipped. Otherwise the balls involved are moved to the time, resolved
 * (resolve.ts), their counters bumped, and only they are predicted again: against the walls
 * (wallContacts.ts earliestWall: every wall of an array, or those in the cells of a WallIndex
 * their swept box reaches), the movers, the sensors, and the balls in the grid cells it covers
 * (BallGrid). Every contact is thus resolved at its own time of impact, so nothing tunnels.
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
 *
 * The solver is a class holding every buffer (bodies, event store, queue, grid, hit log), so a
 * step allocates nothing while it runs; advanceBall and advanceBalls reuse one module-level
 * solver (calls never overlap), a world owns its own.
 */
import FlatQueue from 'flatqueue';
import { BallGrid } from './ballGrid';
import { type CircleContact, cannotTouch, circlesContact } from './circleContact';
import { type MoverTouch, moverTouch } from './movers';
import { Resolver, type SweptScene } from './resolve';
import { sensorCrossing } from './sensors';
import { sweepCircles } from './sweep';
import { boxPad, earliestWall, newWallTouch } from './wallContacts';
import { WallList } from './wallIndex';

/** Kinds of event, stored in `other`: ≥ 0 another ball; WALL a wall; SENSOR; MOVER. */
export const WALL = -1;
export const SENSOR = -2;
export const MOVER = -3;

const contact: CircleContact = { nx: 0, ny: 0, px: 0, py: 0 };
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
  /** Each ball's last event time, and the end of its prediction window (absolute times). */
  tl = new Float64Array(0);
  until = new Float64Array(0);
  count = new Int32Array(0);
  // The event store: parallel typed arrays indexed by event id; the queue holds ids.
  private evTime = new Float64Array(64);
  private evA = new Int32Array(64);
  private evB = new Int32Array(64);
  private evWhich = new Int32Array(64); // the wall, sensor or mover
  private evCA = new Int32Array(64);
  private evCB = new Int32Array(64);
  private evNX = new Float64Array(64);
  private evNY = new Float64Array(64);
  private evQX = new Float64Array(64);
  private evQY = new Float64Array(64);
  /** Ids of popped events, reused by later pushes (a persistent queue would grow otherwise). */
  private free = new Int32Array(64);
  private freeTop = 0;
  private evCount = 0;
  readonly queue = new FlatQueue<number>();
  readonly grid = new BallGrid(0, 0, 0, 0, 0, 1);
  useGrid = false;
  private readonly scratch = new WallList();
  private readonly cands: number[] = [];
  private readonly wallHit = newWallTouch();
  /** What the last run did: stopped by the cap, and when it stopped. */
  capped = false;
  stoppedAt = 0;

  /**
   * Starts over with the balls in `this.b` (positions at time 0) among `scene`: empty queue and
   * hit log, every counter 0, no previous contact.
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
    this.queue.clear();
    this.freeTop = 0;
    this.evCount = 0;
    this.log.clear();
    if (this.captures.length > 0) this.captures.length = 0;
  }

  /**
   * A fresh epoch at time `now`: every live ball moved to `now`, then every time measured from
   * there (the TC model's last contacts kept, re-based), the queue emptied. The bodies and the
   * scene stay; the caller predicts every ball again.
   */
  rebase(now: number): void {
    const n = this.b.n;
    for (let i = 0; i < n; i++) {
      if (this.b.live[i]) this.moveTo(i, now);
      this.tl[i] = 0;
      this.until[i] = 0;
      this.last[i] = this.last[i]! - now;
    }
    this.queue.clear();
    this.freeTop = 0;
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
    let id: number;
    if (this.freeTop > 0) id = this.free[--this.freeTop]!;
    else {
      id = this.evCount++;
      if (id >= this.evTime.length) this.growEvents();
    }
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

  private growEvents(): void {
    const n = 2 * this.evTime.length;
    this.evTime = grown(this.evTime, n);
    this.evA = grownInt(this.evA, n);
    this.evB = grownInt(this.evB, n);
    this.evWhich = grownInt(this.evWhich, n);
    this.evCA = grownInt(this.evCA, n);
    this.evCB = grownInt(this.evCB, n);
    this.evNX = grown(this.evNX, n);
    this.evNY = grown(this.evNY, n);
    this.evQX = grown(this.evQX, n);
    this.evQY = grown(this.evQY, n);
    this.free = grownInt(this.free, n);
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
    const scene = this.scene;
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
      const w = this.wallHit;
      const t = earliestWall(scene.walls, scene.index, px, py, r, mx, my, this.scratch, w);
      if (t >= 0) this.push(now + t * left, i, WALL, w.wall, w.nx, w.ny, w.qx, w.qy);
      if (scene.sensors.length > 0) {
        const c = sensorCrossing(scene.sensors, px, py, mx, my);
        if (c !== null) this.push(now + c.s * left, i, SENSOR, c.sensor, 0, 0, c.x, c.y);
      }
    }
    for (let k = 0; k < scene.movers.length; k++) {
      const m = scene.movers[k]!;
      const t = moverTouch(m, px, py, r, mx, my, now, left, moverHit);
      if (t >= 0) {
        const h = moverHit;
        this.push(now + t * left, i, MOVER, k, h.nx, h.ny, h.qx, h.qy);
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
   * Resolves every valid event with a time ≤ `limit`, at most maxEvents of them, into the hit
   * log (times absolute; a caller subtracts its step's start). An event's new predictions reach
   * `window`. Sets `capped` and `stoppedAt` (the step's `end` when not capped). Capped: every
   * ball is moved to the time of the contact it stopped at; otherwise the balls stay at their
   * own last event times.
   */
  run(end: number, limit: number, window: number, maxEvents: number): void {
    const b = this.b;
    const queue = this.queue;
    // The event store is read through `this`: a prediction made below may grow (replace) it.
    let resolved = 0;
    let capped = false;
    let stoppedAt = end;
    while (queue.length > 0 && queue.peekValue()! <= limit) {
      const id = queue.pop()!;
      this.free[this.freeTop++] = id;
      const a = this.evA[id]!;
      const other = this.evB[id]!;
      if (!b.live[a] || this.count[a] !== this.evCA[id]) continue;
      if (other >= 0 && (!b.live[other] || this.count[other] !== this.evCB[id])) continue;
      const t = this.evTime[id]!;
      if (other === SENSOR) {
        this.moveTo(a, t);
        this.capture(a, this.evWhich[id]!, t, this.evQX[id]!, this.evQY[id]!);
        continue;
      }
      if (resolved >= maxEvents) {
        capped = true;
        stoppedAt = t;
        break;
      }
      resolved++;
      this.moveTo(a, t);
      const nx = this.evNX[id]!;
      const ny = this.evNY[id]!;
      if (other === WALL || other === MOVER) {
        if (other === WALL)
          this.resolveWall(a, this.evWhich[id]!, t, nx, ny, this.evQX[id]!, this.evQY[id]!);
        else this.resolveMover(a, this.evWhich[id]!, t, nx, ny, this.evQX[id]!, this.evQY[id]!);
        this.count[a]!++;
        this.until[a] = window;
        this.place(a, t);
        this.predict(a, t, -1, false);
        continue;
      }
      this.moveTo(other, t);
      this.resolvePair(a, other, t, nx, ny, this.evQX[id]!, this.evQY[id]!);
      this.count[a]!++;
      this.count[other]!++;
      this.until[a] = window;
      this.until[other] = window;
      this.place(a, t);
      this.place(other, t);
      this.predict(a, t, other, false);
      this.predict(other, t, a, false);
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
    if (this.useGrid) this.grid.remove(a);
    this.captures.push({ ball: a, sensor: s, time: t, position: { x, y } });
  }
}
