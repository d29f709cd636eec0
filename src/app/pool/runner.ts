/**
 * The two scenes' loops (each scene has its own fixed dt) behind one switch. Callbacks from the
 * loops go only to listener lists that exist from the start, so a pause during start-up (a page
 * opened in a background tab) reaches whatever has subscribed by then, and nothing else: the
 * crash where the pause callback wrote to a panel that did not exist yet cannot happen.
 */
import { type Loop, createLoop } from '../loop';
import { pauseWhenHidden } from '../pauseWhenHidden';
import { wakeOnInput } from '../wakeOnInput';
import type { PoolScene } from '../poolUrl';
import type { SceneController } from './controller';

export type Runner = {
  readonly scene: PoolScene;
  /** The active scene's loop. */
  readonly loop: Loop;
  readonly paused: boolean;
  setScene(next: PoolScene): void;
  togglePause(): void;
  setTimeScale(scale: number): void;
  /** Starts the active loop and pauses both when the page is hidden. Call once, last. */
  start(doc: Document): void;
  /** Called after every frame and step (to draw). */
  onFrame(fn: () => void): void;
  /** Called when paused/running changes or the scene switches. */
  onChange(fn: () => void): void;
  /** Called when the active loop starts or stops dropping time. */
  onBehind(fn: (behind: boolean) => void): void;
};

export function createRunner(
  scenes: Readonly<Record<PoolScene, Pick<SceneController, 'dt' | 'step' | 'atRest'>>>,
  initial: PoolScene,
  options: Readonly<{ paused: boolean; timeScale: number }>,
): Runner {
  const frameFns: Array<() => void> = [];
  const changeFns: Array<() => void> = [];
  const behindFns: Array<(b: boolean) => void> = [];
  let scene = initial;
  // A paused scene, or one at rest, sleeps (no frames) until an input wakes it (`wakeOnInput`)
  // or the page changes it from outside (page.ts `changed`): a table left between shots costs no CPU.
  const make = (s: PoolScene): Loop => {
    const loop: Loop = createLoop({
      settled: () => loop.paused || scenes[s].atRest(),
      dt: scenes[s].dt,
      update: (dt) => scenes[s].step(dt),
      render: () => {
        if (s === scene) for (const f of frameFns) f();
      },
      onPausedChange: () => {
        if (s === scene) for (const f of changeFns) f();
      },
      onBehind: (b) => {
        if (s === scene) for (const f of behindFns) f(b);
      },
    });
    return loop;
  };
  const loops: Record<PoolScene, Loop> = { worksheet: make('worksheet'), pool: make('pool') };
  for (const l of Object.values(loops)) {
    l.timeScale = options.timeScale;
    if (options.paused) l.pause('user');
  }
  let started = false;

  const runner: Runner = {
    get scene() {
      return scene;
    },
    get loop() {
      return loops[scene];
    },
    get paused() {
      return loops[scene].paused;
    },
    setScene(next) {
      if (next !== 'worksheet' && next !== 'pool')
        throw new RangeError(`unknown scene ${String(next)}`);
      if (next === scene) return;
      const was = loops[scene];
      const wasPaused = was.paused;
      was.stop();
      scene = next;
      const now = loops[scene];
      if (wasPaused) now.pause('user');
      else now.resume();
      for (const b of behindFns) b(false);
      if (started) now.start();
      for (const f of changeFns) f();
    },
    togglePause() {
      const l = loops[scene];
      if (l.paused) l.resume();
      else l.pause('user');
    },
    setTimeScale(s) {
      for (const l of Object.values(loops)) l.timeScale = s;
    },
    start(doc) {
      if (started) return;
      started = true;
      loops[scene].start();
      for (const l of Object.values(loops)) pauseWhenHidden(l, doc);
      wakeOnInput(doc, () => loops[scene]);
    },
    onFrame: (fn) => void frameFns.push(fn),
    onChange: (fn) => void changeFns.push(fn),
    onBehind: (fn) => void behindFns.push(fn),
  };
  return runner;
}
