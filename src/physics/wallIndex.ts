/**
 * A static index of walls, built once and passed wherever a wall array is accepted: a uniform
 * grid of cells over the walls' bounding box (each wall listed in every cell its bounding box
 * covers), and the walls' shared end points (the joints that make a chain of segments smooth;
 * see joints.ts). A query for a box visits only the cells it covers, so the cost of a step does
 * not grow with walls far away (Ericson, Real-Time Collision Detection, §7.1 uniform grids).
 */
import type { Segment } from './shapes';
import { requireVec } from './validate';
import type { Vec2 } from './vec2';

export type WallIndex = Readonly<{
  kind: 'wallIndex';
  walls: readonly Segment[];
  /** The grid: origin, cell size, cells per axis; cell (i, j) lists walls cellWalls[cellStart[c] … cellStart[c + 1]). */
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
  cell: number;
  nx: number;
  ny: number;
  cellStart: readonly number[];
  cellWalls: readonly number[];
  /** Each wall's first covered cell (for reporting a wall once per query, below). */
  wallCellX: readonly number[];
  wallCellY: readonly number[];
  /**
   * For wall k: the far ends of the other walls that share its end a (jointsA[k]) or end b
   * (jointsB[k]), found by exact equality of the end points. Zero-length walls join nothing.
   */
  jointsA: readonly (readonly Vec2[])[];
  jointsB: readonly (readonly Vec2[])[];
  /** The same joints as wall indices, in increasing order (what the contact decision reads). */
  jointWallsA: readonly (readonly number[])[];
  jointWallsB: readonly (readonly number[])[];
}>;

/** Cells per axis never exceed this, so a huge, sparse layout still builds a small grid. */
const MAX_CELLS_PER_AXIS = 256;

/** True for a WallIndex, false for a plain wall array. */
export function isWallIndex(walls: readonly Segment[] | WallIndex): walls is WallIndex {
  return !Array.isArray(walls) && (walls as WallIndex).kind === 'wallIndex';
}

/**
 * Builds the index of `walls` (checked: RangeError naming a wall with a non-finite end). The
 * cell size is about √(area / walls), so there is about one wall per cell, bounded to
 * 256 × 256 cells.
 */
export function createWallIndex(walls: readonly Segment[]): WallIndex {
  if (!Array.isArray(walls)) throw new RangeError('walls must be an array of segments');
  for (let i = 0; i < walls.length; i++) {
    const w = walls[i];
    if (typeof w !== 'object' || w === null) throw new RangeError(`walls[${i}] must be a segment`);
    requireVec(`walls[${i}].a`, w.a);
    requireVec(`walls[${i}].b`, w.b);
  }
  const list = walls.slice();
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (const w of list) {
    minX = Math.min(minX, w.a.x, w.b.x);
    minY = Math.min(minY, w.a.y, w.b.y);
    maxX = Math.max(maxX, w.a.x, w.b.x);
    maxY = Math.max(maxY, w.a.y, w.b.y);
  }
  const n = list.length;
  if (n === 0) {
    minX = minY = maxX = maxY = 0;
  }
  const w = maxX - minX;
  const h = maxY - minY;
  const span = Math.max(w, h);
  let cell = n > 0 && w > 0 && h > 0 ? Math.sqrt((w * h) / n) : span / Math.max(1, n);
  cell = Math.max(cell, span / MAX_CELLS_PER_AXIS);
  if (!(cell > 0) || !Number.isFinite(cell)) cell = 1;
  const nx = Math.min(MAX_CELLS_PER_AXIS, Math.max(1, Math.ceil(w / cell)));
  const ny = Math.min(MAX_CELLS_PER_AXIS, Math.max(1, Math.ceil(h / cell)));
  const cx = (x: number) => clampCell(Math.floor((x - minX) / cell), nx);
  const cy = (y: number) => clampCell(Math.floor((y - minY) / cell), ny);
  // Counting sort of (cell, wall) pairs into one flat array.
  const counts = new Array<number>(nx * ny + 1).fill(0);
  const wallCellX: number[] = [];
  const wallCellY: number[] = [];
  const ranges: [number, number, number, number][] = [];
  for (const s of list) {
    const x0 = cx(Math.min(s.a.x, s.b.x));
    const x1 = cx(Math.max(s.a.x, s.b.x));
    const y0 = cy(Math.min(s.a.y, s.b.y));
    const y1 = cy(Math.max(s.a.y, s.b.y));
    ranges.push([x0, x1, y0, y1]);
    wallCellX.push(x0);
    wallCellY.push(y0);
    for (let j = y0; j <= y1; j++) for (let i = x0; i <= x1; i++) counts[j * nx + i]! += 1;
  }
  const cellStart = new Array<number>(nx * ny + 1).fill(0);
  for (let c = 0; c < nx * ny; c++) cellStart[c + 1] = cellStart[c]! + counts[c]!;
  const fill = cellStart.slice();
  const cellWalls = new Array<number>(cellStart[nx * ny]!).fill(0);
  ranges.forEach(([x0, x1, y0, y1], k) => {
    for (let j = y0; j <= y1; j++)
      for (let i = x0; i <= x1; i++) cellWalls[fill[j * nx + i]!++] = k;
  });
  const { jointsA, jointsB, jointWallsA, jointWallsB } = findJoints(list);
  return {
    kind: 'wallIndex',
    walls: list,
    minX,
    minY,
    maxX,
    maxY,
    cell,
    nx,
    ny,
    cellStart,
    cellWalls,
    wallCellX,
    wallCellY,
    jointsA,
    jointsB,
    jointWallsA,
    jointWallsB,
  };
}

