/**
 * The event loop's cells (events.ts predicts and resolves on them).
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
 * A crossing is computed from the ball's stored position at its last event (tl), and moves
 * nothing: the ball's free flight stays one product p + v·(t − tl) from its last contact, as
 * in a step without cells, and only its cell changes. Internal to src/physics.
 */
import { CellGrid } from './cellGrid';
import { CROSS, EF, EI, EventStore } from './eventStore';
import { grownInt } from './grown';
import type { SweptScene } from './resolve';

/** A crossing's direction, stored in `which`: the side of the cell the ball leaves by. */
const EAST = 0;
const WEST = 1;
const NORTH = 2;
const SOUTH = 3;
/** Not a crossing: the window's time limit (maxWindow) ends first, and the ball stays put. */
export const STAY = 4;
/**
 * A pair event's `which` when it holds its ball's crossing (see pushCrossing); other pair
 * events have −1.
 */
export const HOLDS_CROSSING = 1;

export class CellEvents extends EventStore {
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
  crossings = 0;
  /** The block of cells a prediction scans, set by block() and enter(): −1 for none. */
  protected bi0 = -1;
  protected bi1 = -1;
  protected bj0 = -1;
  protected bj1 = -1;

  /**
   * Deferred crossings. A ball's crossing (its window's end, until[i]) is pushed with it only
   * when its prediction found no pair event before it. Otherwise the earliest such pair event
   * holds it (which = HOLDS_CROSSING; the side waits in side[i]): resolved, the contact predicts
   * the ball again; stale by the ball's own counter, a later contact did; stale by the other
   * ball's only, the ball's path stands and its crossing is pushed then, for the same time. So
   * every ball still has its crossing queued whenever its path could reach it, and most of the
   * crossings a contact would make stale are never queued (on the gas, n = 3000 at area
   * fraction 0.3, a fifth of all events: docs/lab.md, "Layouts tried, and fewer events").
   */
  protected side = new Int32Array(0);
  protected holder = -1;
  protected holderT = -Infinity;

  override reset(scene: SweptScene): void {
    super.reset(scene);
    this.useCells = false;
    if (this.side.length < this.b.n) this.side = grownInt(this.side, this.b.n);
  }

  /**
   * After predict found ball i's pairs: its crossing by `side` held by the earliest pair event
   * found before it (holder), or queued if there is none.
   */
  protected holdOrPushCrossing(i: number, side: number): void {
    if (this.holder >= 0) {
      this.side[i] = side;
      this.evI[this.holder * EI + 2] = HOLDS_CROSSING;
    } else this.pushCrossing(i, side);
  }

  /** Queues ball a's crossing by `side` at until[a] (its counter as it is now). */
  protected pushCrossing(a: number, side: number): void {
    const id = this.newEvent(a, CROSS, side);
    this.times.of[id] = this.until[a]!;
    const f = this.evF;
    const k = id * EF;
    f[k] = 0;
    f[k + 1] = 0;
    f[k + 2] = 0;
    f[k + 3] = 0;
    this.heap.push(id);
  }

  /**
   * Lays the cells over [minX, maxX] × [minY, maxY] (cells 2·rmax wide and a margin for the
   * rounding of the crossing times, cellGrid.ts), lists every live ball in the cell of its
   * position and every wall in the cells within rmax of it; one ball gets no cells. Windows end
   * by `horizon` (absolute) and last at most maxWindow. With `one`, a single cell holds every
   * ball: no crossings, and every prediction tests every pair.
   */
  layCells(
    minX: number,
    minY: number,
    maxX: number,
    maxY: number,
    horizon: number,
    maxWindow: number,
    one = false,
  ): void {
    const b = this.b;
    this.horizon = horizon;
    this.maxWindow = maxWindow;
    this.useCells = b.n > 1;
    if (!this.useCells) return;
    let rmax = 0;
    for (let i = 0; i < b.n; i++) if (b.r[i]! > rmax) rmax = b.r[i]!;
    this.cells.lay(minX, minY, maxX, maxY, rmax, b.n, this.scene.walls, one);
    for (let i = 0; i < b.n; i++) if (b.live[i]) this.cells.place(i, b.px[i]!, b.py[i]!);
  }

