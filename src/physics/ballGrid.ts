/**
 * The balls' broad phase: a uniform grid (a cell list, as in molecular dynamics; Ericson,
 * Real-Time Collision Detection, §7.1) in which each ball is listed in every cell its box
 * covers. Two balls can touch only if their boxes share a cell, so a query looks at nearby balls
 * only. Internal to src/physics (advanceBalls' two families use it); it is scratch state of one
 * step, never seen outside.
 *
 * A ball is moved by inserting it again: its generation goes up, and entries with an old
 * generation are skipped (and unlinked) when a query meets them, so nothing is searched for.
 * Boxes partly outside the grid are clamped to the border cells, which keeps every overlap of
 * two boxes an overlap of their cell ranges, so no pair is lost.
 */

/** Cells per axis never exceed this; the total stays near the number of balls. */
const MAX_CELLS_PER_AXIS = 1024;

export class BallGrid {
  minX = 0;
  minY = 0;
  cell = 1;
  nx = 1;
  ny = 1;
  // Typed arrays with a write cursor, grown by doubling and kept between resets (a solver
  // reuses one grid step after step): no garbage, and nothing for the collector to scan.
  private head = new Int32Array(16);
  private next = new Int32Array(64);
  private entryBall = new Int32Array(64);
  private entryGen = new Int32Array(64);
  private top = 0;
  private gen = new Int32Array(16);
  private rx0 = new Int32Array(16);
  private rx1 = new Int32Array(16);
  private ry0 = new Int32Array(16);
  private ry1 = new Int32Array(16);
  private mark = new Int32Array(16);
  private stamp = 0;

  /**
   * A grid over [minX, maxX] × [minY, maxY] for `count` balls, with cells at least `minCell`
   * wide and about one ball per cell: cell = max(minCell, √(area / count)).
   */
  constructor(
    count: number,
    minX: number,
    minY: number,
    maxX: number,
    maxY: number,
    minCell: number,
  ) {
    this.reset(count, minX, minY, maxX, maxY, minCell);
  }

  /** Empties the grid and lays it out again as the constructor does (its arrays are reused). */
  reset(count: number, minX: number, minY: number, maxX: number, maxY: number, minCell: number) {
    const w = Math.max(maxX - minX, 0);
    const h = Math.max(maxY - minY, 0);
    let cell = Math.max(minCell, Math.sqrt((w * h) / Math.max(1, count)));
    cell = Math.max(cell, w / MAX_CELLS_PER_AXIS, h / MAX_CELLS_PER_AXIS);
    if (!(cell > 0) || !Number.isFinite(cell)) cell = 1;
    this.minX = minX;
    this.minY = minY;
    this.cell = cell;
    this.nx = Math.max(1, Math.min(MAX_CELLS_PER_AXIS, Math.ceil(w / cell)));
    this.ny = Math.max(1, Math.min(MAX_CELLS_PER_AXIS, Math.ceil(h / cell)));
    const cells = this.nx * this.ny;
    if (this.head.length < cells) this.head = new Int32Array(cells);
    this.head.fill(-1, 0, cells);
    if (this.gen.length < count) {
      this.gen = new Int32Array(count);
      this.rx0 = new Int32Array(count);
      this.rx1 = new Int32Array(count);
      this.ry0 = new Int32Array(count);
      this.ry1 = new Int32Array(count);
      this.mark = new Int32Array(count);
    }
    this.gen.fill(0, 0, count);
    this.rx0.fill(0, 0, count);
    this.rx1.fill(-1, 0, count);
    this.ry0.fill(0, 0, count);
    this.ry1.fill(-1, 0, count);
    this.mark.fill(0, 0, count);
    this.count = count;
    this.stamp = 0;
    this.top = 0;
  }

  private count = 0;

  /** How many entries the cell lists hold, stale ones included (a persistent solver compacts past a bound). */
  get entries(): number {
    return this.top;
  }

  private cellX(x: number): number {
    const i = Math.floor((x - this.minX) / this.cell);
    return i < 0 ? 0 : i >= this.nx ? this.nx - 1 : i;
  }

