/**
 * advanceBall: one time step of a ball among walls, by one of four collision methods, from the
 * worksheet's naive check to a continuous sweep that never tunnels.
 */
import { DEFAULT_CONTACT_DURATION } from './ballsTypes';
import { HIT_MOVER, LOG_NORMAL, LOG_POINT } from './hitLog';
import { type Ball, type Method, DEFAULT_SUBSTEPS, METHODS } from './methods';
import { type Mover, checkMovers } from './movers';
import type { Segment } from './shapes';
import type { Hit } from './sweep';
import type { SweptScene } from './resolve';
import { loadOneStep, release, runOneStep } from './sweptStep';
import { requireInteger, requireNonNegative, requireVec } from './validate';
import { type Probe, discreteWall, wallsNear } from './wallContacts';
import { isWallIndex, type WallIndex } from './wallIndex';

export { type Ball, type Method, DEFAULT_SUBSTEPS, METHODS } from './methods';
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
  /** 'swept' only: kinematic boxes the ball meets at their times of impact (movers.ts). */
  movers?: readonly Mover[];
  /** 'swept' only: the TC model's contact duration (BallsOptions.contactDuration). */
  contactDuration?: number;
}>;

/**
 * A contact of advanceBall: a sweep's Hit (t the fraction of dt at which it was resolved, the
 * point, the unit normal toward the centre) and what it was with: a wall, by its index in the
 * walls given, or a mover. (The velocity between two contacts is constant: before contact k it
 * is the one after contact k − 1, the ball's own for the first, and after the last it is the
 * ball's at the end of the step. The centre at a contact is point + r·normal.)
 */
export type StepHit = Readonly<
  Hit & {
    kind: 'wall' | 'mover';
    /** The wall's index, or -1 for a mover. */
    wall: number;
    /** The mover's index, or -1 for a wall. */
    mover: number;
  }
>;

/**
 * The ball after the step and every contact it made, in order. A hit's t is the fraction of dt
 * at which it was resolved. `capped` is true when 'swept' stopped at maxBounces with `timeLeft`
 * seconds of the step not simulated (the ball waits where it meets the contact it could not
 * resolve); otherwise false and 0.
 */
export type StepResult = Readonly<{
  ball: Ball;
  hits: readonly StepHit[];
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
 * - `swept`: continuous — move to the earliest time of impact over all walls (and movers),
 *   bounce, repeat with the time left, at most `maxBounces` times (then the ball waits where it
 *   meets the next contact, for the rest of the step: `capped`, with `timeLeft`). Never tunnels
 *   and never ends a step overlapping a wall it approached. This is the event loop of
 *   advanceBalls and a BallWorld with one ball (events.ts), so all of them agree.
 * Bounces use vec2's bounce, v' = v − (1 + e)(v·n)n. Bad input throws a RangeError naming the
 * field. A centre exactly on a wall (or on a zero-length wall) under 'swept' bounces off the
 * face that faces against its motion and is then moved out along that normal until it just
 * touches, so it cannot bounce there again and again (resolve.ts).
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
  const movers = checkMovers(options.movers);
  const e = options.restitution ?? 1;
  switch (options.method) {
    case 'discrete':
      return discreteSteps(ball, list, index, dt, 1, e, false);
    case 'pushout':
      return discreteSteps(ball, list, index, dt, 1, e, true);
    case 'substep':
      return discreteSteps(ball, list, index, dt, options.substeps ?? DEFAULT_SUBSTEPS, e, false);
    case 'swept':
      return sweptStep(ball, list, index, movers, dt, e, options);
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
  if (!METHODS.includes(options.method)) {
    throw new RangeError(
      `options.method must be one of discrete, pushout, substep, swept (got ${String(options.method)})`,
    );
  }
  if (options.substeps !== undefined) requireInteger('options.substeps', options.substeps, 1);
  if (options.restitution !== undefined) {
    requireNonNegative('options.restitution', options.restitution);
  }
  if (options.maxBounces !== undefined) requireInteger('options.maxBounces', options.maxBounces, 1);
  if (options.contactDuration !== undefined) {
    requireNonNegative('options.contactDuration', options.contactDuration);
  }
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
  const hits: StepHit[] = [];
  const scratch: number[] = [];
  for (let k = 0; k < count; k++) {
    b.px += b.vx * h;
    b.py += b.vy * h;
    const near = wallsNear(index, b, scratch);
    const m = near === null ? walls.length : near.length;
    for (let c = 0; c < m; c++) {
      const contact = discreteWall(walls, index, near === null ? c : near[c]!, b, e, pushOut);
      if (contact !== null) {
        hits.push({
          t: (k + 1) / count,
          point: contact.point,
          normal: contact.normal,
          kind: 'wall',
          wall: contact.wall,
          mover: -1,
        });
      }
    }
  }
  return { ball: toBall(b), hits, capped: false, timeLeft: 0 };
}

function toBall(b: Probe): Ball {
  return { position: { x: b.px, y: b.py }, velocity: { x: b.vx, y: b.vy }, radius: b.r };
}

/**
 * Continuous collision: the swept event loop (events.ts) with this one ball, its walls, its
 * movers and a cap of maxBounces contacts; its hit log read back as StepHits.
 */
function sweptStep(
  ball: Ball,
  walls: readonly Segment[],
  index: WallIndex | null,
  movers: readonly Mover[],
  dt: number,
  e: number,
  options: StepOptions,
): StepResult {
  const maxBounces = options.maxBounces ?? DEFAULT_MAX_BOUNCES;
  const scene = oneBallScene;
  scene.walls = walls;
  scene.index = index;
  scene.movers = movers;
  scene.wallE = e;
  scene.contactDuration = options.contactDuration ?? DEFAULT_CONTACT_DURATION;
  const s = loadOneStep(ball, scene);
  try {
    runOneStep(s, dt, maxBounces);
    const log = s.log;
    const hits: StepHit[] = [];
    for (let h = 0; h < log.length; h++) {
      const mover = log.kind(h) === HIT_MOVER;
      hits.push({
        t: dt > 0 ? log.time(h) / dt : 0,
        point: { x: log.x(h, LOG_POINT), y: log.y(h, LOG_POINT) },
        normal: { x: log.x(h, LOG_NORMAL), y: log.y(h, LOG_NORMAL) },
        kind: mover ? 'mover' : 'wall',
        wall: mover ? -1 : log.index(h),
        mover: mover ? log.index(h) : -1,
      });
    }
    const b = s.b;
    return {
      ball: {
        position: { x: b.px[0]!, y: b.py[0]! },
        velocity: { x: b.vx[0]!, y: b.vy[0]! },
        radius: b.r[0]!,
      },
      hits,
      capped: s.capped,
      timeLeft: s.capped ? dt - s.stoppedAt : 0,
    };
  } finally {
    release(s);
  }
}

/** The one-ball scene advanceBall fills in for each call (no object per call; see release). */
const oneBallScene: { -readonly [K in keyof SweptScene]: SweptScene[K] } = {
  walls: [],
  index: null,
  sensors: [],
  movers: [],
  wallE: 1,
  ballE: 1,
  contactDuration: 0,
};
