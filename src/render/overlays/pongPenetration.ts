/**
 * A magnifier for the classic bugs on a projector: when the ball ends a step inside a wall or a
 * paddle (the "No position correction" and "Check, then move" demos leave it 0.07–0.10 units
 * in, about 5 px at 1024×768), a round lens beside it draws the spot ten times larger, with the
 * depth written under it, so the back of a room sees the ball sunk into the wall.
 *
 * Depth against an axis-aligned wall: how far the ball's edge is past the wall's line,
 * r − (distance from the centre to the line). Against a paddle box: r − |c − q|, q the box's
 * closest point to the centre (Ericson, Real-Time Collision Detection §5.1.3), or r plus the
 * distance to the nearest face when the centre is inside the box.
 */
import { type Aabb, type Vec2, closestPointOnAabb } from '../../physics';
import type { PongState } from '../../sim/pong';
import { COLORS, type Draw, labelScreen } from './draw';

export type Penetration = Readonly<{
  /** How far the ball is inside, world units (> 0). */
  depth: number;
  /** The point of the surface nearest the ball's centre. */
  surface: Vec2;
  /** Unit normal of the surface, toward the ball's centre. */
  normal: Vec2;
  what: 'wall' | 'paddle';
  /** The box or band drawn as the solid in the lens (world units). */
  solid: Aabb;
}>;

/**
 * Smaller overlaps are not the bug: Box2D, under engine physics, lets a contact sink by its
 * polygon radius and linear slop (0.01 + 0.005 units at Pong's 1 m per unit) as it resolves.
 */
export const MIN_DEPTH = 0.02;

/** The deepest overlap of the ball (centre `c`) with a wall or a paddle, or null. */
export function penetration(
  state: PongState,
  c: Vec2,
  paddles: readonly [Aabb, Aabb],
): Penetration | null {
  const r = state.ball.radius;
  const { width, height } = state.config;
  const top = height / 2;
  const found: Penetration[] = [];
  const band = (y0: number, y1: number): Aabb => ({
    min: { x: -width / 2, y: y0 },
    max: { x: width / 2, y: y1 },
  });
  found.push(
    {
      depth: c.y + r - top,
      surface: { x: c.x, y: top },
      normal: { x: 0, y: -1 },
      what: 'wall',
      solid: band(top, top + 2),
    },
    {
      depth: -top - (c.y - r),
      surface: { x: c.x, y: -top },
      normal: { x: 0, y: 1 },
      what: 'wall',
      solid: band(-top - 2, -top),
    },
  );
  for (const box of paddles) {
    const q = closestPointOnAabb(c, box);
    const dx = c.x - q.x;
    const dy = c.y - q.y;
    const d = Math.hypot(dx, dy);
    if (d > 0) {
      found.push({
        depth: r - d,
        surface: q,
        normal: { x: dx / d, y: dy / d },
        what: 'paddle',
        solid: box,
      });
    } else {
      // The centre inside the box: out through the nearest face.
      const faces = [
        { depth: c.x - box.min.x, n: { x: -1, y: 0 }, s: { x: box.min.x, y: c.y } },
        { depth: box.max.x - c.x, n: { x: 1, y: 0 }, s: { x: box.max.x, y: c.y } },
        { depth: c.y - box.min.y, n: { x: 0, y: -1 }, s: { x: c.x, y: box.min.y } },
        { depth: box.max.y - c.y, n: { x: 0, y: 1 }, s: { x: c.x, y: box.max.y } },
      ].sort((a, b) => a.depth - b.depth)[0]!;
      found.push({
        depth: r + faces.depth,
        surface: faces.s,
        normal: faces.n,
        what: 'paddle',
        solid: box,
      });
    }
  }
  const deepest = found.reduce((a, b) => (b.depth > a.depth ? b : a));
  return deepest.depth > MIN_DEPTH ? deepest : null;
}

/** How much the lens enlarges. */
export const LENS_ZOOM = 10;

