/**
 * Pong's rules as one pure step: `stepPong(state, input, dt) → { state, events }`. No DOM, no
 * clock, no audio: the page turns events into sounds and announcements.
 */
import { cosDet, requireFinite, requireNonNegative, sinDet } from '../../physics';
import { squeezeRoom } from './config';
import { type BallStep, type PaddlesInMotion, moveBall } from './ball';
import type { PongConfig } from './config';
import { type StudentPongHooks, moveBallFixedUpdate, moveBallStudent } from './student';
import { nextInRange } from '../random';
import {
  type PaddleInput,
  type PongEvent,
  type PongInput,
  type PongState,
  type Side,
  type StepOutput,
  otherSide,
  paddleBox,
  paddleCenterY,
  paddleTravel,
  servePosition,
  sideSign,
} from './state';

function validatePaddleInput(field: string, p: PaddleInput): void {
  if (typeof p !== 'object' || p === null) throw new RangeError(`${field} must be an object`);
  requireFinite(`${field}.axis`, p.axis);
  if (p.target !== null) requireFinite(`${field}.target`, p.target);
}

/**
 * The paddle's new centre y after one step of `input`: at most paddleSpeed·dt, within its travel,
 * and — while the ball is beside one of its ends (their x ranges overlap during the step) — never so near the wall
 * on that side that less than squeezeRoom is left for the ball. So a ball is never trapped between
 * a paddle's end and a wall (a gap closing to nothing would need endless bounces in one step).
 */
function movePaddle(state: PongState, side: Side, input: PaddleInput, dt: number): number {
  const c = state.config;
  const box = state.paddles[side === 'left' ? 0 : 1];
  const y = paddleCenterY(box);
  const maxMove = c.paddleSpeed * dt;
  const dy =
    input.target !== null
      ? Math.max(-maxMove, Math.min(maxMove, input.target - y))
      : Math.max(-1, Math.min(1, input.axis)) * maxMove;
  const travel = paddleTravel(c);
  let hi = travel;
  let lo = -travel;
  const ball = state.ball.position;
  const r = state.ball.radius;
  // The x range the ball sweeps this step (a fast ball can enter the slot during the step).
  const x1 = ball.x + state.ball.velocity.x * dt;
  if (Math.max(ball.x, x1) + r > box.min.x && Math.min(ball.x, x1) - r < box.max.x) {
    const limit = c.height / 2 - squeezeRoom(c) - c.paddleHeight / 2;
    if (ball.y >= box.max.y) hi = Math.max(Math.min(y, travel), Math.min(hi, limit));
    if (ball.y <= box.min.y) lo = Math.min(Math.max(y, -travel), Math.max(lo, -limit));
  }
  return Math.max(lo, Math.min(hi, y + dy));
}

/** The state after a point: the loser serves next, after a countdown; or the match is won. */
function scorePoint(state: PongState, scorer: Side, events: PongEvent[]): PongState {
  const c = state.config;
  const score: readonly [number, number] =
    scorer === 'left' ? [state.score[0] + 1, state.score[1]] : [state.score[0], state.score[1] + 1];
  events.push({ type: 'score', side: scorer, score });
  const loser = otherSide(scorer);
  const won = score[scorer === 'left' ? 0 : 1] >= c.targetScore;
  if (won) events.push({ type: 'win', side: scorer, score });
  return {
    ...state,
    score,
    phase: won ? 'win' : 'countdown',
    winner: won ? scorer : null,
    countdown: c.countdown,
    server: loser,
    rally: 0,
    ball: { position: servePosition(c, loser), velocity: { x: 0, y: 0 }, radius: c.ballRadius },
  };
}

/** Ends the countdown: the ball leaves toward the receiver at a seeded angle. */
function serve(state: PongState, events: PongEvent[]): PongState {
  const c = state.config;
  const d = nextInRange(state.rng, -c.serveAngle, c.serveAngle);
  const dir = sideSign(state.server);
  const velocity = {
    x: dir * c.serveSpeed * cosDet(d.value),
    y: c.serveSpeed * sinDet(d.value),
  };
  events.push({ type: 'serve', side: state.server, velocity });
  return {
    ...state,
    phase: 'play',
    countdown: 0,
    rng: d.state,
    ball: { position: servePosition(c, state.server), velocity, radius: c.ballRadius },
  };
}

/** Moves the ball for one step in place of ball.ts (engine Pong: src/sim/pong/engine.ts). */
export type BallMover = (
  config: PongConfig,
  ball: PongState['ball'],
  paddles: PaddlesInMotion,
  dt: number,
) => BallStep;

