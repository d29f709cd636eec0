/**
 * Sensors: segments a ball's centre may cross only from left to right, which captures it (a pool
 * pocket's mouth; a cushion line it could cross only by tunnelling).
 *
 * Derivation (Ericson, Real-Time Collision Detection, §5.1.9.1, with 2D cross products): for a
 * sensor from a to b, e = b − a, the side of a point p is c(p) = cross(e, p − a) (≥ 0 on the left
 * or on the line). Along p + s·m, c is linear: c(s) = c0 + s·cross(e, m). Starting on the left
 * (c0 ≥ 0) and moving right (cross(e, m) < 0), the line is crossed at s = c0 / −cross(e, m); the
 * crossing is on the segment when u = (p(s) − a)·e / e·e is in [0, 1].
 */
import type { Segment } from './shapes';

export type SensorCrossing = { sensor: number; s: number; x: number; y: number };

/** The earliest left-to-right crossing of any sensor by p + s·m, s ∈ [0, 1]; null if none. */
export function sensorCrossing(
  sensors: readonly Segment[],
  px: number,
  py: number,
  mx: number,
  my: number,
): SensorCrossing | null {
  let best: SensorCrossing | null = null;
  for (let k = 0; k < sensors.length; k++) {
    const { a, b } = sensors[k]!;
    const ex = b.x - a.x;
    const ey = b.y - a.y;
    const c0 = ex * (py - a.y) - ey * (px - a.x);
    const cm = ex * my - ey * mx;
    if (!(c0 >= 0) || !(cm < 0)) continue;
    let s = c0 / -cm;
    if (!(s <= 1)) continue;
    if (best !== null && s >= best.s) continue;
    if (s < 0) s = 0;
    const x = px + s * mx;
    const y = py + s * my;
    const ee = ex * ex + ey * ey;
    const u = ee > 0 ? ((x - a.x) * ex + (y - a.y) * ey) / ee : 0;
    if (u < 0 || u > 1) continue;
    best = { sensor: k, s, x, y };
  }
  return best;
}
