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
  readonly minX: number;
  readonly minY: number;
  readonly cell: number;
  readonly nx: number;
  readonly ny: number;
  private readonly head: Int32Array;
  private next: Int32Array;
  private entryBall: Int32Array;
  private entryGen: Int32Array;
  private used = 0;
  private readonly gen: Int32Array;
  private readonly rx0: Int32Array;
  private readonly rx1: Int32Array;
  private readonly ry0: Int32Array;
  private readonly ry1: Int32Array;
  private readonly mark: Int32Array;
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
    this.head = new Int32Array(this.nx * this.ny).fill(-1);
    const cap = Math.max(16, 4 * count);
    this.next = new Int32Array(cap);
    this.entryBall = new Int32Array(cap);
    this.entryGen = new Int32Array(cap);
    this.gen = new Int32Array(count);
    this.rx0 = new Int32Array(count);
    this.rx1 = new Int32Array(count).fill(-1);
    this.ry0 = new Int32Array(count);
    this.ry1 = new Int32Array(count).fill(-1);
    this.mark = new Int32Array(count);
  }

  private cellX(x: number): number {
    const i = Math.floor((x - this.minX) / this.cell);
    return i < 0 ? 0 : i >= this.nx ? this.nx - 1 : i;
  }

  private cellY(y: number): number {
    const j = Math.floor((y - this.minY) / this.cell);
    return j < 0 ? 0 : j >= this.ny ? this.ny - 1 : j;
  }

  private grow(): void {
    const cap = this.next.length * 2;
    const grow = (a: Int32Array) => {
      const b = new Int32Array(cap);
      b.set(a);
      return b;
    };
    this.next = grow(this.next);
    this.entryBall = grow(this.entryBall);
    this.entryGen = grow(this.entryGen);
  }

  /** Lists ball i in every cell of the box [x0, x1] × [y0, y1] (its old cells no longer count). */
  insert(i: number, x0: number, y0: number, x1: number, y1: number): void {
    const g = ++this.gen[i]!;
    const cx0 = this.cellX(x0);
    const cx1 = this.cellX(x1);
    const cy0 = this.cellY(y0);
    const cy1 = this.cellY(y1);
    this.rx0[i] = cx0;
    this.rx1[i] = cx1;
    this.ry0[i] = cy0;
    this.ry1[i] = cy1;
    for (let cy = cy0; cy <= cy1; cy++) {
      for (let cx = cx0; cx <= cx1; cx++) {
        if (this.used === this.next.length) this.grow();
        const e = this.used++;
        const c = cy * this.nx + cx;
        this.entryBall[e] = i;
        this.entryGen[e] = g;
        this.next[e] = this.head[c]!;
        this.head[c] = e;
      }
    }
  }

  /** Takes ball i out of the grid. */
  remove(i: number): void {
    this.gen[i]!++;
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
