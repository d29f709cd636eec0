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
 * Cells: cellEvents.ts (the cell-crossing scheme of Rapaport §14.3); the store and queue:
 * eventStore.ts.
 *
 * A step stops at maxEvents contacts: the balls wait where they are at the next contact's time
 * (`capped`, with `timeLeft`), so a trapped, Zeno-like state costs bounded work and says so.
 *
 * The solver is a class holding every buffer (bodies, event store, heap, cells, hit log) as
 * typed arrays grown by doubling, so a step allocates nothing while it runs; advanceBall and
 * advanceBalls reuse one module-level solver (sweptStep.ts), a world owns its own.
 */
import { HOLDS_CROSSING, STAY, CellEvents } from './cellEvents';
import { type CircleContact, cannotTouch, circlesContact, newCircleContact } from './circleContact';
import { newTouch } from './capsule';
import { CROSS, EF, EI, MOVER, SENSOR, WALL } from './eventStore';
import { type MoverTouch, moverTouch } from './movers';
import { crossesSensor, newSensorProbe } from './sensors';
import { sweepCircles } from './sweep';
import { earliestAmong, earliestWall, newWallTouch } from './wallContacts';
import { WallList } from './wallIndex';

export { CROSS, MOVER, SENSOR, WALL } from './eventStore';

/**
 * A world's pair predictions reach this far (seconds): far past any step and any epoch
 * (world.ts rebuilds within 256 steps), and a power of two, so v·PAIR_SPAN is exact.
 */
export const PAIR_SPAN = 2 ** 20;

const contact: CircleContact = newCircleContact();
const moverHit: MoverTouch = { t: 0, qx: 0, qy: 0, nx: 0, ny: 0 };

export class SweptSolver extends CellEvents {
  /** Counters for the benches: predictions and pair tests. */
  predictions = 0;
  pairTests = 0;
  private readonly scratch = new WallList();
  private readonly wallHit = newWallTouch();
  /** The wall tests' record: the ball's motion in, each touch out (capsule.ts Touch). */
  private readonly probe = newTouch();
  private readonly sensorProbe = newSensorProbe();
  /** What the last run did: stopped by the cap, and when it stopped. */
  capped = false;
  stoppedAt = 0;