  /**
   * When ball i, predicted at time `at`, next leaves its cell (into crossAt), and by which side
   * (crossSide); for a ball that leaves by no side, maxWindow from `at` (STAY); the horizon (and
   * −1) when that comes first.
   */
  protected crossing(i: number): void {
    const now = this.at;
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
      // Times from the ball's last event (its stored position is at tl), so a crossing's time
      // is the same whichever prediction computes it. The sides between cells only: a border
      // cell reaches out for ever (cellGrid.ts).
      const t0 = this.tl[i]!;
      if (vx > 0 && ci < cells.nx - 1) {
        const tx = t0 + (cells.minX + (ci + 1) * cells.cell - b.px[i]!) / vx;
        if (tx < t) {
          t = tx;
          this.crossSide = EAST;
        }
      } else if (vx < 0 && ci > 0) {
        const tx = t0 + (cells.minX + ci * cells.cell - b.px[i]!) / vx;
        if (tx < t) {
          t = tx;
          this.crossSide = WEST;
        }
      }
      if (vy > 0 && cj < cells.ny - 1) {
        const ty = t0 + (cells.minY + (cj + 1) * cells.cell - b.py[i]!) / vy;
        if (ty < t) {
          t = ty;
          this.crossSide = NORTH;
        }
      } else if (vy < 0 && cj > 0) {
        const ty = t0 + (cells.minY + cj * cells.cell - b.py[i]!) / vy;
        if (ty < t) {
          t = ty;
          this.crossSide = SOUTH;
        }
      }
    }
    // A ball that leaves by no side (one ball, a border cell, at rest) waits maxWindow. A
    // position a rounding past the side crosses at once.
    let at: number;
    if (t === Infinity) {
      at = now + this.maxWindow;
      this.crossSide = STAY;
    } else at = t > now ? t : now;
    if (!(at < this.horizon)) {
      this.crossSide = -1;
      at = this.horizon;
    }
    this.crossAt = at;
  }

  /** crossing's answer: when, and by which side. */
  protected crossAt = 0;
  protected crossSide = -1;

  /** The 3×3 block of cells around ball i's (clipped to the grid) into bi0 … bj1. */
  protected block(i: number): void {
    const cells = this.cells;
    const c = cells.cellOf[i]!;
    const ci = c % cells.nx;
    const cj = (c - ci) / cells.nx;
    this.bi0 = ci > 0 ? ci - 1 : 0;
    this.bi1 = ci < cells.nx - 1 ? ci + 1 : ci;
    this.bj0 = cj > 0 ? cj - 1 : 0;
    this.bj1 = cj < cells.ny - 1 ? cj + 1 : cj;
  }

  /**
   * Ball a leaves its cell by `side` (not STAY): listed in the next cell, and bi0 … bj1 set to
   * the cells that have just become adjacent (the row or column two cells on in the direction
   * of travel; none past the grid's edge).
   */
  protected enter(a: number, side: number): void {
    this.crossings++;
    const cells = this.cells;
    const c = cells.cellOf[a]!;
    const ci = c % cells.nx;
    const cj = (c - ci) / cells.nx;
    const ni = side === EAST ? ci + 1 : side === WEST ? ci - 1 : ci;
    const nj = side === NORTH ? cj + 1 : side === SOUTH ? cj - 1 : cj;
    cells.move(a, nj * cells.nx + ni);
    const fi = side === EAST ? ni + 1 : side === WEST ? ni - 1 : -1;
    const fj = side === NORTH ? nj + 1 : side === SOUTH ? nj - 1 : -1;
    this.bi0 = this.bi1 = this.bj0 = this.bj1 = -1;
    if (fi >= 0 && fi < cells.nx) {
      this.bi0 = this.bi1 = fi;
      this.bj0 = nj > 0 ? nj - 1 : 0;
      this.bj1 = nj < cells.ny - 1 ? nj + 1 : nj;
    } else if (fj >= 0 && fj < cells.ny) {
      this.bi0 = ni > 0 ? ni - 1 : 0;
      this.bi1 = ni < cells.nx - 1 ? ni + 1 : ni;
      this.bj0 = this.bj1 = fj;
    }
  }
}
