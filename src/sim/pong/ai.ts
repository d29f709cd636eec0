/**
 * The computer player. It predicts where the ball will cross its paddle's face — including the
 * wall bounces, by running the physics' own swept `advanceBall` against the two boundaries — and
 * then plays like a person: it reacts only after a reaction time, guesses the landing point with
 * an error that shrinks as the ball comes closer, re-thinks at intervals, and moves no faster
 * than its share of the paddle speed. Pure: its randomness is a seeded state it carries.
 */
import { advanceBall } from '../../physics';
import { nextGaussian, nextInRange, seedRandom } from '../random';
import {
  type PaddleInput,
  type PongState,
  type Side,
  fieldWalls,
  paddleCenterY,
  sideSign,
} from './state';

/** The computer's ladder, weakest first (docs/pong-ai.md gives the measured win rates). */
export type Difficulty = 'beginner' | 'easy' | 'medium' | 'tough' | 'hard';
export const DIFFICULTIES: readonly Difficulty[] = ['beginner', 'easy', 'medium', 'tough', 'hard'];

export type AiProfile = Readonly<{
  label: string;
  /** Seconds before it reacts to the ball turning toward it. */
  reactionTime: number;
  /** Seconds between fresh predictions while the ball comes. */
  rethinkInterval: number;
  /** Standard deviation (world units) of its guess when the ball is a whole field away; it
   * shrinks with the distance left, down to ERROR_FLOOR of it at the paddle. */
  errorSpread: number;
  /** Its top speed as a fraction of config.paddleSpeed. */
  speedFraction: number;
  /** How far off-centre (fraction of the paddle's reach) it tries to meet the ball, to make angles. */
  aimOffset: number;
  /** Aims away from the opponent's paddle instead of at random (the modelled human players);
   * the computer's levels aim at random. */
  aimAway?: boolean;
  /** Whether it drifts back to the middle while the ball is going away. */
  returnToCentre: boolean;
}>;

/**
 * The ladder. Hard is the original top level, unchanged (the determinism hashes play hard vs
 * hard); the others were tuned so each step up is a clear but not a sudden change against the
 * modelled players of players.ts (a "decent" player must neither win every point against Medium
 * nor lose every one against Hard). Tough fills that gap; Beginner is below Easy.
 */
export const AI_PROFILES: Readonly<Record<Difficulty, AiProfile>> = {
  beginner: {
    label: 'Beginner',
    reactionTime: 0.45,
    rethinkInterval: 0.45,
    errorSpread: 2.6,
    speedFraction: 0.33,
    aimOffset: 0,
    returnToCentre: false,
  },
  easy: {
    label: 'Easy',
    reactionTime: 0.35,
    rethinkInterval: 0.35,
    errorSpread: 2.0,
    speedFraction: 0.39,
    aimOffset: 0,
    returnToCentre: false,
  },
  medium: {
    label: 'Medium',
    reactionTime: 0.28,
    rethinkInterval: 0.28,
    errorSpread: 1.6,
    speedFraction: 0.43,
    aimOffset: 0.2,
    returnToCentre: true,
  },
  tough: {
    label: 'Tough',
    reactionTime: 0.18,
    rethinkInterval: 0.18,
    errorSpread: 1.0,
    speedFraction: 0.53,
    aimOffset: 0.45,
    returnToCentre: true,
  },
  hard: {
    label: 'Hard',
    reactionTime: 0.15,
    rethinkInterval: 0.15,
    errorSpread: 0.8,
    speedFraction: 0.58,
    aimOffset: 0.55,
    returnToCentre: true,
  },
};

/** Even with the ball on its paddle a player keeps this fraction of its far-away error. */
const ERROR_FLOOR = 0.2;

export type AiState = Readonly<{
  side: Side;
  difficulty: Difficulty;
  rng: number;
  /** Where it is heading (paddle centre y). */
  targetY: number;
  /** Seconds until it next looks at the ball. */
  timer: number;
  /** Whether the ball was coming toward it when it last checked. */
  tracking: boolean;
}>;

/** A new computer player for `side`. */
export function createAi(side: Side, difficulty: Difficulty, seed: number): AiState {
  if (!DIFFICULTIES.includes(difficulty)) {
    throw new RangeError(
      `difficulty must be one of ${DIFFICULTIES.join(', ')} (got ${String(difficulty)})`,
    );
  }
  return { side, difficulty, rng: seedRandom(seed), targetY: 0, timer: 0, tracking: false };
}