/** Draws the lens beside the ball when it is inside a wall or a paddle; returns its box, or null. */
export function penetrationLens(
  d: Draw,
  state: PongState,
  ball: Vec2,
  paddles: readonly [Aabb, Aabb],
): { x: number; y: number; w: number; h: number } | null {
  const p = penetration(state, ball, paddles);
  if (!p) return null;
  const { ctx, view } = d;
  const field = {
    a: view.worldToScreen({ x: -state.config.width / 2, y: state.config.height / 2 }),
    b: view.worldToScreen({ x: state.config.width / 2, y: -state.config.height / 2 }),
  };
  const fx0 = Math.min(field.a.x, field.b.x);
  const fx1 = Math.max(field.a.x, field.b.x);
  const fy0 = Math.min(field.a.y, field.b.y);
  const fy1 = Math.max(field.a.y, field.b.y);
  const R = Math.max(40, Math.min(110, (fy1 - fy0) / 4, (fx1 - fx0) / 6));
  const focus = view.worldToScreen(p.surface);
  // The lens sits toward the field's middle from the contact, clear of the spot it enlarges.
  const mid = { x: (fx0 + fx1) / 2, y: (fy0 + fy1) / 2 };
  const away = { x: mid.x - focus.x, y: mid.y - focus.y };
  const len = Math.hypot(away.x, away.y) || 1;
  const cx = Math.min(fx1 - R - 4, Math.max(fx0 + R + 4, focus.x + (away.x / len) * (R + 24)));
  const cy = Math.min(fy1 - R - 30, Math.max(fy0 + R + 4, focus.y + (away.y / len) * (R + 24)));
  const toLens = (w: Vec2): Vec2 => {
    const s = view.worldToScreen(w);
    return { x: cx + (s.x - focus.x) * LENS_ZOOM, y: cy + (s.y - focus.y) * LENS_ZOOM };
  };
  ctx.save();
  ctx.beginPath();
  ctx.arc(cx, cy, R, 0, Math.PI * 2);
  ctx.fillStyle = '#0a111c';
  ctx.fill();
  ctx.clip();
  // The solid (wall band or paddle), the ball, and the depth between the surface and its edge.
  const a = toLens(p.solid.min);
  const b = toLens(p.solid.max);
  ctx.fillStyle = p.what === 'wall' ? COLORS.wall : COLORS.muted;
  ctx.fillRect(Math.min(a.x, b.x), Math.min(a.y, b.y), Math.abs(b.x - a.x), Math.abs(b.y - a.y));
  const c = toLens(ball);
  const r = view.toScreenLength(state.ball.radius) * LENS_ZOOM;
  ctx.beginPath();
  ctx.arc(c.x, c.y, r, 0, Math.PI * 2);
  ctx.fillStyle = 'rgba(255, 209, 102, 0.55)';
  ctx.fill();
  ctx.lineWidth = 3;
  ctx.strokeStyle = COLORS.vi;
  ctx.stroke();
  const edge = toLens({
    x: ball.x - p.normal.x * state.ball.radius,
    y: ball.y - p.normal.y * state.ball.radius,
  });
  const s = toLens(p.surface);
  ctx.beginPath();
  ctx.moveTo(s.x, s.y);
  ctx.lineTo(edge.x, edge.y);
  ctx.lineWidth = 4;
  ctx.strokeStyle = COLORS.danger;
  ctx.stroke();
  ctx.restore();
  ctx.beginPath();
  ctx.arc(cx, cy, R, 0, Math.PI * 2);
  ctx.lineWidth = 3;
  ctx.strokeStyle = COLORS.danger;
  ctx.stroke();
  const text = `${p.depth.toFixed(3)} inside the ${p.what} (×${LENS_ZOOM})`;
  labelScreen(ctx, { x: cx, y: cy + R + d.font * 0.8 }, text, {
    size: d.font,
    align: 'center',
    color: COLORS.danger,
  });
  return { x: cx - R, y: cy - R, w: 2 * R, h: 2 * R + d.font * 1.6 };
}
