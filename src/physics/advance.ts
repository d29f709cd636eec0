/**
 * advanceBall: one time step of a ball among walls, by one of four collision methods, from the
 * worksheet's naive check to a continuous sweep that never tunnels.
 */
import { closestPointOnSegment } from './closest';
import type { Segment } from './shapes';
import { type Hit, sweepCircleSegment } from './sweep';
import { requireInteger, requireNonNegative, requireVec } from './validate';
import { type Vec2, unitOrNull } from './vec2';

/** A moving ball: centre position, velocity (world units per second) and radius. */
export type Ball = Readonly<{ position: Vec2; velocity: Vec2; radius: number }>;
/** The four collision methods (see advanceBall). */
export type Method = 'discrete' | 'pushout' | 'substep' | 'swept';
/** Every method, in order from cheapest and least safe to continuous. */
export const METHODS: readonly Method[] = ['discrete', 'pushout', 'substep', 'swept'];
/** Default number of sub-steps for 'substep'. */
export const DEFAULT_SUBSTEPS = 4;
/** Default cap on bounces within one step for 'swept'. */
export const DEFAULT_MAX_BOUNCES = 32;

export type StepOptions = Readonly<{
  method: Method;
  /** 'substep' only; default 4. */
  substeps?: number;
  /** The normal component kept on each bounce; default 1. */
  restitution?: number;
  /** 'swept' only; default 32. */
  maxBounces?: number;
}>;

/** The ball after the step and every contact it made, in order. A hit's t is the fraction of dt at which it was resolved. */
export type StepResult = Readonly<{ ball: Ball; hits: readonly Hit[] }>;

/**
 * Advances `ball` by `dt` seconds among `walls` with the chosen method:
 * - `discrete`: the worksheet's way — move by velocity·dt, then bounce off each wall the ball
 *   overlaps and approaches; the position stays where it is (so a long step tunnels).
 * - `pushout`: discrete, and also move the ball out along the normal until it just touches.
 * - `substep`: discrete done `substeps` times with dt / substeps.
 * - `swept`: continuous — move to the earliest time of impact over all walls, bounce, repeat with
 *   the time left, at most `maxBounces` times (then stay at the last contact for the rest of the
 *   step). Never tunnels and never ends a step overlapping a wall it approached.
 * Bounces use v' = v − (1 + e)(v·n)n. Bad input throws a RangeError naming the field.
 */
export function advanceBall(
  ball: Ball,
  walls: readonly Segment[],
  dt: number,
  options: StepOptions,
): StepResult {
  validate(ball, walls, dt, options);
  const e = options.restitution ?? 1;
  switch (options.method) {
    case 'discrete':
      return discreteSteps(ball, walls, dt, 1, e, false);
    case 'pushout':
      return discreteSteps(ball, walls, dt, 1, e, true);
    case 'substep':
      return discreteSteps(ball, walls, dt, options.substeps ?? DEFAULT_SUBSTEPS, e, false);
    case 'swept':
      return sweptStep(ball, walls, dt, e, options.maxBounces ?? DEFAULT_MAX_BOUNCES);
  }
}

function validate(ball: Ball, walls: readonly Segment[], dt: number, options: StepOptions): void {
  if (typeof ball !== 'object' || ball === null) throw new RangeError('ball must be an object');
  requireVec('ball.position', ball.position);
  requireVec('ball.velocity', ball.velocity);
  requireNonNegative('ball.radius', ball.radius);
  requireNonNegative('dt', dt);
  if (!Array.isArray(walls)) throw new RangeError('walls must be an array of segments');
  for (let i = 0; i < walls.length; i++) {
    const w = walls[i];
    // Fast path: four finite checks and no strings; the messages are built only on failure.
    if (
      w &&
      w.a &&
      w.b &&
      Number.isFinite(w.a.x) &&
      Number.isFinite(w.a.y) &&
      Number.isFinite(w.b.x) &&
      Number.isFinite(w.b.y)
    ) {
      continue;
    }
    if (typeof w !== 'object' || w === null) throw new RangeError(`walls[${i}] must be a segment`);
    requireVec(`walls[${i}].a`, w.a);
    requireVec(`walls[${i}].b`, w.b);
  }
  if (typeof options !== 'object' || options === null) {
    throw new RangeError('options must be an object with a method');
  }
  if (!['discrete', 'pushout', 'substep', 'swept'].includes(options.method)) {
    throw new RangeError(
      `options.method must be one of discrete, pushout, substep, swept (got ${String(options.method)})`,
    );
  }
  if (options.substeps !== undefined) requireInteger('options.substeps', options.substeps, 1);
  if (options.restitution !== undefined) {
    requireNonNegative('options.restitution', options.restitution);
  }
  if (options.maxBounces !== undefined) requireInteger('options.maxBounces', options.maxBounces, 1);
}

