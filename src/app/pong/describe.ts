/**
 * The Pong field in words, for the canvas's live description (src/app/liveDescription.ts): the
 * score, where the ball is and where it goes, and the paddles, in the field's own units (the
 * centre is (0, 0), y up). Pure: the game and the screen in, a sentence out.
 */
import type { PongState, Side } from '../../sim/pong';
import type { Mode, Screen } from './session';

const f = (x: number): string => (Math.abs(x) < 0.05 ? '0' : x.toFixed(1));

/** "left and up" for a velocity (the field's y is up). */
function heading(vx: number, vy: number): string {
  const h = Math.abs(vx) < 1e-6 ? '' : vx > 0 ? 'right' : 'left';
  const v = Math.abs(vy) < 0.1 * Math.hypot(vx, vy) ? '' : vy > 0 ? 'up' : 'down';
  return [h, v].filter((w) => w !== '').join(' and ') || 'nowhere';
}

export function describePong(
  game: PongState,
  screen: Screen,
  mode: Mode,
  paused: boolean,
  name: (side: Side) => string,
): string {
  if (screen === 'menu') return 'Menu. Behind it the computer plays itself.';
  const [l, r] = game.score;
  const parts = [`${name('left')} ${l}, ${name('right')} ${r}.`];
  if (game.phase === 'win' && game.winner) {
    parts.push(`${name(game.winner)} wins.`);
  } else if (game.phase === 'countdown') {
    parts.push(`${name(game.server)} serves soon.`);
  } else {
    const b = game.ball;
    const speed = Math.hypot(b.velocity.x, b.velocity.y);
    parts.push(
      `Ball at (${f(b.position.x)}, ${f(b.position.y)}) moving ${heading(b.velocity.x, b.velocity.y)} at ${f(speed)} units per second.`,
    );
    const mid = (i: 0 | 1): string => f((game.paddles[i].min.y + game.paddles[i].max.y) / 2);
    parts.push(`Paddles at height ${mid(0)} (left) and ${mid(1)} (right).`);
  }
  if (mode === 'watch') parts.push('The computer plays both sides.');
  if (paused) parts.push('Paused.');
  return parts.join(' ');
}
