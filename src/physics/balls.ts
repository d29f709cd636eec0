/**
 * advanceBalls: one time step of several balls among walls (Box2D's world step, for discs), by
 * the same four methods as advanceBall. The pool table and every multi-ball lab scene run on it.
 *
 * - 'discrete', 'pushout', 'substep' (discreteBalls.ts): each (sub)step moves every ball, bounces
 *   it off the walls it overlaps and approaches (pushout: and moves it out), then bounces every
 *   overlapping, approaching pair (pushout: and separates it, half each).
 * - 'swept' (events.ts): event-driven; a priority queue of predicted contacts, invalidated per
 *   ball, so every contact is resolved at its time of impact and nothing tunnels.
 * Both families find nearby balls with the same uniform grid (ballGrid.ts) and nearby walls with
 * the same WallIndex (built here from a plain array, or passed in, built once).
 *
 * Degenerate starts, for every method: two balls with exactly the same centre are first moved
 * apart along n = −(vi − vj)/|vi − vj| (or +x when they move together), half of ri + rj each,
 * so they just touch and the usual rules apply; the ball with the smaller index goes along +n.
 * A centre exactly on a wall is handled by each family (see there). Bad input: RangeError
 * naming the field.
 */
import { validate as validateOne } from './advance';
import { BallGrid } from './ballGrid';
import {
  type BallHit,
  type BallsOptions,
  type BallsResult,
  Bodies,
  type Capture,
  DEFAULT_CONTACT_DURATION,
  coincidentNormal,
} from './ballsTypes';
import { discreteBalls } from './discreteBalls';
import { type Ball, type Method, DEFAULT_SUBSTEPS } from './methods';
import type { SweptScene } from './resolve';
import type { Segment } from './shapes';
import { loadOneStep, release, runOneStep } from './sweptStep';
import { TINY_CELL } from './tolerance';
import { requireInteger, requireNonNegative, requireVec } from './validate';
import { createWallIndex, isWallIndex, type WallIndex } from './wallIndex';

/** Default cap on contacts per ball per 'swept' step (as advanceBall's maxBounces). */
export const DEFAULT_MAX_EVENTS_PER_BALL = 32;

/** The working copy the discrete family steps (reused call after call; calls never overlap). */
const discreteBodies = new Bodies();

/**
 * Advances `balls` by `dt` seconds among `walls` (an array, or a WallIndex) with
 * `options.method`; see the module comment. Returns the balls in the order given, every contact
 * with what was hit and the velocities before and after, the captured balls (sensors), and
 * whether a swept step was capped with how much time it could not simulate.
 */
export function advanceBalls(
  balls: readonly Ball[],
  walls: readonly Segment[] | WallIndex,
  dt: number,
  options: BallsOptions,
): BallsResult {
  return advance(balls, walls, dt, options, false) as BallsResult;
}

/**
 * advanceBalls' result with the balls as numbers instead of objects: positions x0, y0, x1, y1,
 * … and velocities laid out alike, in the order given (a captured ball where it crossed). Both
 * arrays are the same ones every call, overwritten by the next: read them before stepping again.
 */
export type FlatBallsResult = Omit<BallsResult, 'balls'> &
  Readonly<{ positions: Float64Array; velocities: Float64Array }>;

/**
 * advanceBalls, the balls returned as numbers (FlatBallsResult): the same step to the bit, for a
 * caller that builds its own objects (the pool table: its balls roll after the step, so a
 * ball object per moving ball would be garbage at once).
 */
export function advanceBallsFlat(
  balls: readonly Ball[],
  walls: readonly Segment[] | WallIndex,
  dt: number,
  options: BallsOptions,
): FlatBallsResult {
  return advance(balls, walls, dt, options, true) as FlatBallsResult;
}

/** advanceBallsFlat's arrays (reused call after call). */
let flatPositions = new Float64Array(0);
let flatVelocities = new Float64Array(0);

/**
 * The result: the balls of `b` as advanceBalls returns them, or (flat) in the reused arrays,
 * kept at exactly 2n numbers (reallocated only when n changes, so a step allocates none).
 */
