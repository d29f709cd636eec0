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

/**
 * crossesSensor's motion in (p, m) and answer out (sensor, s, x, y): fields of one record kept
 * by the caller, so the event loop passes no double to a call it may not inline (each would be
 * boxed into a new heap number, every prediction of every moving ball on a pool table).
 */
export type SensorProbe = {
  px: number;
  py: number;
  mx: number;
  my: number;
  sensor: number;
  s: number;
  x: number;
  y: number;
};

export function newSensorProbe(): SensorProbe {
  return { px: 0, py: 0, mx: 0, my: 0, sensor: -1, s: 0, x: 0, y: 0 };
}

/** The earliest left-to-right crossing of any sensor by p + s·m, s ∈ [0, 1]; null if none. */
export function sensorCrossing(
  sensors: readonly Segment[],
  px: number,
  py: number,
  mx: number,
  my: number,
): SensorCrossing | null {
  const io = scratch;
  io.px = px;
  io.py = py;
  io.mx = mx;
  io.my = my;
  return crossesSensor(sensors, io) ? { sensor: io.sensor, s: io.s, x: io.x, y: io.y } : null;
}

const scratch = newSensorProbe();

/** sensorCrossing on io's p and m: true, with the crossing in io, if a sensor is crossed. */
export function crossesSensor(sensors: readonly Segment[], io: SensorProbe): boolean {
  const px = io.px;
  const py = io.py;
  const mx = io.mx;
  const my = io.my;
  let found = false;
  let bs = 0;
  for (let k = 0; k < sensors.length; k++) {
    const { a, b } = sensors[k]!;
    const ex = b.x - a.x;
    const ey = b.y - a.y;
    const c0 = ex * (py - a.y) - ey * (px - a.x);
    const cm = ex * my - ey * mx;
    if (!(c0 >= 0) || !(cm < 0)) continue;
    let s = c0 / -cm;
    if (!(s <= 1)) continue;
    if (found && s >= bs) continue;
    if (s < 0) s = 0;
    const x = px + s * mx;
    const y = py + s * my;
    const ee = ex * ex + ey * ey;
    const u = ee > 0 ? ((x - a.x) * ex + (y - a.y) * ey) / ee : 0;
    if (u < 0 || u > 1) continue;
    found = true;
    bs = s;
    io.sensor = k;
    io.s = s;
    io.x = x;
    io.y = y;
  }
  return found;
}
