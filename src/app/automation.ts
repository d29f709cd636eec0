/**
 * The `window.ricochet` automation hook (docs/hook.md): one object per game page for end-to-end
 * tests and for curious students in the browser console.
 *
 *   installRicochet(hookForLoop(loop, { scene: 'pong', state, worldToScreen, screenToWorld }));
 *
 * `state()` returns a JSON-safe snapshot in world units; `worldToScreen`/`screenToWorld` use CSS
 * pixels of the page (relative to the viewport, so a test can click there).
 */
import type { Vec2 } from '../physics';
import type { Loop } from './loop';

export type RicochetHook = {
  /** 'pong' | 'worksheet' | 'pool' | … */
  readonly scene: string;
  readonly paused: boolean;
  pause(): void;
  resume(): void;
  /** Advance n fixed steps (default 1) while paused. */
  step(n?: number): void;
  /** A JSON snapshot of the scene as drawn now, in world units. */
  state(): unknown;
  worldToScreen(p: Vec2): Vec2;
  screenToWorld(p: Vec2): Vec2;
  /** Optional: the storage key of this page's saved settings (for reliability tests). */
  readonly settingsKey?: string;
  /** Optional (set by hookForLoop): fixed steps run so far, live. */
  readonly ticks?: number;
  /**
   * Optional (set by hookForLoop): frames the loop has run so far, paused or not, live. A test
   * that checks nothing moved waits for this to grow, so it knows the page really ran meanwhile.
   */
  readonly frames?: number;
  /**
   * Optional (set by hookForLoop): true while the loop sleeps (its scene at rest, it requests no
   * frames until an input wakes it). A sleeping loop has run and found nothing to do.
   */
  readonly sleeping?: boolean;
  /** Optional (set by hookForLoop): the fixed step in seconds. */
  readonly dt?: number;
};

declare global {
  interface Window {
    ricochet?: RicochetHook;
  }
}

export type HookParts = Readonly<{
  /** The scene's name, or a function giving it now (a page with several scenes). */
  scene: string | (() => string);
  state(): unknown;
  worldToScreen(p: Vec2): Vec2;
  screenToWorld(p: Vec2): Vec2;
  settingsKey?: string;
  /** Extra members (for example `setTimeScale`) copied onto the hook. */
  extra?: Record<string, unknown>;
}>;

/**
 * Builds a hook whose pause state and stepping are the loop's own (`paused` and `ticks` stay
 * live). Pass a function for a page whose active loop changes (pool.html has one per scene):
 * every member then follows the loop active at the time of the call. The e2e tests rely on
 * `ticks` to see that the loop steps and on `frames` to see that it runs while paused.
 */
export function hookForLoop(loop: Loop | (() => Loop), parts: HookParts): RicochetHook {
  const current = typeof loop === 'function' ? loop : () => loop;
  const scene = parts.scene;
  const hook: RicochetHook = {
    ...(parts.extra ?? {}),
    get scene() {
      return typeof scene === 'function' ? scene() : scene;
    },
    get paused() {
      return current().paused;
    },
    get ticks() {
      return current().ticks;
    },
    get frames() {
      return current().frames;
    },
    get sleeping() {
      return current().sleeping;
    },
    get dt() {
      return current().dt;
    },
    pause: () => current().pause('user'),
    resume: () => current().resume(),
    step: (n = 1) => current().step(n),
    state: () => parts.state(),
    worldToScreen: (p) => parts.worldToScreen(p),
    screenToWorld: (p) => parts.screenToWorld(p),
    ...(parts.settingsKey !== undefined ? { settingsKey: parts.settingsKey } : {}),
  };
  return hook;
}

/** Exposes `hook` as `window.ricochet` (read-only binding) and returns it. */
export function installRicochet(hook: RicochetHook, target: Window = window): RicochetHook {
  Object.defineProperty(target, 'ricochet', {
    value: hook,
    configurable: true,
    enumerable: true,
    writable: false,
  });
  return hook;
}
