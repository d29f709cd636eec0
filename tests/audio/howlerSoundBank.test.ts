import { describe, expect, it, vi } from 'vitest';
import { HowlerSoundBank } from '../../src/audio/howlerSoundBank';
import { SOUND_NAMES, type SoundSettings } from '../../src/audio/soundBank';
import { FakeContext, fakeDeps } from './fakeHowler';

const ON: SoundSettings = { muted: false, volume: 0.5, music: true };
const running = (): FakeContext => new FakeContext('running');

describe('HowlerSoundBank loading', () => {
  it('loads one WAV per sound plus the music loop, from the base URL', () => {
    const deps = fakeDeps(running());
    new HowlerSoundBank(ON, deps, { baseUrl: './audio/' });
    expect(deps.howls.map((h) => h.spec.src[0])).toEqual([
      ...SOUND_NAMES.map((n) => `./audio/${n}.wav`),
      './audio/music.wav',
    ]);
    expect(deps.howls.every((h) => h.spec.format[0] === 'wav' && h.spec.preload)).toBe(true);
    expect(deps.howl('music.wav').spec.loop).toBe(true);
    expect(deps.howl('paddle.wav').spec.loop).toBe(false);
  });

  it('uses a relative default folder ending in audio/ (works under any sub-path)', () => {
    const deps = fakeDeps(running());
    new HowlerSoundBank(ON, deps);
    const src = deps.howl('paddle.wav').spec.src[0] ?? '';
    expect(src).toMatch(/audio\/paddle\.wav$/);
    expect(src).not.toMatch(/^[a-z]+:\/\//);
  });

  it("is 'loading' until every file has loaded, then 'ready', and starts the music", () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    const seen: string[] = [];
    bank.onStatus((s) => seen.push(s));
    expect(bank.status).toBe('loading');
    deps.howls.slice(0, -1).forEach((h) => h.finishLoading());
    expect(bank.status).toBe('loading');
    expect(deps.howl('music.wav').calls).toEqual([]);
    deps.howl('music.wav').finishLoading();
    expect(bank.status).toBe('ready');
    expect(bank.reason).toBeUndefined();
    expect(seen).toEqual(['ready']);
    // Music at its gain (0.45) times the bank volume (0.5).
    expect(deps.howl('music.wav').calls).toEqual(['play', 'volume:0.225@1']);
  });
});

describe('HowlerSoundBank play', () => {
  function readyBank(settings: SoundSettings = ON) {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(settings, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    return { bank, deps };
  }

  it('plays the named effect with volume × bank volume, rate and pan', () => {
    const { bank, deps } = readyBank();
    bank.play('paddle', { volume: 0.8, rate: 1.2, pan: -0.5 });
    expect(deps.howl('paddle.wav').calls).toEqual([
      'play',
      'volume:0.4@1',
      'rate:1.2@1',
      'stereo:-0.5@1',
    ]);
  });

  it('clamps options and replaces NaN with defaults', () => {
    const { bank, deps } = readyBank();
    bank.play('wall', { volume: Number.NaN, rate: 9, pan: Number.NaN });
    expect(deps.howl('wall.wav').calls).toEqual(['play', 'volume:0.5@1', 'rate:2@1']);
    bank.play('wall', { volume: -3, rate: 0.1, pan: 4 });
    expect(deps.howl('wall.wav').calls.slice(3)).toEqual([
      'play',
      'volume:0@2',
      'rate:0.5@2',
      'stereo:1@2',
    ]);
  });

  it('plays nothing while muted; muting pauses the music and unmuting resumes it', () => {
    const { bank, deps } = readyBank();
    bank.setMuted(true);
    bank.play('score');
    expect(deps.howl('score.wav').calls).toEqual([]);
    expect(deps.howl('music.wav').calls).toContain('pause');
    bank.setMuted(false);
    expect(deps.howl('music.wav').calls.at(-2)).toBe('play:1');
  });

  it('switches the music loop off and on', () => {
    const { bank, deps } = readyBank({ muted: false, volume: 1, music: false });
    expect(deps.howl('music.wav').calls).toEqual([]);
    bank.setMusic(true);
    expect(bank.musicOn).toBe(true);
    expect(deps.howl('music.wav').playing()).toBe(true);
    bank.setMusic(false);
    expect(deps.howl('music.wav').playing()).toBe(false);
  });

  it('validates the volume and applies it to the playing music', () => {
    const { bank, deps } = readyBank();
    bank.setVolume(Number.NaN);
    expect(bank.volume).toBe(0.5);
    bank.setVolume(2);
    expect(bank.volume).toBe(1);
    expect(deps.howl('music.wav').calls.at(-1)).toBe('volume:0.45@1');
  });

  it('skips an effect whose file has not loaded yet', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.howl('wall.wav').finishLoading();
    bank.play('paddle');
    bank.play('wall');
    expect(deps.howl('paddle.wav').calls).toEqual([]);
    expect(deps.howl('wall.wav').calls[0]).toBe('play');
  });

  it("turns 'off' instead of throwing when howler throws during play", () => {
    const { bank, deps } = readyBank();
    deps.howl('paddle.wav').throwOnPlay = new Error('InvalidStateError');
    expect(() => bank.play('paddle')).not.toThrow();
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: paddle.wav failed to play (InvalidStateError)');
    expect(() => bank.play('wall')).not.toThrow();
    expect(deps.howl('wall.wav').calls).toEqual([]);
  });
});

