import { describe, expect, it } from 'vitest';
import { hookForLoop, installRicochet } from '../../src/app/automation';
import { createLoop } from '../../src/app/loop';

function makeLoop() {
  let t = 0;
  return createLoop({
    dt: 0.01,
    update: () => {},
    render: () => {},
    clock: { now: () => t++ },
    scheduler: { request: () => 0, cancel: () => {} },
  });
}

describe('hookForLoop', () => {
  it('keeps paused and ticks live and steps the loop', () => {
    const loop = makeLoop();
    const hook = hookForLoop(loop, {
      scene: 'test',
      state: () => ({ ok: true }),
      worldToScreen: (p) => ({ x: p.x * 2, y: p.y * 2 }),
      screenToWorld: (p) => ({ x: p.x / 2, y: p.y / 2 }),
      settingsKey: 'ricochet:test:settings',
    });
    expect(hook.paused).toBe(false);
    hook.pause();
    expect(hook.paused).toBe(true);
    hook.step(3);
    expect(hook.ticks).toBe(3);
    hook.resume();
    expect(loop.paused).toBe(false);
    expect(hook.dt).toBe(0.01);
    expect(hook.state()).toEqual({ ok: true });
    expect(hook.worldToScreen({ x: 1, y: 2 })).toEqual({ x: 2, y: 4 });
    expect(hook.settingsKey).toBe('ricochet:test:settings');
  });

  it('installRicochet exposes the hook on the target', () => {
    const target = {} as Window;
    const hook = hookForLoop(makeLoop(), {
      scene: 's',
      state: () => null,
      worldToScreen: (p) => p,
      screenToWorld: (p) => p,
    });
    installRicochet(hook, target);
    expect(target.ricochet).toBe(hook);
    expect(target.ricochet?.paused).toBe(false);
  });
});
