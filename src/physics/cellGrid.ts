/**
 * The event loop's neighbour search: a cell list (the linked-cell method of molecular dynamics;
 * Allen & Tildesley, Computer Simulation of Liquids, §5.3.2) in which every ball is in exactly
 * one cell and every cell lists the walls a ball in it could touch. Internal to src/physics;
 * events.ts moves a ball from cell to cell by its crossing events.
 *
 * Sizes. Two balls touch only within 2·rmax of each other, so with cells at least that wide
 * two touching balls are in the same or adjacent cells, and a 3×3 block finds every partner. A
 * ball's cell is its logical one (moved by crossings), whose side its position reaches only to
 * within the rounding of the crossing time, a few ulps of the coordinates: the cells are wider
 * than 2·rmax by BROAD_PHASE_MARGIN of the sizes (far above those ulps), and each cell lists
 * the walls within rmax plus the same margin of it (on the walls' boxes). Positions past the
 * grid's edge are in its border cells, which reach out for ever (events.ts never crosses out of
 * one), which keeps every touching pair adjacent. CELL_WIDTH (a multiple of 2·rmax) trades
 * partners per 3×3 block against crossings per distance travelled.
 *
 * The lists only choose which walls are asked; joints.ts decides every touch as it would for
 * the whole array, in increasing wall order. Flat typed arrays throughout, grown by doubling
 * and kept between lays: placing, moving and taking out a ball are O(1) (a doubly linked list
 * per cell), and nothing is ever stale.
 */
import type { Bodies } from './ballsTypes';
import type { Segment } from './shapes';
import type { WallIndex } from './wallIndex';
import { BROAD_PHASE_MARGIN } from './tolerance';
import { grownInt } from './grown';

/** Cells per axis never exceed this (a sparse scene then gets larger cells, never more). */
const MAX_CELLS_PER_AXIS = 2048;

/**
 * A cell's width in diameters of the largest ball: the contact range itself, the smallest that
 * keeps touching pairs adjacent (Rapaport §14.3 takes cells just wider than the interaction
 * range); a wider cell means more partners per 3×3 block for fewer crossings.
 */
const CELL_WIDTH = 1;

export class CellGrid {
  minX = 0;
  minY = 0;
  cell = 1;
  inv = 1;
  nx = 1;
  ny = 1;
  /** First ball of each cell (−1: none); per ball, its cell and its neighbours in the list. */
  head = new Int32Array(16);
  cellOf = new Int32Array(16);
  next = new Int32Array(16);
  prev = new Int32Array(16);
  /** Cell c's walls are wallIds[wallStart[c] … wallStart[c + 1]). */
  wallStart = new Int32Array(17);
  wallIds = new Int32Array(16);

  /** What the walls' lists were last filled for (a table laid again alike keeps them). */
  private wallsFor: readonly Segment[] | null = null;
  private wallsKey = new Float64Array(6);

  /**
   * Lays the grid over [minX, maxX] × [minY, maxY] for balls 0 … n − 1 of radius at most rmax
   * (none placed yet): cells CELL_WIDTH·2·rmax wide plus the margin (see the module comment),
   * at most MAX_CELLS_PER_AXIS a side, and every cell's walls; with `one`, a single cell over
   * everything (no crossings, every ball a partner of every other).
   */
  lay(
    minX: number,
    minY: number,
    maxX: number,
    maxY: number,
    rmax: number,
    n: number,
    walls: readonly Segment[],
    one = false,
  ): void {
    const margin =
      BROAD_PHASE_MARGIN *
      (Math.abs(minX) + Math.abs(minY) + Math.abs(maxX) + Math.abs(maxY) + 2 * rmax);
    const w = Math.max(maxX - minX, 0);
    const h = Math.max(maxY - minY, 0);
    let c = Math.max(
      CELL_WIDTH * 2 * rmax + margin,
      w / MAX_CELLS_PER_AXIS,
      h / MAX_CELLS_PER_AXIS,
      one ? Math.max(w, h) + margin : 0,
    );
    if (!(c > 0) || !Number.isFinite(c)) c = 1;
    this.minX = minX;
    this.minY = minY;
    this.cell = c;
    this.inv = 1 / c;
    this.nx = Math.max(1, Math.min(MAX_CELLS_PER_AXIS, Math.ceil(w / c)));
    this.ny = Math.max(1, Math.min(MAX_CELLS_PER_AXIS, Math.ceil(h / c)));
    const cells = this.nx * this.ny;
    this.head = grownInt(this.head, cells);
    this.head.fill(-1, 0, cells);
    this.cellOf = grownInt(this.cellOf, n);
    this.next = grownInt(this.next, n);
    this.prev = grownInt(this.prev, n);
    this.cellOf.fill(-1, 0, n);
    const k = this.wallsKey;
    const reach = rmax + margin;
    if (
      walls !== this.wallsFor ||
      k[0] !== minX ||
      k[1] !== minY ||
      k[2] !== c ||
      k[3] !== this.nx ||
      k[4] !== this.ny ||
      k[5] !== reach
    ) {
      this.fillWalls(walls, reach);
      this.wallsFor = walls;
      k.set([minX, minY, c, this.nx, this.ny, reach]);
    }
  }

