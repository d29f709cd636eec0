/**
 * One frame of the Pong field: the game interpolated by `alpha` between its last two fixed
 * steps, the countdown, and the debug overlay when it is open. Returns the overlay's labels
 * (for `window.ricochet.debugLabels()`), or [] with the debugger closed.
 */
import type { CrispCanvas } from '../../render/canvas';
import { type DebugLabel, drawPongDebug } from '../../render/overlays/pongDebug';
import { drawPongFrame, interpolatePose } from '../../render/pong/pongRender';
import type { PongView } from '../../render/pong/pongView';
import type { PongSession } from './session';

export function drawField(
  crisp: CrispCanvas,
  view: PongView,
  session: PongSession,
  alpha: number,
  debugOpen: boolean,
): DebugLabel[] {
  crisp.clear('#0a111c');
  const { game, prev } = session;
  const pose = interpolatePose(prev, game, alpha);
  const counting = session.screen === 'game' && game.phase === 'countdown';
  const third = game.config.countdown / 3;
  const serve = session.mode === '1p' && game.server === 'left' ? 'serve' : 'serves';
  drawPongFrame(crisp.ctx, view, game, pose, {
    centerText: counting
      ? String(Math.min(3, Math.max(1, Math.ceil(game.countdown / Math.max(third, 1e-9)))))
      : null,
    subText: counting ? `${session.playerName(game.server)} ${serve}` : null,
    hideBall: game.phase === 'win',
    dimScores: debugOpen,
    hideScores: session.screen === 'menu',
  });
  if (!debugOpen) return [];
  const font = Math.round(
    Math.max(15, Math.min(24, Math.min(crisp.size.height, crisp.size.width) / 36)),
  );
  return drawPongDebug(
    { ctx: crisp.ctx, view, font },
    { state: game, ball: pose.ball, paddles: pose.paddles, traces: session.traces },
  );
}
