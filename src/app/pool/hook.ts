/**
 * window.ricochet for the pool page (docs/hook.md): the loop's controls
 * and the active scene's snapshot through hookForLoop, page coordinates for a test's pointer, and
 * the "Your code" part once the page attaches it (its automation as `studentCode`, and `code` in
 * every state()). The student part is attached after the page is built because it needs the
 * worksheet controller; state() reads it when called, so it is never wrapped from outside.
 */
import type { Vec2 } from '../../physics';
import type { View } from '../../render/canvas';
import { type RicochetHook, hookForLoop, installRicochet } from '../automation';
import type { Loop } from '../loop';
import type { PoolScene } from '../poolUrl';
import type { SceneController } from './controller';
import { POOL_SETTINGS_KEY } from './settings';

/** The student-code part as the hook sees it (src/app/pool/studentCode.ts builds it). */
export type StudentHookPart = Readonly<{ automation: unknown; inUse(): unknown }>;

export type PoolHookParts = Readonly<{
  loop: () => Loop;
  scene: () => PoolScene;
  active: () => SceneController;
  paused: () => boolean;
  view: () => View;
  canvas: HTMLCanvasElement;
  setScene: (next: PoolScene) => void;
}>;

/** Installs window.ricochet; returns how to attach the student part later. */
export function installPoolHook(parts: PoolHookParts): {
  hook: RicochetHook;
  attachStudent(part: StudentHookPart): void;
} {
  let student: StudentHookPart | null = null;
  const pageOffset = (): Vec2 => {
    const r = parts.canvas.getBoundingClientRect();
    return { x: r.left, y: r.top };
  };
  const hook = installRicochet(
    hookForLoop(parts.loop, {
      scene: parts.scene,
      state: () => {
        const frame = parts.active().frame(parts.paused());
        const s = JSON.parse(JSON.stringify(frame.snapshot())) as object;
        return student ? { ...s, code: student.inUse() } : s;
      },
      worldToScreen: (p) => {
        const q = parts.view().worldToScreen(p);
        const o = pageOffset();
        return { x: q.x + o.x, y: q.y + o.y };
      },
      screenToWorld: (p) => {
        const o = pageOffset();
        return parts.view().screenToWorld({ x: p.x - o.x, y: p.y - o.y });
      },
      settingsKey: POOL_SETTINGS_KEY,
      extra: { setScene: parts.setScene },
    }),
  );
  return {
    hook,
    attachStudent(part) {
      student = part;
      (hook as unknown as Record<string, unknown>).studentCode = part.automation;
    },
  };
}
