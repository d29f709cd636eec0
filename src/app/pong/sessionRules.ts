/**
 * The rules a Pong session's ball follows: the physics (the hand-written sweep or a real
 * engine) and the classic-bug switches. The switches belong to the hand-written rules, so
 * turning one on leaves the engine, and choosing an engine turns them off.
 */
import {
  type BallMover,
  NO_BUGS,
  type PongBugs,
  type PongState,
  createPongConfig,
} from '../../sim/pong';

/** Which physics moves the ball: the hand-written sweep (src/sim/pong/ball.ts) or a real engine
 * (a BallMover, src/sim/pong/engine.ts, loaded on demand by src/app/pong/physics.ts). */
export type Physics = 'hand-written' | 'engine';
export type Engine = Readonly<{ physics: Physics; mover: BallMover | null }>;
export const HAND_WRITTEN: Engine = { physics: 'hand-written', mover: null };

/** The part of the session its rules live in. */
export type Rules = { bugs: PongBugs; engine: Engine; game: PongState; prev: PongState };

/** Turns the classic-bug switches to `next`; the match goes on with them. */
export function setBugs(s: Rules, next: PongBugs): void {
  s.bugs = { ...next };
  if (Object.values(s.bugs).some(Boolean)) s.engine = HAND_WRITTEN;
  s.game = { ...s.game, config: createPongConfig({ ...s.game.config, bugs: s.bugs }) };
  s.prev = { ...s.prev, config: s.game.config };
}

/** The physics for the match under way and the next ones (`mover` null: hand-written). */
export function setPhysics(s: Rules, mover: BallMover | null): void {
  s.engine = mover ? { physics: 'engine', mover } : HAND_WRITTEN;
  if (mover && Object.values(s.bugs).some(Boolean)) setBugs(s, NO_BUGS);
}