function finish(
  b: Bodies,
  balls: readonly Ball[],
  flat: boolean,
  hits: readonly BallHit[],
  captured: readonly Capture[],
  capped: boolean,
  timeLeft: number,
): BallsResult | FlatBallsResult {
  if (!flat) return { balls: b.toBalls(balls), hits, captured, capped, timeLeft };
  if (flatPositions.length !== 2 * b.n) {
    flatPositions = new Float64Array(2 * b.n);
    flatVelocities = new Float64Array(2 * b.n);
  }
  const positions = flatPositions;
  const velocities = flatVelocities;
  for (let i = 0; i < b.n; i++) {
    positions[2 * i] = b.px[i]!;
    positions[2 * i + 1] = b.py[i]!;
    velocities[2 * i] = b.vx[i]!;
    velocities[2 * i + 1] = b.vy[i]!;
  }
  return { positions, velocities, hits, captured, capped, timeLeft };
}

function advance(
  balls: readonly Ball[],
  walls: readonly Segment[] | WallIndex,
  dt: number,
  options: BallsOptions,
  flat: boolean,
): BallsResult | FlatBallsResult {
  const method: Method = options?.method;
  const checked = checkBallsInput(balls, walls, dt, options);
  if (method === 'swept') {
    const s = loadOneStep(balls, checked.scene);
    try {
      separateCoincident(s.b);
      runOneStep(s, dt, checked.maxEvents);
      const captured = s.captures.slice();
      const timeLeft = s.capped ? dt - s.stoppedAt : 0;
      return finish(s.b, balls, flat, s.log.ballHits(0), captured, s.capped, timeLeft);
    } finally {
      release(s);
    }
  }
  const bodies = discreteBodies;
  bodies.load(balls);
  separateCoincident(bodies);
  const { scene } = checked;
  const result = discreteBalls(
    bodies,
    scene.index!,
    dt,
    method === 'substep' ? (options.substeps ?? DEFAULT_SUBSTEPS) : 1,
    scene.wallE,
    scene.ballE,
    method === 'pushout',
    scene.sensors,
  );
  const { hits, captured, capped, timeLeft } = result;
  return finish(bodies, balls, flat, hits, captured, capped, timeLeft);
}

/**
 * The coincident-centre rule of the module comment. Coincident pairs are found with the grid
 * (boxes of size 0 at each centre), in increasing index order, so the result is deterministic.
 * A third ball on the same spot stays there, now overlapping the two moved apart (not
 * coincident), which the usual rules handle. Bounded: at most one move per pair.
 */
export function separateCoincident(b: Bodies): void {
  if (b.n < 2) return;
  // Quick exit: with no two equal x coordinates no two centres coincide, which is every
  // ordinary step: all pairs compared for a few balls (a table's 16: 120 comparisons, no
  // allocation), else a numeric typed-array sort and neighbours compared.
  let shared = false;
  if (b.n <= 32) {
    const px = b.px;
    for (let i = 1; i < b.n && !shared; i++) {
      const x = px[i]!;
      for (let j = 0; j < i; j++) {
        if (px[j] === x) {
          shared = true;
          break;
        }
      }
    }
  } else {
    const xs = b.px.slice(0, b.n).sort();
    for (let k = 1; k < xs.length && !shared; k++) shared = xs[k] === xs[k - 1];
  }
  if (!shared) return;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let rmax = 0;
  for (let i = 0; i < b.n; i++) {
    minX = Math.min(minX, b.px[i]!);
    maxX = Math.max(maxX, b.px[i]!);
    minY = Math.min(minY, b.py[i]!);
    maxY = Math.max(maxY, b.py[i]!);
    rmax = Math.max(rmax, b.r[i]!);
  }
  const grid = new BallGrid(b.n, minX, minY, maxX, maxY, Math.max(rmax, TINY_CELL));
  for (let i = 0; i < b.n; i++) grid.insert(i, b.px[i]!, b.py[i]!, b.px[i]!, b.py[i]!);
  const cands: number[] = [];
  for (let i = 0; i < b.n; i++) {
    grid.query(i, cands, true);
    cands.sort((x, y) => x - y);
    for (const j of cands) {
      if (b.px[i] !== b.px[j] || b.py[i] !== b.py[j]) continue;
      const [nx, ny] = coincidentNormal(b, i, j);
      const half = (b.r[i]! + b.r[j]!) / 2;
      b.px[i] = b.px[i]! + nx * half;
      b.py[i] = b.py[i]! + ny * half;
      b.px[j] = b.px[j]! - nx * half;
      b.py[j] = b.py[j]! - ny * half;
    }
  }
}