function clampCell(i: number, n: number): number {
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/**
 * Shared end points by exact equality (a map keyed by the coordinates' text; −0 reads as 0, as
 * === has it), each list in increasing wall order: the same lists joints.ts neighboursAt scans
 * out of a plain array.
 */
function findJoints(walls: readonly Segment[]): {
  jointsA: Vec2[][];
  jointsB: Vec2[][];
  jointWallsA: number[][];
  jointWallsB: number[][];
} {
  const byPoint = new Map<string, { wall: number; end: 'a' | 'b' }[]>();
  const key = (p: Vec2) => `${p.x},${p.y}`;
  walls.forEach((w, k) => {
    if (w.a.x === w.b.x && w.a.y === w.b.y) return;
    for (const end of ['a', 'b'] as const) {
      const kk = key(w[end]);
      const list = byPoint.get(kk);
      if (list) list.push({ wall: k, end });
      else byPoint.set(kk, [{ wall: k, end }]);
    }
  });
  const jointsA: Vec2[][] = walls.map(() => []);
  const jointsB: Vec2[][] = walls.map(() => []);
  const jointWallsA: number[][] = walls.map(() => []);
  const jointWallsB: number[][] = walls.map(() => []);
  for (const list of byPoint.values()) {
    if (list.length < 2) continue;
    for (const me of list) {
      const out = me.end === 'a' ? jointsA[me.wall]! : jointsB[me.wall]!;
      const ids = me.end === 'a' ? jointWallsA[me.wall]! : jointWallsB[me.wall]!;
      for (const other of list) {
        if (other.wall === me.wall) continue;
        const w = walls[other.wall]!;
        out.push(other.end === 'a' ? w.b : w.a);
        ids.push(other.wall);
      }
    }
  }
  return { jointsA, jointsB, jointWallsA, jointWallsB };
}

/**
 * Appends to `out` (cleared first) the index of every wall whose cells meet the box
 * [x0, x1] × [y0, y1], each once and in increasing order. A box that misses the walls' bounding
 * box gives none; one partly outside is clamped to the border cells (which still hold every wall
 * near that border). A wall listed in several cells is reported only from the first cell the
 * box and the wall share, (max(qx0, wx0), max(qy0, wy0)), so no marks are needed.
 */
export function queryWalls(
  index: WallIndex,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
  out: number[],
): number[] {
  const list = new WallList();
  const m = list.query(index, x0, y0, x1, y1);
  out.length = 0;
  for (let c = 0; c < m; c++) out.push(list.ids[c]!);
  return out;
}

/** queryWalls' answer in a reusable typed array (the solvers' hot path: no array to clear). */
export class WallList {
  ids = new Int32Array(16);

  /** Fills `ids` with queryWalls' walls for the box and returns how many. */
  query(index: WallIndex, x0: number, y0: number, x1: number, y1: number): number {
    if (x0 > index.maxX || x1 < index.minX || y0 > index.maxY || y1 < index.minY) return 0;
    if (!(x0 <= x1 && y0 <= y1)) return 0;
    const { minX, minY, cell, nx, ny, cellStart, cellWalls, wallCellX, wallCellY } = index;
    const qx0 = clampCell(Math.floor((x0 - minX) / cell), nx);
    const qx1 = clampCell(Math.floor((x1 - minX) / cell), nx);
    const qy0 = clampCell(Math.floor((y0 - minY) / cell), ny);
    const qy1 = clampCell(Math.floor((y1 - minY) / cell), ny);
    let ids = this.ids;
    let m = 0;
    for (let j = qy0; j <= qy1; j++) {
      for (let i = qx0; i <= qx1; i++) {
        const c = j * nx + i;
        for (let p = cellStart[c]!; p < cellStart[c + 1]!; p++) {
          const k = cellWalls[p]!;
          const wx = wallCellX[k]!;
          const wy = wallCellY[k]!;
          if (i === (wx > qx0 ? wx : qx0) && j === (wy > qy0 ? wy : qy0)) {
            if (m === ids.length) {
              const grown = new Int32Array(2 * m);
              grown.set(ids);
              this.ids = ids = grown;
            }
            ids[m++] = k;
          }
        }
      }
    }
    // Insertion sort: the lists are short, and wall order decides ties the way a plain array does.
    for (let a = 1; a < m; a++) {
      const v = ids[a]!;
      let b = a - 1;
      while (b >= 0 && ids[b]! > v) {
        ids[b + 1] = ids[b]!;
        b--;
      }
      ids[b + 1] = v;
    }
    return m;
  }
}
