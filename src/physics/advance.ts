/**
 * advanceBall: one time step of a ball among walls, by one of four collision methods, from the
 * worksheet's naive check to a continuous sweep that never tunnels.
 */
import type { Segment } from './shapes';
import type { Hit } from './sweep';
import { requireInteger, requireNonNegative, requireVec } from './validate';
import { bounce, type Vec2 } from './vec2';
import { type Probe, discreteWall, earliestWall, wallsNear } from './wallContacts';
import { isWallIndex, type WallIndex } from './wallIndex';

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

/**
 * The ball after the step and every contact it made, in order. A hit's t is the fraction of dt
 * at which it was resolved. `capped` is true when 'swept' stopped at maxBounces with `timeLeft`
 * seconds of the step not simulated (the ball waits at its last contact); otherwise false and 0.
 */
export type StepResult = Readonly<{
  ball: Ball;
  hits: readonly Hit[];
  capped: boolean;
  timeLeft: number;
}>;

/**
 * Advances `ball` by `dt` seconds among `walls` (an array, or a WallIndex from createWallIndex:
 * the same result, with smooth joints and only nearby walls looked at) with the chosen method:
 * - `discrete`: the worksheet's way — move by velocity·dt, then bounce off each wall the ball
 *   overlaps and approaches; the position stays where it is (so a long step tunnels).
 * - `pushout`: discrete, and also move the ball out along the normal until it just touches.
 * - `substep`: discrete done `substeps` times with dt / substeps.
 * - `swept`: continuous — move to the earliest time of impact over all walls, bounce, repeat with
 *   the time left, at most `maxBounces` times (then stay at the last contact for the rest of the
 *   step: `capped`, with `timeLeft`). Never tunnels and never ends a step overlapping a wall it
 *   approached.
 * Bounces use vec2's bounce, v' = v − (1 + e)(v·n)n. Bad input throws a RangeError naming the
 * field. A centre exactly on a wall (or on a zero-length wall) under 'swept' bounces off the
 * face that faces against its motion and is then moved out along that normal until it just
 * touches, so it cannot bounce there again and again (see sweptStep).
 */
export function advanceBall(
  ball: Ball,
  walls: readonly Segment[] | WallIndex,
  dt: number,
  options: StepOptions,
): StepResult {
  const index = isWallIndex(walls) ? walls : null;
  const list = index === null ? (walls as readonly Segment[]) : index.walls;
  validate(ball, index === null ? list : [], dt, options);
  const e = options.restitution ?? 1;
  switch (options.method) {
    case 'discrete':
      return discreteSteps(ball, list, index, dt, 1, e, false);
    case 'pushout':
      return discreteSteps(ball, list, index, dt, 1, e, true);
    case 'substep':
      return discreteSteps(ball, list, index, dt, options.substeps ?? DEFAULT_SUBSTEPS, e, false);
    case 'swept':
      return sweptStep(ball, list, index, dt, e, options.maxBounces ?? DEFAULT_MAX_BOUNCES);
  }
}

/** Checks a ball, the walls (an index was checked when built), dt and the options; RangeError naming the field. */
export function validate(
  ball: Ball,
  walls: readonly Segment[],
  dt: number,
  options: StepOptions,
): void {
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
 * the ball overlaps and approaches, bounce (discreteWall; with `pushOut` also move it out).
 */
function discreteSteps(
  ball: Ball,
  walls: readonly Segment[],
  index: WallIndex | null,
  dt: number,
  count: number,
  e: number,
  pushOut: boolean,
): StepResult {
  const b: Probe = {
    px: ball.position.x,
    py: ball.position.y,
    vx: ball.velocity.x,
    vy: ball.velocity.y,
    r: ball.radius,
  };
  const h = dt / count;
  const hits: Hit[] = [];
  const scratch: number[] = [];
  for (let k = 0; k < count; k++) {
    b.px += b.vx * h;
    b.py += b.vy * h;
    const near = wallsNear(walls, index, b, scratch);
    const m = near === null ? walls.length : near.length;
    for (let c = 0; c < m; c++) {
      const contact = discreteWall(walls, index, near === null ? c : near[c]!, b, e, pushOut);
      if (contact !== null) {
        hits.push({ t: (k + 1) / count, point: contact.point, normal: contact.normal });
      }
    }
  }
  return { ball: toBall(b), hits, capped: false, timeLeft: 0 };
}

function toBall(b: Probe): Ball {
  return { position: { x: b.px, y: b.py }, velocity: { x: b.vx, y: b.vy }, radius: b.r };
}

/**
 * Continuous collision: repeatedly take the earliest time of impact over all walls within the
 * time left (earliestWall), move there, bounce, and go on with what remains. A sweep ignores
 * walls the ball is touching but leaving, so a fresh bounce is not hit again.
 *
 * Degenerate start: when the centre is exactly on the wall at the contact (distance 0 to the
 * contact point: a centre on a segment, or on a zero-length wall), the sweep's normal is the
 * face facing against the motion, which flips with every bounce, so the ball would bounce at
 * t = 0 until the cap. The rule: after that bounce the centre moves out along the normal to
 * point + r·n (just touching), which the next sweep sees as leaving. Bounded: one move per
 * such contact.
 */
function sweptStep(
  ball: Ball,
  walls: readonly Segment[],
  index: WallIndex | null,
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
  const scratch: number[] = [];
  let capped = false;
  for (;;) {
    const left = dt - elapsed;
    if (!(left > 0)) break;
    if (hits.length >= maxBounces) {
      capped = true;
      break;
    }
    const mx = vx * left;
    const my = vy * left;
    const found = earliestWall(walls, index, px, py, r, mx, my, scratch);
    if (found === null) {
      px += mx;
      py += my;
      break;
    }
    const best = found.hit;
    px += mx * best.t;
    py += my * best.t;
    elapsed += left * best.t;
    const v = bounce({ x: vx, y: vy }, best.normal, e);
    vx = v.x;
    vy = v.y;
    if (px === best.point.x && py === best.point.y) {
      px = best.point.x + best.normal.x * r;
      py = best.point.y + best.normal.y * r;
    }
    hits.push({ t: dt > 0 ? elapsed / dt : 0, point: best.point, normal: best.normal });
  }
  // After maxBounces the ball stays at its last contact for the rest of the step.
  return {
    ball: { position: { x: px, y: py }, velocity: { x: vx, y: vy }, radius: r },
    hits,
    capped,
    timeLeft: capped ? dt - elapsed : 0,
  };
}