  /** The cell column of x (clamped to the grid). */
  col(x: number): number {
    const i = Math.floor((x - this.minX) * this.inv);
    return i < 0 ? 0 : i >= this.nx ? this.nx - 1 : i;
  }

  /** The cell row of y (clamped to the grid). */
  row(y: number): number {
    const j = Math.floor((y - this.minY) * this.inv);
    return j < 0 ? 0 : j >= this.ny ? this.ny - 1 : j;
  }

  /** Lists ball i in the cell of (x, y), taking it out of the one it was in. */
  place(i: number, x: number, y: number): void {
    this.move(i, this.row(y) * this.nx + this.col(x));
  }

  /** Lists ball i in cell c, taking it out of the one it was in. */
  move(i: number, c: number): void {
    const old = this.cellOf[i]!;
    if (old === c) return;
    if (old >= 0) this.unlink(i, old);
    const h = this.head[c]!;
    this.next[i] = h;
    this.prev[i] = -1;
    if (h >= 0) this.prev[h] = i;
    this.head[c] = i;
    this.cellOf[i] = c;
  }

  /** Takes ball i out of the grid. */
  remove(i: number): void {
    const old = this.cellOf[i]!;
    if (old >= 0) this.unlink(i, old);
    this.cellOf[i] = -1;
  }

  private unlink(i: number, c: number): void {
    const p = this.prev[i]!;
    const q = this.next[i]!;
    if (p >= 0) this.next[p] = q;
    else this.head[c] = q;
    if (q >= 0) this.prev[q] = p;
  }

  /** Counting sort of (cell, wall) pairs: each wall in every cell whose box it comes near. */
  private fillWalls(walls: readonly Segment[], reach: number): void {
    const cells = this.nx * this.ny;
    const start = (this.wallStart = grownInt(this.wallStart, cells + 1));
    start.fill(0, 0, cells + 1);
    const ranges: number[] = [];
    for (let k = 0; k < walls.length; k++) {
      const s = walls[k]!;
      const size = Math.abs(s.a.x) + Math.abs(s.a.y) + Math.abs(s.b.x) + Math.abs(s.b.y);
      const pad = reach + BROAD_PHASE_MARGIN * (size + reach);
      const x0 = this.col(Math.min(s.a.x, s.b.x) - pad);
      const x1 = this.col(Math.max(s.a.x, s.b.x) + pad);
      const y0 = this.row(Math.min(s.a.y, s.b.y) - pad);
      const y1 = this.row(Math.max(s.a.y, s.b.y) + pad);
      ranges.push(x0, x1, y0, y1);
      for (let j = y0; j <= y1; j++) for (let i = x0; i <= x1; i++) start[j * this.nx + i + 1]!++;
    }
    for (let c = 0; c < cells; c++) start[c + 1] = start[c + 1]! + start[c]!;
    this.wallIds = grownInt(this.wallIds, start[cells]!);
    const fill = start.slice(0, cells);
    for (let k = 0; k < walls.length; k++) {
      const [x0, x1, y0, y1] = [
        ranges[4 * k]!,
        ranges[4 * k + 1]!,
        ranges[4 * k + 2]!,
        ranges[4 * k + 3]!,
      ];
      for (let j = y0; j <= y1; j++) {
        for (let i = x0; i <= x1; i++) this.wallIds[fill[j * this.nx + i]!++] = k;
      }
    }
  }
}

/** The box cells are laid over: the live balls where they are now, and the walls. */
export function cellBox(
  b: Bodies,
  index: WallIndex | null,
): { x0: number; y0: number; x1: number; y1: number } {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (let i = 0; i < b.n; i++) {
    if (!b.live[i]) continue;
    const x = b.px[i]!;
    const y = b.py[i]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  if (index !== null && index.walls.length > 0) {
    if (index.minX < x0) x0 = index.minX;
    if (index.maxX > x1) x1 = index.maxX;
    if (index.minY < y0) y0 = index.minY;
    if (index.maxY > y1) y1 = index.maxY;
  }
  if (!(x0 <= x1)) x0 = x1 = y0 = y1 = 0;
  return { x0, y0, x1, y1 };
}