/** Optional extras for one step; all optional, none changes the default game. */
export type PongStepOptions = Readonly<{
  /** Another physics for the ball (a real engine); the rules around it stay the same. */
  mover?: BallMover;
  /** A student's boundary code for the top and bottom walls (see student.ts). */
  student?: StudentPongHooks;
}>;

/**
 * Advances the match by `dt` seconds. Paddles move in every phase (at most paddleSpeed·dt; see
 * movePaddle). 'countdown' counts down and then serves; 'play'
 * moves the ball (ball.ts) and scores once the whole ball is past a goal line
 * (|x| > width/2 + r); 'win' waits for `input.restart`. Bad dt or input throws a RangeError
 * naming the field. `options.student.boundary` hands the top and bottom walls to a student's
 * function (student.ts).
 */
export function stepPong(
  state: PongState,
  input: PongInput,
  dt: number,
  options: PongStepOptions = {},
): StepOutput {
  requireNonNegative('dt', dt);
  if (typeof input !== 'object' || input === null) throw new RangeError('input must be an object');
  validatePaddleInput('input.left', input.left);
  validatePaddleInput('input.right', input.right);
  const c = state.config;

  const y0: readonly [number, number] = [
    paddleCenterY(state.paddles[0]),
    paddleCenterY(state.paddles[1]),
  ];
  const y1: readonly [number, number] = [
    movePaddle(state, 'left', input.left, dt),
    movePaddle(state, 'right', input.right, dt),
  ];
  const paddleVelocity: readonly [number, number] =
    dt > 0 ? [(y1[0] - y0[0]) / dt, (y1[1] - y0[1]) / dt] : [0, 0];
  const events: PongEvent[] = [];
  let next: PongState = {
    ...state,
    time: state.time + dt,
    steps: state.steps + 1,
    paddles: [paddleBox(c, 'left', y1[0]), paddleBox(c, 'right', y1[1])],
    paddleVelocity,
    trace: null,
  };

  if (state.phase === 'countdown') {
    const left = state.countdown - dt;
    next = left <= 0 ? serve(next, events) : { ...next, countdown: left };
  } else if (state.phase === 'play') {
    const paddles = { start: state.paddles, velocity: paddleVelocity };
    const boundary = options.student?.boundary;
    const fixedUpdate = options.student?.fixedUpdate;
    const moved =
      boundary && fixedUpdate
        ? moveBallFixedUpdate(c, state.ball, paddles, dt, fixedUpdate, boundary)
        : boundary
          ? moveBallStudent(c, state.ball, paddles, dt, boundary, options.student?.order)
          : (options.mover ?? moveBall)(c, state.ball, paddles, dt);
    let { rally, hits, lastContact } = state;
    for (const contact of moved.trace.contacts) {
      lastContact = contact;
      if (contact.kind === 'wall') {
        events.push({
          type: 'wall',
          wall: contact.target as 'top' | 'bottom',
          speed: contact.speed,
          point: contact.point,
          normal: contact.normal,
        });
      } else {
        rally++;
        hits++;
        events.push({
          type: 'paddle',
          side: contact.target as Side,
          face: contact.face ?? 'edge',
          speed: contact.speed,
          point: contact.point,
          normal: contact.normal,
          ballSpeed: Math.hypot(contact.velocityAfter.x, contact.velocityAfter.y),
        });
      }
    }
    next = { ...next, ball: moved.ball, trace: moved.trace, rally, hits, lastContact };
    const x = moved.ball.position.x;
    const goal = c.width / 2 + c.ballRadius;
    if (x < -goal) next = scorePoint(next, 'right', events);
    else if (x > goal) next = scorePoint(next, 'left', events);
  } else if (input.restart === true) {
    // phase 'win': a new match; the side that lost the match serves first.
    const loser = otherSide(state.winner ?? 'right');
    next = {
      ...next,
      phase: 'countdown',
      score: [0, 0],
      winner: null,
      server: loser,
      countdown: c.countdown,
      rally: 0,
      hits: 0,
      lastContact: null,
      ball: { position: servePosition(c, loser), velocity: { x: 0, y: 0 }, radius: c.ballRadius },
    };
  }
  return { state: next, events };
}

/** The state with the ball's speed set to `speed` in its current direction (the "fast ball" demo). */
export function withBallSpeed(state: PongState, speed: number): PongState {
  requireNonNegative('speed', speed);
  const v = state.ball.velocity;
  const s = Math.hypot(v.x, v.y);
  if (s === 0) return state;
  return {
    ...state,
    ball: { ...state.ball, velocity: { x: (v.x * speed) / s, y: (v.y * speed) / s } },
  };
}