/**
 * The worksheet's discrete check, `count` times with dt / count: move by v·h, then for each wall
 * the ball overlaps (distance to the closest point ≤ r) and approaches (v·n < 0, n from the
 * closest point toward the centre), bounce; with `pushOut`, also set the centre to q + r·n so the
 * ball just touches.
 */
function discreteSteps(
  ball: Ball,
  walls: readonly Segment[],
  dt: number,
  count: number,
  e: number,
  pushOut: boolean,
): StepResult {
  const r = ball.radius;
  const h = dt / count;
  let px = ball.position.x;
  let py = ball.position.y;
  let vx = ball.velocity.x;
  let vy = ball.velocity.y;
  const hits: Hit[] = [];
  for (let k = 0; k < count; k++) {
    px += vx * h;
    py += vy * h;
    for (const wall of walls) {
      const ax = wall.a.x;
      const ay = wall.a.y;
      const bx = wall.b.x;
      const by = wall.b.y;
      // Broad phase: the ball's box against the wall's (pad covers the round-off of the sums).
      const pad = r + 1e-12 * (Math.abs(px) + Math.abs(py) + r);
      if (
        px - pad > (ax > bx ? ax : bx) ||
        px + pad < (ax < bx ? ax : bx) ||
        py - pad > (ay > by ? ay : by) ||
        py + pad < (ay < by ? ay : by)
      ) {
        continue;
      }
      const q = closestPointOnSegment({ x: px, y: py }, wall);
      const ox = px - q.x;
      const oy = py - q.y;
      const dist = Math.sqrt(ox * ox + oy * oy);
      if (dist > r) continue;
      let nx: number;
      let ny: number;
      const u = dist > 0 ? unitOrNull(ox, oy) : null;
      if (u !== null) {
        nx = u.x;
        ny = u.y;
      } else {
        // The centre lies on the wall: use the face normal facing against the velocity.
        const n = faceNormalAgainst(wall, vx, vy);
        if (n === null) continue;
        nx = n.x;
        ny = n.y;
      }
      const vn = vx * nx + vy * ny;
      if (vn >= 0) continue; // not approaching: no bounce (this is what stops sticking)
      const k2 = (1 + e) * vn;
      vx -= k2 * nx;
      vy -= k2 * ny;
      if (pushOut) {
        px = q.x + nx * r;
        py = q.y + ny * r;
      }
      hits.push({ t: (k + 1) / count, point: q, normal: { x: nx, y: ny } });
    }
  }
  return { ball: { position: { x: px, y: py }, velocity: { x: vx, y: vy }, radius: r }, hits };
}

/** The unit normal of `wall` on the side facing against velocity (vx, vy); for a point wall, −v̂. */
function faceNormalAgainst(wall: Segment, vx: number, vy: number): Vec2 | null {
  const dx = wall.b.x - wall.a.x;
  const dy = wall.b.y - wall.a.y;
  let nx = -dy;
  let ny = dx;
  if (nx === 0 && ny === 0) {
    nx = -vx;
    ny = -vy;
  } else if (nx * vx + ny * vy > 0) {
    nx = -nx;
    ny = -ny;
  }
  return unitOrNull(nx, ny);
}

/**
 * Continuous collision: repeatedly take the earliest time of impact over all walls within the
 * time left (sweepCircleSegment on each), move there, bounce, and go on with what remains. A sweep
 * ignores walls the ball is touching but leaving, so a fresh bounce is not hit again.
 */
function sweptStep(
  ball: Ball,
  walls: readonly Segment[],
  dt: number,
  e: number,
  maxBounces: number,
): StepResult {
  const r = ball.radius;
  let px = ball.position.x;
  let py = ball.position.y;
  let vx = ball.velocity.x;
  let vy = ball.velocity.y;
  let elapsed = 0;
  const hits: Hit[] = [];
  while (hits.length < maxBounces) {
    const left = dt - elapsed;
    if (!(left > 0)) break;
    const circle = { center: { x: px, y: py }, radius: r };
    const motion = { x: vx * left, y: vy * left };
    let best: Hit | null = null;
    for (const wall of walls) {
      const hit = sweepCircleSegment(circle, motion, wall);
      if (hit !== null && (best === null || hit.t < best.t)) {
        best = hit;
        if (hit.t === 0) break;
      }
    }
    if (best === null) {
      px += motion.x;
      py += motion.y;
      break;
    }
    px += motion.x * best.t;
    py += motion.y * best.t;
    elapsed += left * best.t;
    const vn = vx * best.normal.x + vy * best.normal.y;
    vx -= (1 + e) * vn * best.normal.x;
    vy -= (1 + e) * vn * best.normal.y;
    hits.push({ t: dt > 0 ? elapsed / dt : 0, point: best.point, normal: best.normal });
  }
  // After maxBounces the ball stays at its last contact for the rest of the step.
  return { ball: { position: { x: px, y: py }, velocity: { x: vx, y: vy }, radius: r }, hits };
}
