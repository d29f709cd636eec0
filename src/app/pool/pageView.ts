/**
 * Where the pool page looks: the world rectangle it frames (the whole scene, the link's mark,
 * or the last contact), the view that fits it to the canvas, the text size, and the cue as it is
 * drawn while the student aims. It holds one choice, the framing; the rest is read afresh.
 */
import { aimCue } from '../../sim/worksheet';
import { type View, fitView } from '../../render/canvas';
import type { CueDrawing } from '../../render/pool/worksheetRender';
import type { Mark, PoolScene } from '../poolUrl';
import { type SceneController, frameAround } from './controller';
import type { Gesture } from './gestures';
import type { Framing } from './panel';

export type PageView = {
  framing: Framing;
  /** The link's mark when it belongs to `c`'s scene, else null. */
  markFor(c: SceneController): Mark | null;
  view(): View;
  /** The canvas's text size in CSS pixels (larger on wide screens and in projector mode). */
  font(): number;
  /** The cue and its aim line while `gesture` aims it, else null. */
  cueDrawing(v: View, gesture: Gesture | null): CueDrawing | null;
};

export function createPageView(
  size: () => Readonly<{ width: number; height: number }>,
  active: () => SceneController,
  link: Readonly<{ mark: Mark | null; scene: PoolScene }>,
  projector: () => boolean,
): PageView {
  const markFor = (c: SceneController) => (link.mark && c.scene === link.scene ? link.mark : null);
  const page: PageView = {
    framing: link.mark ? 'mark' : 'scene',
    markFor,
    view() {
      const c = active();
      let world = c.world();
      const r = c.radius();
      const m = markFor(c);
      const ball = m?.focus ?? c.cueBall();
      if (page.framing === 'mark' && m)
        world = frameAround(ball ? [m.at, ball] : [m.at], 6 * r, 8 * r);
      else if (page.framing === 'contact') {
        const p = c.lastContact();
        if (p) world = frameAround([p], 0, 4 * r);
      }
      return fitView(world, size(), { yUp: true, margin: c.scene === 'worksheet' ? 24 : 12 });
    },
    font() {
      const width = size().width;
      const base = width >= 1400 ? 22 : width >= 900 ? 18 : 15;
      return projector() ? Math.round(base * 1.3) : base;
    },
    cueDrawing(v, gesture) {
      const c = active();
      const ball = c.cueBall();
      if (gesture?.kind !== 'cue' || !ball) return null;
      const aim = aimCue(ball, gesture.press, gesture.pointer, c.cue);
      return {
        ball,
        pointer: gesture.pointer,
        direction: aim.direction,
        power: aim.power,
        speed: Math.hypot(aim.velocity.x, aim.velocity.y),
        aimLength: v.toWorldLength(c.scene === 'worksheet' ? 260 : 160),
      };
    },
  };
  return page;
}
