/**
 * Draws a Pong frame: the field, the walls, the paddles, the ball, the big scores and the
 * countdown. Pure drawing from data; no rules here.
 */
import type { Aabb, Vec2 } from '../../physics';
import type { PongState } from '../../sim/pong';
import type { View } from '../canvas';
import { labelScreen } from '../overlays/draw';

export const PONG_COLORS = {
  field: '#0a111c',
  fieldLine: 'rgba(169, 182, 201, 0.35)',
  wall: '#e8eef7',
  left: '#ffd166',
  right: '#4cc9f0',
  ball: '#f8fbff',
  text: '#e8eef7',
  muted: '#a9b6c9',
} as const;

/** Where things are drawn this frame (interpolated between two fixed steps). */
export type PongPose = Readonly<{ ball: Vec2; paddles: readonly [Aabb, Aabb] }>;

export type PongFrameOptions = Readonly<{
  /** Big text in the middle (the countdown), or null. */
  centerText: string | null;
  /** Smaller line under it, or null. */
  subText: string | null;
  /** Hide the ball (menu, win screen). */
  hideBall?: boolean;
  /** Draw the scores faint, so the debug overlay's labels read over them. */
  dimScores?: boolean;
  /** No scores at all (the menu is over the field: its title sat on the attract game's 0 0). */
  hideScores?: boolean;
}>;

/** The interpolated pose between `prev` and `next` at `alpha` ∈ [0, 1); no blending across a reset. */
export function interpolatePose(prev: PongState, next: PongState, alpha: number): PongPose {
  const a = Math.max(0, Math.min(1, alpha));
  const lerp = (p: Vec2, q: Vec2): Vec2 => ({ x: p.x + (q.x - p.x) * a, y: p.y + (q.y - p.y) * a });
  const jumped =
    prev.phase !== next.phase ||
    Math.hypot(
      next.ball.position.x - prev.ball.position.x,
      next.ball.position.y - prev.ball.position.y,
    ) > 2;
  const box = (p: Aabb, q: Aabb): Aabb => ({ min: lerp(p.min, q.min), max: lerp(p.max, q.max) });
  return {
    ball: jumped ? next.ball.position : lerp(prev.ball.position, next.ball.position),
    paddles: [box(prev.paddles[0], next.paddles[0]), box(prev.paddles[1], next.paddles[1])],
  };
}

function rectOf(view: View, box: Aabb): { x: number; y: number; w: number; h: number } {
  const a = view.worldToScreen(box.min);
  const b = view.worldToScreen(box.max);
  return {
    x: Math.min(a.x, b.x),
    y: Math.min(a.y, b.y),
    w: Math.abs(b.x - a.x),
    h: Math.abs(b.y - a.y),
  };
}

