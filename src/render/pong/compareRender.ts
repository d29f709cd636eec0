/**
 * One side of the side-by-side view: the field as the game draws it, the
 * ball's whole trajectory for the serve, and each contact of the run marked, in the side's colour.
 */
import type { CompareRun } from '../../sim/pong';
import type { View } from '../canvas';
import { type Draw, dot, trail } from '../overlays/draw';
import { drawPongFrame, interpolatePose } from './pongRender';

export const COMPARE_COLORS = { 'hand-written': '#06d6a0', engine: '#f8961e' } as const;

export function drawCompareSide(
  ctx: CanvasRenderingContext2D,
  view: View,
  run: CompareRun,
  physics: keyof typeof COMPARE_COLORS,
  font: number,
): void {
  const color = COMPARE_COLORS[physics];
  drawPongFrame(ctx, view, run.state, interpolatePose(run.state, run.state, 1), {
    centerText: null,
    subText: null,
    dimScores: true,
    hideBall: run.state.phase !== 'play',
  });
  const d: Draw = { ctx, view, font };
  trail(d, run.path, color, Math.max(2, font / 6));
  const ends = run.path.at(-1);
  if (ends) dot(d, ends, 6, color);
}
