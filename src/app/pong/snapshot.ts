/** `window.ricochet.state()` for Pong: a JSON snapshot in world units (docs/hook.md). */
import type { PongSession } from './session';

export function pongSnapshot(session: PongSession, paused: boolean) {
  const game = session.game;
  return {
    scene: 'pong' as const,
    mode: session.mode,
    phase: session.screen === 'menu' ? ('menu' as const) : game.phase,
    paused,
    ball: game.ball,
    paddles: game.paddles,
    score: game.score,
    server: game.server,
    winner: game.winner,
    countdown: game.countdown,
    rally: game.rally,
    hits: game.hits,
    time: game.time,
    steps: game.steps,
    targetScore: game.config.targetScore,
    difficulty: session.difficulty,
    field: { width: game.config.width, height: game.config.height },
    bugs: session.bugs,
    /** 'engine' (Box2D via planck.js) or 'hand-written': what moves the ball now. */
    physics: session.physics,
    demo: session.demo?.name ?? null,
    lastContact: game.lastContact,
  };
}
