import { describe, expect, it } from 'vitest';
import { hookForLoop, installRicochet } from '../../src/app/automation';
import { createLoop } from '../../src/app/loop';

/** A loop whose updates are counted, so the hook's stepping is checked against what ran. */
function countingLoop(dt = 0.01) {
  const runs = { updates: 0, renders: 0 };
  const loop = createLoop({
    dt,
    update: () => runs.updates++,
    render: () => runs.renders++,
    clock: { now: () => 0 },
    scheduler: { request: () => 0, cancel: () => {} },
  });
  return { loop, runs };
}

const parts = {
  scene: 'test',
  state: () => null,
  worldToScreen: (p: { x: number; y: number }) => p,
  screenToWorld: (p: { x: number; y: number }) => p,
};

describe('hookForLoop', () => {
  it('pauses, resumes and steps the loop itself, and reads its state live', () => {
    const { loop, runs } = countingLoop(0.01);
    const hook = hookForLoop(loop, parts);
    expect(hook.dt).toBe(0.01);
    // A pause made on the loop (the pause button, a hidden tab) shows through the hook.
    loop.pause('hidden');
    expect(hook.paused).toBe(true);
    hook.resume();
    expect(loop.paused).toBe(false);
    hook.pause();
    expect(loop.pauseReason).toBe('user');
    hook.step(3);
    expect(runs.updates).toBe(3); // three fixed updates really ran
    expect(hook.ticks).toBe(3);
    loop.step(2); // steps taken elsewhere are counted too
    expect(hook.ticks).toBe(5);
    expect(hook.frames).toBe(0);
    loop.frame(); // a frame while paused: counted, nothing stepped
    loop.frame();
    expect(hook.frames).toBe(2);
    expect(hook.ticks).toBe(5);
  });

  it('follows whichever loop is active when given a function (pool.html has one per scene)', () => {
    const a = countingLoop(0.01);
    const b = countingLoop(1 / 120);
    let active = a.loop;
    let name = 'worksheet';
    const hook = hookForLoop(() => active, { ...parts, scene: () => name });
    hook.step(2);
    active = b.loop;
    name = 'pool';
    expect(hook.scene).toBe('pool');
    expect(hook.dt).toBe(1 / 120);
    expect(hook.ticks).toBe(0);
    hook.step(4);
    expect(a.runs.updates).toBe(2);
    expect(b.runs.updates).toBe(4);
    expect(a.loop.paused && b.loop.paused).toBe(true);
  });

  it('calls state() afresh each time (a snapshot, never a copy made at install)', () => {
    const { loop } = countingLoop();
    let n = 0;
    const hook = hookForLoop(loop, { ...parts, state: () => ({ n: ++n }) });
    expect(hook.state()).toEqual({ n: 1 });
    expect(hook.state()).toEqual({ n: 2 });
  });

  it('installRicochet exposes the hook read-only on the target', () => {
    const target = {} as Window;
    const hook = hookForLoop(countingLoop().loop, parts);
    installRicochet(hook, target);
    expect(target.ricochet).toBe(hook);
    expect(() => {
      (target as { ricochet?: unknown }).ricochet = {};
    }).toThrow(TypeError);
    expect(target.ricochet).toBe(hook);
  });
});
