/**
 * Pong's `window.ricochet` (docs/hook.md): state, stepping and page↔world points for the
 * tests, plus Pong's extras (start, menu, student code, sound, view, physics).
 */
import { DIFFICULTIES, type Difficulty } from '../../sim/pong';
import type { PongView } from '../../render/pong/pongView';
import { hookForLoop, installRicochet } from '../automation';
import type { Loop } from '../loop';
import { settingsKey } from '../storage';
import type { PhysicsSwitch } from './physics';
import type { Mode, Physics, PongSession } from './session';
import { pongSnapshot } from './snapshot';
import type { SoundControls } from './soundControls';
import type { attachPongStudentCode } from './studentCode';

export type PongHookParts = Readonly<{
  loop: Loop;
  session: PongSession;
  canvas: HTMLCanvasElement;
  view: () => PongView;
  studentCode: ReturnType<typeof attachPongStudentCode>;
  sound: SoundControls;
  physics: PhysicsSwitch;
  start(mode: Mode, level: Difficulty): void;
  toMenu(): void;
  /** The debug overlay's label boxes last frame (CSS px of the canvas) and the canvas size. */
  debugLabels(): unknown;
  /** The side-by-side view's controls (src/app/pong/compare.ts). */
  compare: unknown;
}>;

export function installPongHook(h: PongHookParts): void {
  const { loop, session, canvas, view, sound } = h;
  installRicochet(
    hookForLoop(loop, {
      scene: 'pong',
      state: () => ({ ...pongSnapshot(session, loop.paused), code: h.studentCode.inUse() }),
      worldToScreen: (p) => {
        const r = canvas.getBoundingClientRect();
        const s = view().worldToScreen(p);
        return { x: s.x + r.left, y: s.y + r.top };
      },
      screenToWorld: (p) => {
        const r = canvas.getBoundingClientRect();
        return view().screenToWorld({ x: p.x - r.left, y: p.y - r.top });
      },
      settingsKey: settingsKey('pong'),
      extra: {
        /** Starts a game: `start('1p', 'hard')` or `start('2p')`. */
        start: (m: '1p' | '2p' | 'watch' = '1p', d: Difficulty = session.difficulty) => {
          if (m !== '1p' && m !== '2p' && m !== 'watch')
            throw new RangeError(`start(mode): '1p', '2p' or 'watch' (got ${String(m)})`);
          if (!DIFFICULTIES.includes(d))
            throw new RangeError(`start(mode, difficulty): one of ${DIFFICULTIES.join(', ')}`);
          h.start(m, d);
        },
        menu: () => h.toMenu(),
        /** Switches the physics: `await setPhysics('engine')` resolves to what is in force. */
        setPhysics: (p: Physics) => {
          if (p !== 'engine' && p !== 'hand-written')
            throw new RangeError(`setPhysics: 'hand-written' or 'engine' (got ${String(p)})`);
          return h.physics.set(p);
        },
        /** Student code: set(exercise, source) → Report, use(on). */
        studentCode: h.studentCode.automation,
        /** The sound bank's status (kept out of state(), which must not change while paused). */
        sound: () => ({
          status: sound.bank.status,
          reason: sound.bank.reason ?? null,
          muted: sound.bank.muted,
          volume: sound.bank.volume,
          music: sound.bank.musicOn,
        }),
        /** Side by side: open(serve), close(), hold(on), step(n), state(). */
        compare: h.compare,
        /** The debug overlay's labels as placed last frame. */
        debugLabels: () => h.debugLabels(),
        /** Whether the field is turned a quarter turn (a tall screen). */
        view: () => ({ rotated: view().rotated, scale: view().scale }),
      },
    }),
  );
}
