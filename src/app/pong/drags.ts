/**
 * Touch and mouse on the field: a press drags a paddle toward the pointer's height. In 2 players
 * each pointer takes the paddle of the half it pressed on (by world x, so a turned view works
 * too); in 1 player only the left paddle is yours. Several fingers at once are fine.
 */
import type { Vec2 } from '../../physics';
import type { Side } from '../../sim/pong';
import type { Mode, PaddleDrag, Screen } from './session';

export type PaddleDrags = Readonly<{
  /** The drags in progress (for TickInput.drags). */
  current(): Iterable<PaddleDrag>;
  clear(): void;
  dispose(): void;
}>;

export type DragContext = Readonly<{
  screen(): Screen;
  mode(): Mode;
  /** CSS pixels relative to the canvas → world. */
  toWorld(p: Vec2): Vec2;
  /** Called on each press that takes a paddle (e.g. to focus the canvas). */
  onPress?(): void;
}>;

/** Which paddle a press at world point `p` takes, or null when it takes none. */
export function sideForPress(mode: Mode, p: Vec2): Side | null {
  if (mode === '2p') return p.x > 0 ? 'right' : 'left';
  if (mode === '1p') return 'left';
  return null;
}

export function attachPaddleDrags(canvas: HTMLCanvasElement, ctx: DragContext): PaddleDrags {
  const drags = new Map<number, { side: Side; y: number }>();
  const local = (e: PointerEvent): Vec2 => {
    const r = canvas.getBoundingClientRect();
    return ctx.toWorld({ x: e.clientX - r.left, y: e.clientY - r.top });
  };
  const onDown = (e: PointerEvent): void => {
    if (ctx.screen() !== 'game') return;
    const p = local(e);
    const side = sideForPress(ctx.mode(), p);
    if (side === null) return;
    e.preventDefault();
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      // Synthetic pointers may not be capturable; dragging still works over the canvas.
    }
    drags.set(e.pointerId, { side, y: p.y });
    ctx.onPress?.();
  };
  const onMove = (e: PointerEvent): void => {
    const d = drags.get(e.pointerId);
    if (d) d.y = local(e).y;
  };
  const end = (e: PointerEvent): void => void drags.delete(e.pointerId);
  const noMenu = (e: Event): void => e.preventDefault();
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointermove', onMove);
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('lostpointercapture', end);
  canvas.addEventListener('contextmenu', noMenu);
  return {
    current: () => drags.values(),
    clear: () => drags.clear(),
    dispose() {
      canvas.removeEventListener('pointerdown', onDown);
      canvas.removeEventListener('pointermove', onMove);
      canvas.removeEventListener('pointerup', end);
      canvas.removeEventListener('pointercancel', end);
      canvas.removeEventListener('lostpointercapture', end);
      canvas.removeEventListener('contextmenu', noMenu);
    },
  };
}
