/**
 * The pointer on the pool canvas: ./gestures.ts decides what a press, a move and a release
 * mean, and this applies their effects to the active scene (a drag moves a ball or a wall end;
 * a release of the cue shoots). It holds the gesture under way and the handle hovered.
 */
import type { View } from '../../render/canvas';
import { aimCue } from '../../sim/worksheet';
import { type PointerControl, attachPointer } from '../input';
import type { SceneController } from './controller';
import * as gestures from './gestures';

export type ScenePointer = {
  readonly control: PointerControl;
  readonly gesture: gestures.Gesture | null;
  /** The wall end under the pointer (the cursor shows it can be grabbed), or null. */
  readonly hover: gestures.Target | null;
  /** Ends the gesture under way as cancelled (a scene switch): a dragged thing goes back. */
  cancelGesture(): void;
};

export type ScenePointerHost = Readonly<{
  active(): SceneController;
  view(): View;
  notify(text: string): void;
  draw(): void;
  /** A gesture ended: the scene changed for good (the address and the description follow). */
  ended(): void;
}>;

export function attachScenePointer(
  canvas: HTMLCanvasElement,
  host: ScenePointerHost,
): ScenePointer {
  let gesture: gestures.Gesture | null = null;
  let hover: gestures.Target | null = null;
  const apply = (step: gestures.Step): void => {
    gesture = step.gesture;
    for (const e of step.effects) {
      const c = host.active();
      if (e.type === 'move') c.drag(e.target, e.to);
      else {
        const ball = c.cueBall();
        if (!ball) continue;
        const aim = aimCue(ball, e.press, e.pointer, c.cue);
        if (aim.pull > 0 && (aim.velocity.x !== 0 || aim.velocity.y !== 0)) c.shoot(aim.velocity);
      }
    }
  };
  const end = (step: gestures.Step): void => {
    apply(step);
    host.active().endDrag();
    host.ended();
  };
  const at = (sp: { x: number; y: number }) => host.view().screenToWorld(sp);
  const control = attachPointer(canvas, {
    down(sp, info) {
      if (info.button !== 0) return false;
      canvas.focus({ preventScroll: true });
      const v = host.view();
      const p = v.screenToWorld(sp);
      const c = host.active();
      const r = gestures.press(p, c.hitTest(p, v), c.cueProblem());
      if (r.refused) {
        host.notify(r.refused);
        return false;
      }
      apply(r);
      host.draw();
      return true;
    },
    move(sp) {
      apply(gestures.move(gesture, at(sp)));
      host.draw();
    },
    up(sp) {
      end(gestures.release(gesture, at(sp)));
    },
    cancel() {
      end(gestures.cancel(gesture));
    },
    hover(sp) {
      const v = host.view();
      const hit = host.active().hitTest(v.screenToWorld(sp), v);
      const next = hit?.target.kind === 'handle' ? hit.target : null;
      if (
        next?.kind !== hover?.kind ||
        (next?.kind === 'handle' && hover?.kind === 'handle' && next.end !== hover.end)
      ) {
        hover = next;
        canvas.style.cursor = hover ? 'grab' : 'crosshair';
        host.draw();
      }
    },
  });
  // A second button during a drag cancels it (Chromium reports a chord only through `buttons`).
  canvas.addEventListener('pointermove', (e) => {
    if (control.active && gestures.isChord(e.buttons)) control.cancel();
  });
  return {
    control,
    get gesture() {
      return gesture;
    },
    get hover() {
      return hover;
    },
    cancelGesture() {
      if (gesture) end(gestures.cancel(gesture));
    },
  };
}
