/** Helpers for the Pong rule tests: states set up mid-rally and a scripted perfect player. */
import type { Vec2 } from '../../../src/physics';
import {
  type PaddleInput,
  type PongConfigInput,
  type PongState,
  PONG_DT,
  createPongState,
  paddleBox,
  paddleCenterY,
  predictIntercept,
  steerToward,
} from '../../../src/sim/pong';

/** A match in phase 'play' with the ball at `position` moving at `velocity`. */
export function playing(
  position: Vec2,
  velocity: Vec2,
  config: PongConfigInput = {},
  paddleY: readonly [number, number] = [0, 0],
): PongState {
  const s = createPongState({ config, seed: 7, firstServer: 'left' });
  return {
    ...s,
    phase: 'play',
    countdown: 0,
    ball: { position, velocity, radius: s.config.ballRadius },
    paddles: [paddleBox(s.config, 'left', paddleY[0]), paddleBox(s.config, 'right', paddleY[1])],
  };
}

/** Recursively freezes a value (for purity tests). */
export function deepFreeze<T>(value: T): T {
  if (typeof value === 'object' && value !== null && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const v of Object.values(value)) deepFreeze(v);
  }
  return value;
}

/**
 * A scripted perfect left player: it knows exactly where the ball will arrive (the same
 * prediction the AI uses, without error or delay), moves at full speed, and meets the ball with
 * the end of its paddle so it leaves at a steep angle away from the opponent's paddle.
 */
export function perfectLeft(state: PongState): PaddleInput {
  const hit =
    state.phase === 'play' && state.ball.velocity.x < 0 ? predictIntercept(state, 'left') : null;
  if (hit === null) return steerToward(state, 'left', 0, 1, PONG_DT);
  const reach = state.config.paddleHeight / 2 + state.ball.radius;
  const opponent = paddleCenterY(state.paddles[1]);
  const offset = opponent > 0 ? -0.85 : 0.85; // below centre sends it down, above sends it up
  return steerToward(state, 'left', hit.y - offset * reach, 1, PONG_DT);
}
