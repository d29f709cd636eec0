/**
 * LazySoundBank: the page's bank before howler has arrived. Nothing is fetched until the trigger
 * fires; what the page set meanwhile reaches the real bank; a late effect plays only within
 * LATE_PLAY_MS (an injected clock); a failed fetch is 'off' with the reason. And the page's
 * trigger: the first gesture, or at once where the browser already lets audio run.
 */
import { describe, expect, it, vi } from 'vitest';
import { firstGestureOrAutoplay, LazySoundBank } from '../../src/audio/lazySoundBank';
import { SilentSoundBank } from '../../src/audio/silentSoundBank';
import type { SoundSettings } from '../../src/audio/soundBank';

const SETTINGS: SoundSettings = { muted: false, volume: 0.5, music: true };

/** A bank whose load the test resolves by hand, with a hand-driven clock. */
function harness(settings: SoundSettings = SETTINGS) {
  let start: (() => void) | null = null;
  let resolve: ((f: (s: SoundSettings) => SilentSoundBank) => void) | null = null;
  let reject: ((e: unknown) => void) | null = null;
  const given: SoundSettings[] = [];
  const inner: SilentSoundBank[] = [];
  const clock = { t: 0 };
  let loads = 0;
  let cancelled = false;
  const bank = new LazySoundBank(settings, {
    load: () => {
      loads++;
      return new Promise((res, rej) => {
        resolve = res;
        reject = rej;
      });
    },
    whenWanted: (s) => {
      start = s;
      return () => (cancelled = true);
    },
    now: () => clock.t,
  });
  const factory = (s: SoundSettings): SilentSoundBank => {
    given.push(s);
    const b = new SilentSoundBank(s, 'ready');
    inner.push(b);
    return b;
  };
  return {
    bank,
    clock,
    given,
    inner,
    loads: () => loads,
    cancelled: () => cancelled,
    fire: () => start?.(),
    arrive: async () => {
      resolve?.(factory);
      await Promise.resolve();
      await Promise.resolve();
    },
    fail: async (e: unknown) => {
      reject?.(e);
      await Promise.resolve();
      await Promise.resolve();
    },
  };
}

describe('LazySoundBank', () => {
  it("is 'locked' and fetches nothing until the trigger fires; plays meanwhile are dropped", async () => {
    const h = harness();
    expect(h.bank.status).toBe('locked');
    expect(h.bank.reason).toBe('sound starts after a click, tap or key press');
    h.bank.play('paddle');
    expect(h.loads()).toBe(0);
    h.fire();
    expect(h.bank.status).toBe('loading');
    expect(h.loads()).toBe(1);
    h.fire(); // a second gesture does not fetch again
    expect(h.loads()).toBe(1);
    await h.arrive();
    expect(h.bank.status).toBe('ready');
    expect(h.inner[0]?.plays).toEqual([]);
  });

  it('hands the settings changed before it loaded to the real bank', async () => {
    const h = harness();
    h.bank.setMuted(true);
    h.bank.setVolume(0.2);
    h.bank.setVolume(Number.NaN); // ignored
    h.bank.setMusic(false);
    expect([h.bank.muted, h.bank.volume, h.bank.musicOn]).toEqual([true, 0.2, false]);
    h.fire();
    await h.arrive();
    expect(h.given).toEqual([{ muted: true, volume: 0.2, music: false }]);
    h.bank.setMuted(false);
    expect(h.inner[0]?.muted).toBe(false);
  });

  it('plays an effect asked for while loading only if the bank arrives within 250 ms', async () => {
    const h = harness();
    h.fire();
    h.clock.t = 1000;
    h.bank.play('wall', { volume: 0.4 });
    h.clock.t = 1100;
    h.bank.play('paddle');
    h.clock.t = 1300; // wall was asked 300 ms ago, paddle 200 ms ago
    await h.arrive();
    expect(h.inner[0]?.plays).toEqual([{ name: 'paddle', options: undefined }]);
    h.bank.play('score');
    expect(h.inner[0]?.plays.map((p) => p.name)).toEqual(['paddle', 'score']);
  });

  it('drops effects asked for while muted', async () => {
    const h = harness({ ...SETTINGS, muted: true });
    h.fire();
    h.bank.play('wall');
    await h.arrive();
    expect(h.inner[0]?.plays).toEqual([]);
  });

  it("a fetch that fails is 'off' with the reason, and play never throws", async () => {
    const h = harness();
    h.fire();
    await h.fail(new Error('Failed to fetch dynamically imported module'));
    expect(h.bank.status).toBe('off');
    expect(h.bank.reason).toBe(
      'sound off: the sound code did not load (Failed to fetch dynamically imported module)',
    );
    expect(() => h.bank.play('paddle')).not.toThrow();
  });

  it("a real bank that throws while starting is 'off' with the reason", async () => {
    const bank = new LazySoundBank(SETTINGS, {
      load: () =>
        Promise.resolve(() => {
          throw new Error('no context');
        }),
      whenWanted: (start) => {
        start();
        return () => {};
      },
    });
    await vi.waitFor(() => expect(bank.status).toBe('off'));
    expect(bank.reason).toBe('sound off: could not start audio (no context)');
  });

  it("follows the real bank's status and reason", async () => {
    const h = harness();
    const seen: string[] = [];
    h.bank.onStatus((s) => seen.push(s));
    h.fire();
    await h.arrive();
    h.inner[0]?.dispose();
    expect(h.bank.status).toBe('off');
    expect(seen).toEqual(['loading', 'ready', 'off']);
  });

  it('disposed before the code arrives: no real bank is made, the trigger is cancelled', async () => {
    const h = harness();
    h.fire();
    h.bank.dispose();
    expect(h.cancelled()).toBe(true);
    await h.arrive();
    expect(h.inner).toEqual([]);
    expect(h.bank.status).toBe('off');
  });
});

