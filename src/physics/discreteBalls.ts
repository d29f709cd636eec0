/**
 * advanceBalls' discrete family ('discrete', 'pushout', 'substep'): for each of `count`
 * sub-steps of h = dt / count,
 * 1. move every ball by v·h;
 * 2. for each ball, bounce off every wall it overlaps and approaches (wallContacts.ts
 *    discreteWall, the worksheet's check; pushout also moves it out to just touching);
 * 3. for each overlapping, approaching pair (found with the ball grid, taken in increasing index
 *    order as a plain double loop would), bounce the pair (bouncePair); pushout also separates
 *    it along the normal, half the overlap each; centres that meet exactly take
 *    coincidentNormal;
 * 4. a ball whose centre crossed a sensor during the sub-step is captured at the crossing.
 * A centre exactly on a wall takes the face facing against its motion; the next move carries it
 * off, so nothing repeats within a sub-step and nothing freezes.
 */
import { BallGrid } from './ballGrid';

/** One grid, laid out again by every pass (a pass never re-enters another). */
const sharedGrid = new BallGrid(0, 0, 0, 0, 0, 1);
import {
  type BallHit,
  type Bodies,
  type Capture,
  bouncePair,
  coincidentNormal,
} from './ballsTypes';
import { sensorCrossing } from './sensors';
import type { Segment } from './shapes';
import { type Probe, boxPad, discreteWall, wallsNear } from './wallContacts';
import type { WallIndex } from './wallIndex';

export function discreteBalls(
  b: Bodies,
  index: WallIndex,
  dt: number,
  count: number,
  wallE: number,
  ballE: number,
  pushOut: boolean,
  sensors: readonly Segment[],
): { hits: BallHit[]; captured: Capture[]; capped: false; timeLeft: 0 } {
  const h = dt / count;
  const hits: BallHit[] = [];
  const captured: Capture[] = [];
  const walls = index.walls;
  const probe: Probe = { px: 0, py: 0, vx: 0, vy: 0, r: 0 };
  const scratch: number[] = [];
  const cands: number[] = [];
  const x0: number[] = new Array<number>(b.n).fill(0);
  const y0: number[] = new Array<number>(b.n).fill(0);
  for (let k = 0; k < count; k++) {
    const time = (k + 1) * h;
    let rmax = 0;
    for (let i = 0; i < b.n; i++) {
      if (!b.live[i]) continue;
      x0[i] = b.px[i]!;
      y0[i] = b.py[i]!;
      b.px[i] = b.px[i]! + b.vx[i]! * h;
      b.py[i] = b.py[i]! + b.vy[i]! * h;
      if (b.r[i]! > rmax) rmax = b.r[i]!;
    }
    // 2. walls
    for (let i = 0; i < b.n; i++) {
      if (!b.live[i]) continue;
      probe.px = b.px[i]!;
      probe.py = b.py[i]!;
      probe.vx = b.vx[i]!;
      probe.vy = b.vy[i]!;
      probe.r = b.r[i]!;
      const near = wallsNear(index, probe, scratch)!;
      for (let c = 0; c < near.length; c++) {
        const contact = discreteWall(walls, index, near[c]!, probe, wallE, pushOut);
        if (contact === null) continue;
        hits.push({
          time,
          ball: i,
          kind: 'wall',
          index: contact.wall,
          point: contact.point,
          normal: contact.normal,
          position: { x: probe.px, y: probe.py },
          before: contact.before,
          after: { x: probe.vx, y: probe.vy },
          otherPosition: null,
          otherBefore: null,
          otherAfter: null,
        });
      }
      b.px[i] = probe.px;
      b.py[i] = probe.py;
      b.vx[i] = probe.vx;
      b.vy[i] = probe.vy;
    }
    // 3. pairs
    if (b.n > 1) ballPairs(b, rmax, time, ballE, pushOut, hits, cands);
    // 4. sensors
    if (sensors.length > 0) {
      for (let i = 0; i < b.n; i++) {
        if (!b.live[i]) continue;
        const c = sensorCrossing(sensors, x0[i]!, y0[i]!, b.px[i]! - x0[i]!, b.py[i]! - y0[i]!);
        if (c === null) continue;
        b.live[i] = 0;
        b.px[i] = c.x;
        b.py[i] = c.y;
        captured.push({ ball: i, sensor: c.sensor, time: time - h + c.s * h, position: c });
      }
    }
  }
  return { hits, captured, capped: false, timeLeft: 0 };
}

function ballPairs(
  b: Bodies,
  rmax: number,
  time: number,
  ballE: number,
  pushOut: boolean,
  hits: BallHit[],
  cands: number[],
): void {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let live = 0;
  for (let i = 0; i < b.n; i++) {
    if (!b.live[i]) continue;
    live++;
    minX = Math.min(minX, b.px[i]!);
    maxX = Math.max(maxX, b.px[i]!);
    minY = Math.min(minY, b.py[i]!);
    maxY = Math.max(maxY, b.py[i]!);
  }
  if (live < 2) return;
  // Each ball listed over its centre ± 2r: pairs within reach now, and after the pushes of
  // this pass (each moves a ball by at most half an overlap, < r).
  const grid = sharedGrid;
  grid.reset(b.n, minX, minY, maxX, maxY, 4 * rmax);
  for (let i = 0; i < b.n; i++) {
    if (!b.live[i]) continue;
    const pad = boxPad(2 * b.r[i]!, Math.abs(b.px[i]!) + Math.abs(b.py[i]!));
    grid.insert(i, b.px[i]! - pad, b.py[i]! - pad, b.px[i]! + pad, b.py[i]! + pad);
  }
  for (let i = 0; i < b.n; i++) {
    if (!b.live[i]) continue;
    grid.query(i, cands, true);
    if (cands.length > 1) cands.sort((x, y) => x - y);
    for (let c = 0; c < cands.length; c++) {
      const j = cands[c]!;
      const dx = b.px[i]! - b.px[j]!;
      const dy = b.py[i]! - b.py[j]!;
      const d = Math.hypot(dx, dy);
      const R = b.r[i]! + b.r[j]!;
      if (d > R) continue;
      // Centres that meet exactly here take the coincident rule's normal.
      const [nx, ny] = d > 0 ? [dx / d, dy / d] : coincidentNormal(b, i, j);
      const before = { x: b.vx[i]!, y: b.vy[i]! };
      const otherBefore = { x: b.vx[j]!, y: b.vy[j]! };
      if (!bouncePair(b, i, j, nx, ny, ballE)) continue;
      if (pushOut) {
        const half = (R - d) / 2;
        b.px[i] = b.px[i]! + nx * half;
        b.py[i] = b.py[i]! + ny * half;
        b.px[j] = b.px[j]! - nx * half;
        b.py[j] = b.py[j]! - ny * half;
      }
      hits.push({
        time,
        ball: i,
        kind: 'ball',
        index: j,
        point: { x: b.px[j]! + nx * b.r[j]!, y: b.py[j]! + ny * b.r[j]! },
        normal: { x: nx, y: ny },
        position: { x: b.px[i]!, y: b.py[i]! },
        before,
        after: { x: b.vx[i]!, y: b.vy[i]! },
        otherPosition: { x: b.px[j]!, y: b.py[j]! },
        otherBefore,
        otherAfter: { x: b.vx[j]!, y: b.vy[j]! },
      });
    }
  }
}