  private cellY(y: number): number {
    const j = Math.floor((y - this.minY) / this.cell);
    return j < 0 ? 0 : j >= this.ny ? this.ny - 1 : j;
  }

  /** Room for `extra` more entries (doubling). */
  private reserve(extra: number): void {
    const need = this.top + extra;
    if (need <= this.next.length) return;
    let size = this.next.length * 2;
    while (size < need) size *= 2;
    const grow = (a: Int32Array) => {
      const b = new Int32Array(size);
      b.set(a.subarray(0, this.top));
      return b;
    };
    this.next = grow(this.next);
    this.entryBall = grow(this.entryBall);
    this.entryGen = grow(this.entryGen);
  }

  /** Lists ball i in every cell of the box [x0, x1] × [y0, y1] (its old cells no longer count). */
  insert(i: number, x0: number, y0: number, x1: number, y1: number): void {
    const g = this.gen[i]! + 1;
    this.gen[i] = g;
    const cx0 = this.cellX(x0);
    const cx1 = this.cellX(x1);
    const cy0 = this.cellY(y0);
    const cy1 = this.cellY(y1);
    this.rx0[i] = cx0;
    this.rx1[i] = cx1;
    this.ry0[i] = cy0;
    this.ry1[i] = cy1;
    this.link(i, g, cx0, cx1, cy0, cy1);
  }

  /** Puts ball i (generation g) at the head of the list of every cell in [cx0, cx1] × [cy0, cy1]. */
  private link(i: number, g: number, cx0: number, cx1: number, cy0: number, cy1: number): void {
    this.reserve((cx1 - cx0 + 1) * (cy1 - cy0 + 1));
    const { head, next, entryBall, entryGen } = this;
    for (let cy = cy0; cy <= cy1; cy++) {
      for (let cx = cx0; cx <= cx1; cx++) {
        const e = this.top++;
        const c = cy * this.nx + cx;
        entryBall[e] = i;
        entryGen[e] = g;
        next[e] = head[c]!;
        head[c] = e;
      }
    }
  }

  /**
   * Drops the stale entries: every cell list is built again from each ball's current cells
   * (what insert recorded), so a grid kept across many steps stays as small as a fresh one.
   * The lists' order changes; their contents do not.
   */
  compact(): void {
    this.head.fill(-1, 0, this.nx * this.ny);
    this.top = 0;
    for (let i = 0; i < this.count; i++) {
      const g = this.gen[i]!;
      const cx0 = this.rx0[i]!;
      const cx1 = this.rx1[i]!;
      const cy0 = this.ry0[i]!;
      const cy1 = this.ry1[i]!;
      if (cx1 < cx0 || cy1 < cy0) continue;
      this.link(i, g, cx0, cx1, cy0, cy1);
    }
  }

  /** Takes ball i out of the grid. */
  remove(i: number): void {
    this.gen[i] = this.gen[i]! + 1;
    this.rx1[i] = -1;
    this.ry1[i] = -1;
  }

  /**
   * Appends to `out` (cleared first) every other ball whose box shares a cell with ball i's,
   * each once; with `above`, only balls with a larger index.
   */
  query(i: number, out: number[], above = false): number[] {
    out.length = 0;
    const s = ++this.stamp;
    this.mark[i] = s;
    const { head, next, entryBall, entryGen, gen, mark } = this;
    for (let cy = this.ry0[i]!; cy <= this.ry1[i]!; cy++) {
      for (let cx = this.rx0[i]!; cx <= this.rx1[i]!; cx++) {
        const c = cy * this.nx + cx;
        let prev = -1;
        let e = head[c]!;
        while (e !== -1) {
          const j = entryBall[e]!;
          const after = next[e]!;
          if (entryGen[e] !== gen[j]) {
            // A stale entry (the ball moved or left): unlink it.
            if (prev === -1) head[c] = after;
            else next[prev] = after;
          } else {
            if (mark[j] !== s && (!above || j > i)) {
              mark[j] = s;
              out.push(j);
            }
            prev = e;
          }
          e = after;
        }
      }
    }
    return out;
  }
}