/** A window with just what the trigger touches. */
function fakeScope(opts: {
  active?: boolean;
  context?: 'running' | 'suspended' | 'throws' | null;
}) {
  const listeners = new Map<string, Set<() => void>>();
  const contexts: { state: string; closed: boolean; fire: () => void }[] = [];
  class FakeContext {
    state = opts.context === 'running' ? 'running' : 'suspended';
    closed = false;
    private onChange: (() => void) | null = null;
    constructor() {
      if (opts.context === 'throws') throw new Error('no audio device');
      contexts.push(this as never);
    }
    addEventListener(_t: string, l: () => void): void {
      this.onChange = l;
    }
    close(): Promise<void> {
      this.closed = true;
      return Promise.resolve();
    }
    fire(): void {
      this.state = 'running';
      this.onChange?.();
    }
  }
  const scope = {
    document: {
      addEventListener: (t: string, l: () => void) => {
        if (!listeners.has(t)) listeners.set(t, new Set());
        listeners.get(t)!.add(l);
      },
      removeEventListener: (t: string, l: () => void) => listeners.get(t)?.delete(l),
    },
    navigator: { userActivation: { hasBeenActive: opts.active === true } },
    AudioContext: opts.context === null ? undefined : FakeContext,
  };
  const gesture = (type: string): void => {
    for (const l of [...(listeners.get(type) ?? [])]) l();
  };
  const listening = (): number => [...listeners.values()].reduce((n, s) => n + s.size, 0);
  return { scope: scope as unknown as Window & typeof globalThis, gesture, contexts, listening };
}

describe('firstGestureOrAutoplay', () => {
  it('waits for the first pointer press, key or tap, and starts once', async () => {
    const f = fakeScope({ context: 'suspended' });
    const start = vi.fn();
    firstGestureOrAutoplay(start, f.scope);
    await Promise.resolve();
    expect(start).not.toHaveBeenCalled();
    f.gesture('keydown');
    f.gesture('pointerdown');
    expect(start).toHaveBeenCalledTimes(1);
    expect(f.listening()).toBe(0);
    expect(f.contexts[0]?.closed).toBe(true); // the probe is released
  });

  it('starts at once where an AudioContext already runs (autoplay allowed)', async () => {
    const f = fakeScope({ context: 'running' });
    const start = vi.fn();
    firstGestureOrAutoplay(start, f.scope);
    await Promise.resolve();
    expect(start).toHaveBeenCalledTimes(1);
    f.gesture('keydown');
    expect(start).toHaveBeenCalledTimes(1);
  });

  it('starts when the probe context starts running later', () => {
    const f = fakeScope({ context: 'suspended' });
    const start = vi.fn();
    firstGestureOrAutoplay(start, f.scope);
    f.contexts[0]?.fire();
    expect(start).toHaveBeenCalledTimes(1);
  });

  it('starts at once after a gesture the page has already seen, without a probe', async () => {
    const f = fakeScope({ active: true, context: 'suspended' });
    const start = vi.fn();
    firstGestureOrAutoplay(start, f.scope);
    await Promise.resolve();
    expect(start).toHaveBeenCalledTimes(1);
    expect(f.contexts).toEqual([]);
  });

  it('with no AudioContext, or one that cannot be made, waits for a gesture', async () => {
    for (const context of [null, 'throws'] as const) {
      const f = fakeScope({ context });
      const start = vi.fn();
      firstGestureOrAutoplay(start, f.scope);
      await Promise.resolve();
      expect(start).not.toHaveBeenCalled();
      f.gesture('touchend');
      expect(start).toHaveBeenCalledTimes(1);
    }
  });

  it('cancelled before any gesture: never starts, stops listening', () => {
    const f = fakeScope({ context: 'suspended' });
    const start = vi.fn();
    const cancel = firstGestureOrAutoplay(start, f.scope);
    cancel();
    f.gesture('pointerdown');
    f.contexts[0]?.fire();
    expect(start).not.toHaveBeenCalled();
    expect(f.listening()).toBe(0);
  });
});