/** The x the ball's centre has when it touches `side`'s paddle face. */
export function faceX(state: PongState, side: Side): number {
  const r = state.ball.radius;
  return side === 'left' ? state.paddles[0].max.x + r : state.paddles[1].min.x - r;
}

/**
 * Where and when the ball's centre will reach `side`'s paddle face if nothing but the walls is in
 * its way: time T = (faceX − x) / vₓ, then the ball is advanced by T with the swept method against
 * the two boundaries (so every wall bounce is included). Null if it is not heading there.
 */
export function predictIntercept(
  state: PongState,
  side: Side,
): Readonly<{ y: number; time: number }> | null {
  const { ball } = state;
  const vx = ball.velocity.x;
  if (vx === 0) return null;
  const time = (faceX(state, side) - ball.position.x) / vx;
  if (!(time >= 0) || !Number.isFinite(time)) return null;
  const walls = fieldWalls(state.config);
  const out = advanceBall(ball, [walls.top, walls.bottom], time, {
    method: 'swept',
    maxBounces: 4096,
  });
  return { y: out.ball.position.y, time };
}

/** The paddle control that heads for `targetY` at up to `fraction` of full speed. */
export function steerToward(
  state: PongState,
  side: Side,
  targetY: number,
  fraction: number,
  dt: number,
): PaddleInput {
  const y = paddleCenterY(state.paddles[side === 'left' ? 0 : 1]);
  const full = state.config.paddleSpeed * dt;
  const diff = targetY - y;
  if (!(full > 0)) return { axis: 0, target: null };
  const axis = Math.sign(diff) * Math.min(fraction, Math.abs(diff) / full);
  return { axis, target: null };
}

/** One step of the computer player: its new state and its paddle control. */
export function stepAi(
  ai: AiState,
  state: PongState,
  dt: number,
): Readonly<{ ai: AiState; input: PaddleInput }> {
  return stepAiWith(AI_PROFILES[ai.difficulty], ai, state, dt);
}

/**
 * One step of a player that plays by `profile` (the computer's levels, and the modelled human
 * players the ladder is measured against, see players.ts); `ai.difficulty` is ignored.
 */
export function stepAiWith(
  profile: AiProfile,
  ai: AiState,
  state: PongState,
  dt: number,
): Readonly<{ ai: AiState; input: PaddleInput }> {
  const toward = -sideSign(ai.side);
  const incoming = state.phase === 'play' && state.ball.velocity.x * toward > 0;
  let { rng, targetY, timer, tracking } = ai;
  if (incoming !== tracking) {
    // The ball turned: a person needs a moment before they react.
    tracking = incoming;
    timer = profile.reactionTime;
  }
  timer -= dt;
  if (timer <= 0) {
    timer += profile.rethinkInterval;
    if (timer <= 0) timer = profile.rethinkInterval;
    const hit = incoming ? predictIntercept(state, ai.side) : null;
    if (hit !== null) {
      const distance = Math.abs(faceX(state, ai.side) - state.ball.position.x);
      const g = nextGaussian(rng);
      const a = nextInRange(g.state, -1, 1);
      rng = a.state;
      const reach = state.config.paddleHeight / 2 + state.ball.radius;
      const far = Math.min(1, distance / state.config.width);
      const error = g.value * profile.errorSpread * (ERROR_FLOOR + (1 - ERROR_FLOOR) * far);
      // Meeting the ball below the paddle's centre sends it down (paddleReturnVelocity), so to
      // send it away from an opponent standing high, aim the paddle's centre above the ball.
      const opponentY = paddleCenterY(state.paddles[ai.side === 'left' ? 1 : 0]);
      const aim = profile.aimAway ? (opponentY > 0 ? -1 : 1) : a.value;
      targetY = hit.y + error - aim * profile.aimOffset * reach;
    } else if (profile.returnToCentre || state.phase !== 'play') {
      targetY = 0;
    }
  }
  const input = steerToward(state, ai.side, targetY, profile.speedFraction, dt);
  return { ai: { ...ai, rng, targetY, timer, tracking }, input };
}