/** advanceBall's checks of dt and the options, run on a ball and walls that always pass. */
const RESTING_BALL: Ball = Object.freeze({
  position: Object.freeze({ x: 0, y: 0 }),
  velocity: Object.freeze({ x: 0, y: 0 }),
  radius: 0,
});
const NO_WALLS: readonly Segment[] = Object.freeze([]);

/**
 * The checks advanceBalls and createBallWorld share, RangeError naming the field: the balls (a
 * fast path of finite checks, the messages built only on failure), the walls (an array or a
 * WallIndex), dt and the options through advanceBall's own validation, the ball restitution, the
 * event cap and the sensors. Returns what both read from them.
 */
export function checkBallsInput(
  balls: readonly Ball[],
  walls: readonly Segment[] | WallIndex,
  dt: number,
  options: BallsOptions,
): { scene: SweptScene; maxEvents: number } {
  if (!Array.isArray(balls)) throw new RangeError('balls must be an array of balls');
  const index = isWallIndex(walls) ? walls : createWallIndex(walls as readonly Segment[]);
  for (let i = 0; i < balls.length; i++) {
    const b = balls[i];
    // Fast path: finite checks only; the messages are built on failure.
    if (
      b &&
      b.position &&
      b.velocity &&
      Number.isFinite(b.position.x) &&
      Number.isFinite(b.position.y) &&
      Number.isFinite(b.velocity.x) &&
      Number.isFinite(b.velocity.y) &&
      b.radius >= 0 &&
      Number.isFinite(b.radius)
    ) {
      continue;
    }
    if (typeof b !== 'object' || b === null) throw new RangeError(`balls[${i}] must be a ball`);
    requireVec(`balls[${i}].position`, b.position);
    requireVec(`balls[${i}].velocity`, b.velocity);
    requireNonNegative(`balls[${i}].radius`, b.radius);
  }
  validateOne(RESTING_BALL, NO_WALLS, dt, {
    method: options?.method,
    substeps: options.substeps,
    restitution: options.restitution,
  });
  const ballE =
    options.ballRestitution === undefined
      ? 1
      : requireNonNegative('options.ballRestitution', options.ballRestitution);
  const contactDuration =
    options.contactDuration === undefined
      ? DEFAULT_CONTACT_DURATION
      : requireNonNegative('options.contactDuration', options.contactDuration);
  const maxEvents =
    options.maxEvents === undefined
      ? DEFAULT_MAX_EVENTS_PER_BALL * Math.max(1, balls.length)
      : requireInteger('options.maxEvents', options.maxEvents, 1);
  const sensors = options.sensors ?? [];
  if (!Array.isArray(sensors)) throw new RangeError('options.sensors must be an array of segments');
  for (let i = 0; i < sensors.length; i++) {
    const s = sensors[i];
    // Fast path: four finite checks; the messages (template strings) are built only on failure.
    if (
      s &&
      s.a &&
      s.b &&
      Number.isFinite(s.a.x) &&
      Number.isFinite(s.a.y) &&
      Number.isFinite(s.b.x) &&
      Number.isFinite(s.b.y)
    ) {
      continue;
    }
    requireVec(`options.sensors[${i}].a`, s?.a);
    requireVec(`options.sensors[${i}].b`, s?.b);
  }

  const wallE = options.restitution ?? 1;
  const last = lastScene;
  // A caller stepping the same table (the pool page: one index and one sensors array, call
  // after call) gets the same read-only scene back instead of a new one each step.
  if (
    last !== null &&
    last.index === index &&
    last.sensors === sensors &&
    last.wallE === wallE &&
    last.ballE === ballE &&
    last.contactDuration === contactDuration
  ) {
    return { scene: last, maxEvents };
  }
  const scene: SweptScene = {
    walls: index.walls,
    index,
    sensors,
    movers: NO_MOVERS,
    wallE,
    ballE,
    contactDuration,
  };
  lastScene = scene;
  return { scene, maxEvents };
}

/** checkBallsInput's last scene (scenes are read-only, so one may serve many calls). */
let lastScene: SweptScene | null = null;
const NO_MOVERS: SweptScene['movers'] = Object.freeze([]);