  /**
   * Predicts ball i at time `at` (now, below; it is in its cell): walls, sensors and movers
   * until it leaves the cell (until[i], set here) or the horizon, its crossing then, and the
   * balls in cells [i0, i1] × [j0, j1] (all of the 3×3 block around it after a contact; the
   * newly adjacent row or column after a crossing; none with −1) until the horizon or
   * PAIR_SPAN. `skip` is not tried; with `onlyAbove`, only balls of larger index (the first
   * prediction of every ball).
   */
  private predict(
    i: number,
    skip: number,
    onlyAbove: boolean,
    i0: number,
    i1: number,
    j0: number,
    j1: number,
  ): void {
    const b = this.b;
    const scene = this.scene;
    const now = this.at;
    this.predictions++;
    this.crossing(i);
    const end = this.crossAt;
    const side = this.crossSide;
    this.until[i] = end;
    const left = end - now;
    const vx = b.vx[i]!;
    const vy = b.vy[i]!;
    const moving = vx !== 0 || vy !== 0;
    // The ball's own next event: the earliest of its wall, sensor and mover contacts in the
    // window and the window's end (its crossing). Only that one is queued (a crossing may wait
    // on a pair event, cellEvents.ts): the ball is predicted again then, ending the others.
    let selfT = end;
    let selfKind = side >= 0 ? CROSS : 0;
    let selfWhich = side;
    let snx = 0;
    let sny = 0;
    let sqx = 0;
    let sqy = 0;
    if (moving && left > 0) {
      // Where the ball is at `now`: on its path from its last event (a crossing does not move
      // it, so its free flight is one product from that event, as in one call).
      const h = now - this.tl[i]!;
      const px = h !== 0 ? b.px[i]! + vx * h : b.px[i]!;
      const py = h !== 0 ? b.py[i]! + vy * h : b.py[i]!;
      const r = b.r[i]!;
      const mx = vx * left;
      const my = vy * left;
      const w = this.wallHit;
      const q = this.probe;
      q.px = px;
      q.py = py;
      q.r = r;
      q.mx = mx;
      q.my = my;
      let found: boolean;
      if (this.useCells) {
        const cells = this.cells;
        const c = cells.cellOf[i]!;
        const from = cells.wallStart[c]!;
        const to = cells.wallStart[c + 1]!;
        found =
          to > from && earliestAmong(scene.walls, scene.index, cells.wallIds, from, to, q, null, w);
      } else found = earliestWall(scene.walls, scene.index, q, this.scratch, w);
      const t = w.t;
      if (found && now + t * left <= selfT) {
        selfT = now + t * left;
        selfKind = WALL;
        selfWhich = w.wall;
        snx = w.nx;
        sny = w.ny;
        sqx = w.qx;
        sqy = w.qy;
      }
      if (scene.sensors.length > 0) {
        const c = this.sensorProbe;
        c.px = px;
        c.py = py;
        c.mx = mx;
        c.my = my;
        if (crossesSensor(scene.sensors, c) && now + c.s * left <= selfT) {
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
    const crossingWaits = selfKind === CROSS && this.useCells && i0 >= 0;
    if (selfKind !== 0 && !crossingWaits) {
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
    this.holder = -1;
    this.holderT = crossingWaits ? selfT : -Infinity;
    if (this.useCells && i0 >= 0) this.predictPairs(i, skip, onlyAbove, i0, i1, j0, j1);
    if (crossingWaits) this.holdOrPushCrossing(i, selfWhich);
  }

  /** predict's ball–ball part over the cells [i0, i1] × [j0, j1]. */
  private predictPairs(
    i: number,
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
    const now = this.at;
    const left = this.horizon < Infinity ? this.horizon - now : PAIR_SPAN;
    if (!(left > 0)) return;
    const r = b.r[i]!;
    const vx = b.vx[i]!;
    const vy = b.vy[i]!;
    const hi = now - tl[i]!;
    const px = hi !== 0 ? b.px[i]! + vx * hi : b.px[i]!;
    const py = hi !== 0 ? b.py[i]! + vy * hi : b.py[i]!;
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
          if (circlesContact(io)) {
            const t = io.t;
            const id = this.newEvent(i, j, -1);
            const at = now + t * left;
            this.times.of[id] = at;
            if (at < this.holderT) {
              this.holderT = at;
              this.holder = id;
            }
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

  /** Predicts ball i at time `now` against everything around it (to start with). */
  predictAll(i: number, now: number, skip: number, onlyAbove: boolean): void {
    this.at = now;
    this.predictAround(i, skip, onlyAbove);
  }

  /** predictAll at time `at` (after a contact). */
  private predictAround(i: number, skip: number, onlyAbove: boolean): void {
    if (!this.useCells) {
      this.predict(i, skip, onlyAbove, -1, -1, -1, -1);
      return;
    }
    this.block(i);
    this.predict(i, skip, onlyAbove, this.bi0, this.bi1, this.bj0, this.bj1);
  }

  /**
   * Ball a's window ends at `at` by `side`: into the next cell and predicted there, against only
   * the cells that have just become adjacent (its other pairs stay predicted); STAY, its walls
   * and sensors predicted again where it is.
   */
  private cross(a: number, side: number): void {
    if (side === STAY) {
      this.predict(a, -1, false, -1, -1, -1, -1);
      return;
    }
    this.enter(a, side);
    this.predict(a, -1, false, this.bi0, this.bi1, this.bj0, this.bj1);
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
      this.release(id);
      const e = this.evI;
      const m = id * EI;
      const a = e[m]!;
      const other = e[m + 1]!;
      if (!b.live[a] || this.count[a] !== e[m + 3]) continue;
      const which = e[m + 2]!;
      if (other >= 0 && (!b.live[other] || this.count[other] !== e[m + 4])) {
        // Stale by the other ball only: a's path stands, and so does the crossing it held.
        if (which === HOLDS_CROSSING) this.pushCrossing(a, this.side[a]!);
        continue;
      }
      const f = this.evF;
      const k = id * EF;
      const t = this.times.of[id]!;
      if (other === CROSS) {
        // Only the last crossing predicted is live (a later prediction moves until[a]).
        if (t === this.until[a]) {
          this.at = t;
          this.cross(a, which);
        }
        continue;
      }
      if (other === SENSOR) {
        this.at = t;
        this.moveToAt(a);
        this.capture(a, which, f[k + 2]!, f[k + 3]!);
        continue;
      }
      if (resolved >= maxEvents) {
        capped = true;
        stoppedAt = t;
        break;
      }
      resolved++;
      this.at = t;
      this.moveToAt(a);
      const hit = this.hit;
      const nx = f[k]!;
      const ny = f[k + 1]!;
      hit[0] = nx;
      hit[1] = ny;
      hit[2] = f[k + 2]!;
      hit[3] = f[k + 3]!;
      if (other === WALL || other === MOVER) {
        if (other === WALL) this.resolveWall(a, which);
        else this.resolveMover(a, which);
        this.count[a]!++;
        this.predictAround(a, -1, false);
        continue;
      }
      this.moveToAt(other);
      if (other < a) {
        // Named lower index first (whichever ball's prediction found it): the normal turns
        // round, and the point is on the other ball, the one predicted here.
        hit[0] = -nx;
        hit[1] = -ny;
        hit[2] = b.px[a]! - nx * b.r[a]!;
        hit[3] = b.py[a]! - ny * b.r[a]!;
        this.resolvePair(other, a);
      } else this.resolvePair(a, other);
      this.count[a]!++;
      this.count[other]!++;
      this.predictAround(a, other, false);
      this.predictAround(other, a, false);
    }
    if (capped) this.moveLiveTo(stoppedAt);
    this.capped = capped;
    this.stoppedAt = stoppedAt;
  }

  /** Ball a's centre crossed sensor s at time `at` at (x, y): it stops taking part there. */
  private capture(a: number, s: number, x: number, y: number): void {
    const t = this.at;
    const b = this.b;
    b.live[a] = 0;
    b.px[a] = x;
    b.py[a] = y;
    this.count[a]!++;
    if (this.useCells) this.cells.remove(a);
    this.captures.push({ ball: a, sensor: s, time: t, position: { x, y } });
  }
}