describe('HowlerSoundBank failures', () => {
  it("a file that fails to load turns the bank 'off' with a reason naming it; play never throws", () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    const listener = vi.fn();
    bank.onStatus(listener);
    deps.howls.filter((h) => h.file !== 'paddle.wav').forEach((h) => h.finishLoading());
    deps.howl('paddle.wav').failLoading(4);
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe(
      'sound off: paddle.wav failed to load (file missing or format not supported)',
    );
    expect(listener).toHaveBeenLastCalledWith('off', bank.reason);
    expect(() => bank.play('paddle')).not.toThrow();
    expect(() => bank.play('wall')).not.toThrow();
    expect(deps.howl('wall.wav').calls.filter((c) => c === 'play')).toEqual([]);
    expect(deps.howl('music.wav').playing()).toBe(false);
  });

  it('keeps the first failure as the reason', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.howl('music.wav').failLoading('Decoding audio data failed.');
    deps.howl('win.wav').failLoading(2);
    expect(bank.reason).toBe('sound off: music.wav failed to load (Decoding audio data failed)');
  });

  it("turns 'off' when creating the Howls throws (never reaches the game)", () => {
    const deps = fakeDeps(running());
    deps.createHowl = () => {
      throw new Error('no codecs');
    };
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: could not start (no codecs)');
    expect(() => bank.play('paddle')).not.toThrow();
  });

  it('a play error with Web Audio after unlock turns sound off', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    deps.howl('cue.wav').spec.onplayerror(1, 'Playback was unable to start.');
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: cue.wav failed to play (Playback was unable to start)');
  });

  it('a listener that throws does not break the bank or other listeners', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    const good = vi.fn();
    bank.onStatus(() => {
      throw new Error('page bug');
    });
    bank.onStatus(good);
    expect(() => deps.loadAll()).not.toThrow();
    expect(good).toHaveBeenCalledWith('ready', undefined);
    expect(error).toHaveBeenCalled();
    error.mockRestore();
  });
});

describe('HowlerSoundBank audio unlock', () => {
  it("is 'locked' with a reason while the AudioContext is suspended, and plays nothing", () => {
    const ctx = new FakeContext('suspended');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    expect(bank.status).toBe('locked');
    expect(bank.reason).toBe('sound starts after a click, tap or key press');
    bank.play('paddle');
    expect(deps.howl('paddle.wav').calls).toEqual([]);
    expect(deps.howl('music.wav').calls).toEqual([]);
  });

  it("becomes 'ready' and starts the music when the context starts running", () => {
    const ctx = new FakeContext('suspended');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    deps.gesture(); // with Web Audio a gesture alone is not enough: howler must resume the context
    expect(bank.status).toBe('locked');
    ctx.setState('running');
    expect(bank.status).toBe('ready');
    expect(deps.howl('music.wav').playing()).toBe(true);
  });

  it("stays 'ready' when howler auto-suspends an idle context later", () => {
    const ctx = new FakeContext('running');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    ctx.setState('suspended');
    expect(bank.status).toBe('ready');
  });

  it("howler's unlock event also unlocks", () => {
    const deps = fakeDeps(new FakeContext('suspended'));
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    deps.howl('paddle.wav').spec.onunlock();
    expect(bank.status).toBe('ready');
  });

  it("HTML5 Audio: a play blocked before any gesture means 'locked'; a gesture unlocks", () => {
    const deps = fakeDeps(null);
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    expect(bank.status).toBe('ready');
    deps.howl('music.wav').spec.onplayerror(1, 'NotAllowedError');
    expect(bank.status).toBe('locked');
    deps.gesture();
    expect(bank.status).toBe('ready');
    // After a gesture, a blocked play is a real failure.
    deps.howl('paddle.wav').spec.onplayerror(2, 'NotAllowedError');
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: paddle.wav failed to play (NotAllowedError)');
  });

  it('dispose unloads everything, removes its listeners and reports off', () => {
    const ctx = new FakeContext('running');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/' });
    deps.loadAll();
    const listener = vi.fn();
    bank.onStatus(listener);
    expect(ctx.listenerCount).toBe(1);
    bank.dispose();
    expect(ctx.listenerCount).toBe(0);
    expect(deps.howls.every((h) => h.calls.includes('unload'))).toBe(true);
    expect(listener).toHaveBeenCalledWith('off', 'sound off: stopped');
    expect(() => bank.play('paddle')).not.toThrow();
    expect(deps.howl('paddle.wav').calls).toEqual(['unload']);
  });
});