/** Draws the whole frame in CSS pixels (ctx already scaled for the DPR). */
export function drawPongFrame(
  ctx: CanvasRenderingContext2D,
  view: View,
  state: PongState,
  pose: PongPose,
  options: PongFrameOptions,
): void {
  const { width, height } = state.config;
  const field = rectOf(view, {
    min: { x: -width / 2, y: -height / 2 },
    max: { x: width / 2, y: height / 2 },
  });
  ctx.save();
  ctx.fillStyle = PONG_COLORS.field;
  ctx.fillRect(field.x, field.y, field.w, field.h);

  // Everything below is placed through the view, so a turned view (pongView.ts) works too.
  const line = (a: Vec2, b: Vec2): void => {
    const p = view.worldToScreen(a);
    const q = view.worldToScreen(b);
    ctx.moveTo(p.x, p.y);
    ctx.lineTo(q.x, q.y);
  };
  const short = Math.min(field.w, field.h);
  const turned = (() => {
    const a = view.worldToScreen({ x: 0, y: 0 });
    const b = view.worldToScreen({ x: 0, y: 1 });
    return Math.abs(b.x - a.x) > Math.abs(b.y - a.y);
  })();

  // Goal lines (faint) and the dashed centre line.
  ctx.strokeStyle = PONG_COLORS.fieldLine;
  ctx.lineWidth = 2;
  ctx.setLineDash([]);
  ctx.beginPath();
  line({ x: -width / 2, y: -height / 2 }, { x: -width / 2, y: height / 2 });
  line({ x: width / 2, y: -height / 2 }, { x: width / 2, y: height / 2 });
  ctx.stroke();
  const dash = Math.max(8, view.toScreenLength(height) / 30);
  ctx.setLineDash([dash, dash]);
  ctx.lineWidth = Math.max(3, view.toScreenLength(0.08));
  ctx.beginPath();
  line({ x: 0, y: -height / 2 }, { x: 0, y: height / 2 });
  ctx.stroke();
  ctx.setLineDash([]);

  // Scores: big, in each player's colour, readable from the back of a room; inside the field by
  // the top wall (turned: by the left edge of the screen).
  const scoreSize = Math.round(Math.max(40, Math.min(140, short * 0.2)));
  const inset = scoreSize * 0.62 + 8;
  ctx.globalAlpha = options.hideScores ? 0 : options.dimScores ? 0.3 : 1;
  const scoreAt = (x: number): Vec2 => {
    const p = view.worldToScreen({ x, y: height / 2 });
    return turned ? { x: p.x + inset, y: p.y } : { x: p.x, y: p.y + inset };
  };
  labelScreen(ctx, scoreAt(-width * 0.2), String(state.score[0]), {
    size: scoreSize,
    align: 'center',
    color: PONG_COLORS.left,
  });
  labelScreen(ctx, scoreAt(width * 0.2), String(state.score[1]), {
    size: scoreSize,
    align: 'center',
    color: PONG_COLORS.right,
  });
  ctx.globalAlpha = 1;

  // Walls: thick bright bars along the top and bottom boundaries, outside the field.
  const wall = view.toWorldLength(Math.max(4, view.toScreenLength(0.1)));
  ctx.fillStyle = PONG_COLORS.wall;
  for (const [y0, y1] of [
    [height / 2, height / 2 + wall],
    [-height / 2 - wall, -height / 2],
  ] as const) {
    const r = rectOf(view, { min: { x: -width / 2, y: y0 }, max: { x: width / 2, y: y1 } });
    ctx.fillRect(r.x, r.y, r.w, r.h);
  }

  // Paddles.
  const colours = [PONG_COLORS.left, PONG_COLORS.right];
  pose.paddles.forEach((box, i) => {
    const r = rectOf(view, box);
    ctx.fillStyle = colours[i]!;
    ctx.beginPath();
    ctx.roundRect(r.x, r.y, r.w, r.h, Math.min(6, r.w / 3));
    ctx.fill();
  });

  // Ball.
  if (!options.hideBall) {
    const p = view.worldToScreen(pose.ball);
    ctx.fillStyle = PONG_COLORS.ball;
    ctx.beginPath();
    ctx.arc(p.x, p.y, Math.max(3, view.toScreenLength(state.ball.radius)), 0, Math.PI * 2);
    ctx.fill();
  }

  if (options.centerText !== null) {
    const size = Math.round(Math.max(48, Math.min(180, short * 0.28)));
    labelScreen(ctx, { x: field.x + field.w / 2, y: field.y + field.h / 2 }, options.centerText, {
      size,
      align: 'center',
      color: PONG_COLORS.text,
    });
  }
  if (options.subText !== null) {
    const size = Math.round(Math.max(20, Math.min(44, short * 0.065)));
    labelScreen(
      ctx,
      { x: field.x + field.w / 2, y: field.y + field.h / 2 + short * 0.2 },
      options.subText,
      { size, align: 'center', color: PONG_COLORS.muted },
    );
  }
  ctx.restore();
}
