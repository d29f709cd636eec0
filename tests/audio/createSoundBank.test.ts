import { afterEach, describe, expect, it, vi } from 'vitest';
import type { HowlSpec } from '../../src/audio/howlerSoundBank';

// A stand-in for howler: every Howl fails to load its file, as a missing WAV would.
const howler = vi.hoisted(() => ({
  created: [] as HowlSpec[],
  failLoads: true,
  Howler: {
    noAudio: false,
    usingWebAudio: true,
    ctx: { state: 'running', addEventListener: () => {}, removeEventListener: () => {} },
  },
}));
vi.mock('howler', () => ({
  Howler: howler.Howler,
  Howl: class {
    constructor(spec: HowlSpec) {
      howler.created.push(spec);
      if (howler.failLoads) spec.onloaderror(0, 4);
    }
    state(): string {
      return 'unloaded';
    }
  },
}));

// A fresh module graph, so the audio modules below bind the stand-in even in a worker that has
// already imported the real howler for another file.
vi.resetModules();
const { createSoundBank, audioUnavailableReason } = await import('../../src/audio/createSoundBank');
const { createHowlerBank } = await import('../../src/audio/howlerBank');
const { SilentSoundBank } = await import('../../src/audio/silentSoundBank');
const { HowlerSoundBank } = await import('../../src/audio/howlerSoundBank');
const { LazySoundBank } = await import('../../src/audio/lazySoundBank');

function stubBrowser(withAudio: boolean): void {
  vi.stubGlobal('window', {});
  vi.stubGlobal('document', { addEventListener: () => {}, removeEventListener: () => {} });
  vi.stubGlobal('AudioContext', withAudio ? class {} : undefined);
  vi.stubGlobal('Audio', withAudio ? class {} : undefined);
}

afterEach(() => {
  vi.unstubAllGlobals();
  howler.created.length = 0;
  howler.Howler.noAudio = false;
});

/** A page's trigger under the test's control: `fire()` is the first gesture. */
function manualStart(): { whenWanted: (start: () => void) => () => void; fire: () => void } {
  let started: (() => void) | null = null;
  return {
    whenWanted: (start) => {
      started = start;
      return () => (started = null);
    },
    fire: () => started?.(),
  };
}

describe('createSoundBank', () => {
  it('falls back to a silent bank that says why when there is no browser (node)', () => {
    const bank = createSoundBank({ muted: true, volume: 0.3, music: false });
    expect(bank).toBeInstanceOf(SilentSoundBank);
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: no browser audio here');
    expect(bank.muted).toBe(true);
    expect(bank.volume).toBe(0.3);
    expect(bank.musicOn).toBe(false);
    expect(() => bank.play('paddle')).not.toThrow();
  });

  it('falls back when the browser has neither Web Audio nor HTML5 audio', () => {
    stubBrowser(false);
    expect(audioUnavailableReason()).toBe(
      'sound off: this browser has no Web Audio or HTML5 audio',
    );
    const bank = createSoundBank();
    expect(bank).toBeInstanceOf(SilentSoundBank);
    expect(bank.reason).toBe('sound off: this browser has no Web Audio or HTML5 audio');
    expect(howler.created).toEqual([]);
  });

  it('in a browser, waits for the first gesture before it fetches howler', async () => {
    stubBrowser(true);
    const trigger = manualStart();
    let loads = 0;
    const bank = createSoundBank(
      { muted: false, volume: 0.5, music: false },
      { baseUrl: 'audio/', sounds: ['paddle'] },
      {
        load: () => {
          loads++;
          return import('../../src/audio/howlerBank').then(
            (m) => (s) => m.createHowlerBank(s, { baseUrl: 'audio/', sounds: ['paddle'] }),
          );
        },
        whenWanted: trigger.whenWanted,
      },
    );
    expect(bank).toBeInstanceOf(LazySoundBank);
    expect(bank.status).toBe('locked');
    expect(loads).toBe(0);
    expect(howler.created).toEqual([]);
    trigger.fire();
    expect(bank.status).toBe('loading');
    await vi.waitFor(() => expect(bank.status).toBe('off'));
    expect(loads).toBe(1);
    expect(howler.created[0]?.src).toEqual(['audio/paddle.mp3']);
    expect(bank.reason).toBe(
      'sound off: paddle.mp3 failed to load (file missing or format not supported)',
    );
  });

  it('repairs corrupt settings instead of passing them on', () => {
    stubBrowser(true);
    const bank = createSoundBank(
      {
        muted: 'yes' as unknown as boolean,
        volume: Number.NaN,
        music: undefined as unknown as boolean,
      },
      {},
      { load: () => new Promise(() => {}), whenWanted: () => () => {} },
    );
    expect(bank.muted).toBe(false);
    expect(bank.volume).toBe(0.8);
    expect(bank.musicOn).toBe(true);
  });
});

describe('createHowlerBank', () => {
  it('falls back when howler found no audio', () => {
    stubBrowser(true);
    howler.Howler.noAudio = true;
    const bank = createHowlerBank({ muted: false, volume: 0.5, music: true });
    expect(bank).toBeInstanceOf(SilentSoundBank);
    expect(bank.reason).toBe('sound off: this browser has no audio support');
  });

  it("builds a howler bank; a file that fails to load gives 'off' with a reason", () => {
    stubBrowser(true);
    const bank = createHowlerBank(
      { muted: false, volume: 0.5, music: true },
      { baseUrl: 'audio/', sounds: ['paddle', 'wall'] },
    );
    expect(bank).toBeInstanceOf(HowlerSoundBank);
    expect(howler.created[0]?.src).toEqual(['audio/paddle.mp3']);
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe(
      'sound off: paddle.mp3 failed to load (file missing or format not supported)',
    );
    expect(() => bank.play('paddle', { volume: 1 })).not.toThrow();
    bank.dispose();
  });
});
