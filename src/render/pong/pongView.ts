/**
 * The view for Pong's field: the field (with a small margin) fitted into the canvas, turned a
 * quarter turn on a tall screen so a phone held upright gets a field that fills it (in portrait
 * the flat field would use a fifth of the screen). Turned, the left player's goal
 * is at the bottom and the right player's at the top; world +x points up the screen and world +y
 * to the left, a rotation (not a mirror), so nothing is drawn back to front.
 */
import type { View } from '../canvas';

export type PongView = View & Readonly<{ rotated: boolean }>;

/** Margin around the field in world units (room for the walls and labels). */
const WORLD_MARGIN = 0.35;

/**
 * Fits a field `width` × `height` into `size` (CSS pixels) with `margin` pixels each side. It is
 * turned when that makes it at least 15 % larger (so a square-ish window does not flip back and
 * forth as it is resized by a pixel).
 *
 * `reserveBottom` (CSS px) is room wanted under the field for something drawn over the canvas's
 * foot (the pause bar): when the fitted field leaves spare height, the field moves up by as much
 * of that spare as the reserve needs, never more than half of it (so it stays inside its top
 * margin), and the scale never changes. With the field centred, the gap under it is
 * spare/2 + margin; moving up by d makes it spare/2 + d + margin, so d = reserve − spare/2 −
 * margin, clamped to [0, spare/2].
 */
export function pongView(
  field: Readonly<{ width: number; height: number }>,
  size: Readonly<{ width: number; height: number }>,
  margin = 12,
  allowRotate = true,
  reserveBottom = 0,
): PongView {
  const W = field.width + 2 * WORLD_MARGIN;
  const H = field.height + 2 * WORLD_MARGIN;
  const aw = Math.max(1, size.width - 2 * margin);
  const ah = Math.max(1, size.height - 2 * margin);
  const flat = Math.min(aw / W, ah / H);
  const turned = Math.min(aw / H, ah / W);
  const rotated = allowRotate && turned > flat * 1.15;
  let s = rotated ? turned : flat;
  if (!Number.isFinite(s) || s <= 0) s = 1;
  const cx = size.width / 2;
  const spare = Math.max(0, ah - (rotated ? W : H) * s);
  const reserve = Number.isFinite(reserveBottom) ? reserveBottom : 0;
  const up = Math.min(spare / 2, Math.max(0, reserve - spare / 2 - margin));
  const cy = size.height / 2 - up;
  return {
    scale: s,
    yUp: true,
    origin: { x: cx, y: cy },
    rotated,
    worldToScreen: rotated
      ? (p) => ({ x: cx - p.y * s, y: cy - p.x * s })
      : (p) => ({ x: cx + p.x * s, y: cy - p.y * s }),
    screenToWorld: rotated
      ? (p) => ({ x: (cy - p.y) / s, y: (cx - p.x) / s })
      : (p) => ({ x: (p.x - cx) / s, y: (cy - p.y) / s }),
    toScreenLength: (l) => l * s,
    toWorldLength: (l) => l / s,
  };
}
