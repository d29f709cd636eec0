import { describe, expect, it, vi } from 'vitest';
import {
  DEFAULT_LOAD_TIMEOUT_MS,
  HowlerSoundBank,
  LATE_PLAY_MS,
} from '../../src/audio/howlerSoundBank';
import { PONG_SOUNDS, SOUND_NAMES, type SoundSettings } from '../../src/audio/soundBank';
import { FakeContext, fakeDeps } from './fakeHowler';

const ON: SoundSettings = { muted: false, volume: 0.5, music: true };
const running = (): FakeContext => new FakeContext('running');

const ALL = { baseUrl: 'audio/', sounds: SOUND_NAMES } as const;

describe('HowlerSoundBank loading', () => {
  it("loads the page's effects as MP3s from the base URL, and the music once it can play", () => {
    const deps = fakeDeps(running());
    new HowlerSoundBank(ON, deps, { baseUrl: './audio/', sounds: PONG_SOUNDS });
    expect(deps.howls.map((h) => h.spec.src[0])).toEqual([
      ...PONG_SOUNDS.map((n) => `./audio/${n}.mp3`),
      './audio/music.mp3',
    ]);
    expect(deps.howls.every((h) => h.spec.format[0] === 'mp3' && h.spec.preload)).toBe(true);
    expect(deps.howl('music.mp3').spec.loop).toBe(true);
    expect(deps.howl('paddle.mp3').spec.loop).toBe(false);
    // The loop skips the MP3's lead-in: 1105 samples at 22050 Hz, then 302400 samples.
    const [start, length] = deps.howl('music.mp3').spec.sprite?.loop ?? [];
    expect(start).toBeCloseTo((1105 / 22050) * 1000, 9);
    expect(length).toBeCloseTo((302400 / 22050) * 1000, 9);
  });

  it('downloads no effect a page did not list until it is played (pool sounds never on Pong)', () => {
    const deps = fakeDeps(running());
    new HowlerSoundBank({ ...ON, music: false }, deps, { baseUrl: 'audio/', sounds: ['cue'] });
    expect(deps.howls.map((h) => h.file)).toEqual(['cue.mp3']);
  });

  it('loads no music while it is off or muted, nor before audio is unlocked', () => {
    const off = fakeDeps(running());
    const bankOff = new HowlerSoundBank({ ...ON, music: false }, off, ALL);
    expect(off.has('music.mp3')).toBe(false);
    bankOff.setMusic(true);
    expect(off.has('music.mp3')).toBe(true);

    const muted = fakeDeps(running());
    const bankMuted = new HowlerSoundBank({ ...ON, muted: true }, muted, ALL);
    expect(muted.has('music.mp3')).toBe(false);
    bankMuted.setMuted(false);
    expect(muted.has('music.mp3')).toBe(true);

    const ctx = new FakeContext('suspended');
    const locked = fakeDeps(ctx);
    new HowlerSoundBank(ON, locked, ALL);
    expect(locked.has('music.mp3')).toBe(false);
    ctx.setState('running');
    expect(locked.has('music.mp3')).toBe(true);
  });

  it('uses a relative default folder ending in audio/ (works under any sub-path)', () => {
    const deps = fakeDeps(running());
    new HowlerSoundBank(ON, deps, { sounds: ['paddle'] });
    const src = deps.howl('paddle.mp3').spec.src[0] ?? '';
    expect(src).toMatch(/audio\/paddle\.mp3$/);
    expect(src).not.toMatch(/^[a-z]+:\/\//);
  });

  it("is 'loading' until every file it asked for has loaded, then 'ready', and starts the music", () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
    const seen: string[] = [];
    bank.onStatus((s) => seen.push(s));
    expect(bank.status).toBe('loading');
    deps.howls.filter((h) => h.file !== 'music.mp3').forEach((h) => h.finishLoading());
    expect(bank.status).toBe('loading');
    expect(deps.howl('music.mp3').calls).toEqual([]);
    deps.howl('music.mp3').finishLoading();
    expect(bank.status).toBe('ready');
    expect(bank.reason).toBeUndefined();
    expect(seen).toEqual(['ready']);
    // The loop sprite, at the music's gain (0.45) times the bank volume (0.5).
    expect(deps.howl('music.mp3').calls).toEqual(['play:loop', 'volume:0.225@1']);
  });
});

describe('HowlerSoundBank effects loaded on first use', () => {
  it('loads an unlisted effect when first played and plays it if it arrives within 250 ms', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank({ ...ON, music: false }, deps, { baseUrl: 'audio/' });
    expect(deps.howls).toEqual([]);
    expect(bank.status).toBe('ready');
    bank.play('paddle', { volume: 1, pan: 0.5 });
    expect(deps.howls.map((h) => h.file)).toEqual(['paddle.mp3']);
    expect(bank.status).toBe('loading');
    deps.advance(LATE_PLAY_MS);
    deps.howl('paddle.mp3').finishLoading();
    expect(deps.howl('paddle.mp3').calls).toEqual(['play', 'volume:0.5@1', 'stereo:0.5@1']);
    expect(bank.status).toBe('ready');
  });

  it('drops the first play when the file arrives too late (a late knock would mislead)', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank({ ...ON, music: false }, deps, { baseUrl: 'audio/' });
    bank.play('wall');
    deps.advance(LATE_PLAY_MS + 1);
    deps.howl('wall.mp3').finishLoading();
    expect(deps.howl('wall.mp3').calls).toEqual([]);
    bank.play('wall');
    expect(deps.howl('wall.mp3').calls[0]).toBe('play');
    expect(deps.howls).toHaveLength(1); // the same Howl, not a second download
  });
});

describe('HowlerSoundBank files that never come or hold nothing', () => {
  it("a request that never answers turns sound 'off' after 8 s, naming the file", () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank({ ...ON, music: false }, deps, ALL);
    SOUND_NAMES.filter((n) => n !== 'score').forEach((n) => deps.howl(`${n}.mp3`).finishLoading());
    deps.advance(DEFAULT_LOAD_TIMEOUT_MS - 1);
    expect(bank.status).toBe('loading');
    deps.advance(1);
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: score.mp3 did not arrive within 8 s');
    // The game goes on: play is silent and never throws; a late arrival does not revive it.
    expect(() => bank.play('paddle')).not.toThrow();
    deps.howl('score.mp3').finishLoading();
    expect(bank.status).toBe('off');
    expect(deps.howl('paddle.mp3').calls).toEqual([]);
  });

  it('the wait is bounded for music too, and a custom timeout is honoured', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, { baseUrl: 'audio/', loadTimeoutMs: 3000 });
    expect(deps.has('music.mp3')).toBe(true);
    deps.advance(2999);
    expect(bank.status).toBe('loading');
    deps.advance(1);
    expect(bank.reason).toBe('sound off: music.mp3 did not arrive within 3 s');
  });

  it('files that load in time leave no timer running', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    expect(deps.pendingTimers).toBe(0);
    deps.advance(60_000);
    expect(bank.status).toBe('ready');
  });

  it("a file that is only a header (decodes to 0 s of audio) is 'off', not 'ready'", () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank({ ...ON, music: false }, deps, ALL);
    deps.howl('pocket.mp3').seconds = 0;
    deps.loadAll();
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: pocket.mp3 holds no audio (an empty or cut-off file)');
  });

  it('a non-finite or NaN duration is also no audio', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank({ ...ON, music: false }, deps, { ...ALL, sounds: ['cue'] });
    deps.howl('cue.mp3').seconds = Number.NaN;
    deps.loadAll();
    expect(bank.reason).toBe('sound off: cue.mp3 holds no audio (an empty or cut-off file)');
  });
});

describe('HowlerSoundBank play', () => {
  function readyBank(settings: SoundSettings = ON) {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(settings, deps, ALL);
    deps.loadAll();
    return { bank, deps };
  }

  it('plays the named effect with volume × bank volume, rate and pan', () => {
    const { bank, deps } = readyBank();
    bank.play('paddle', { volume: 0.8, rate: 1.2, pan: -0.5 });
    expect(deps.howl('paddle.mp3').calls).toEqual([
      'play',
      'volume:0.4@1',
      'rate:1.2@1',
      'stereo:-0.5@1',
    ]);
  });

  it('clamps options and replaces NaN with defaults', () => {
    const { bank, deps } = readyBank();
    bank.play('wall', { volume: Number.NaN, rate: 9, pan: Number.NaN });
    expect(deps.howl('wall.mp3').calls).toEqual(['play', 'volume:0.5@1', 'rate:2@1']);
    bank.play('wall', { volume: -3, rate: 0.1, pan: 4 });
    expect(deps.howl('wall.mp3').calls.slice(3)).toEqual([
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
    expect(deps.howl('score.mp3').calls).toEqual([]);
    expect(deps.howl('music.mp3').calls).toContain('pause');
    bank.setMuted(false);
    expect(deps.howl('music.mp3').calls.at(-2)).toBe('play:1');
  });

  it('switches the music loop off and on', () => {
    const { bank, deps } = readyBank({ muted: false, volume: 1, music: false });
    expect(deps.has('music.mp3')).toBe(false);
    bank.setMusic(true);
    expect(bank.musicOn).toBe(true);
    deps.loadAll();
    expect(deps.howl('music.mp3').playing()).toBe(true);
    bank.setMusic(false);
    expect(deps.howl('music.mp3').playing()).toBe(false);
  });

  it('validates the volume and applies it to the playing music', () => {
    const { bank, deps } = readyBank();
    bank.setVolume(Number.NaN);
    expect(bank.volume).toBe(0.5);
    bank.setVolume(2);
    expect(bank.volume).toBe(1);
    expect(deps.howl('music.mp3').calls.at(-1)).toBe('volume:0.45@1');
  });

  it('skips an effect whose file has not loaded yet', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.howl('wall.mp3').finishLoading();
    bank.play('paddle');
    bank.play('wall');
    expect(deps.howl('paddle.mp3').calls).toEqual([]);
    expect(deps.howl('wall.mp3').calls[0]).toBe('play');
  });

  it("turns 'off' instead of throwing when howler throws during play", () => {
    const { bank, deps } = readyBank();
    deps.howl('paddle.mp3').throwOnPlay = new Error('InvalidStateError');
    expect(() => bank.play('paddle')).not.toThrow();
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: paddle.mp3 failed to play (InvalidStateError)');
    expect(() => bank.play('wall')).not.toThrow();
    expect(deps.howl('wall.mp3').calls).toEqual([]);
  });
});

describe('HowlerSoundBank failures', () => {
  it("a file that fails to load turns the bank 'off' with a reason naming it; play never throws", () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
    const listener = vi.fn();
    bank.onStatus(listener);
    deps.howls.filter((h) => h.file !== 'paddle.mp3').forEach((h) => h.finishLoading());
    deps.howl('paddle.mp3').failLoading(4);
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe(
      'sound off: paddle.mp3 failed to load (file missing or format not supported)',
    );
    expect(listener).toHaveBeenLastCalledWith('off', bank.reason);
    expect(() => bank.play('paddle')).not.toThrow();
    expect(() => bank.play('wall')).not.toThrow();
    expect(deps.howl('wall.mp3').calls.filter((c) => c === 'play')).toEqual([]);
    expect(deps.howl('music.mp3').playing()).toBe(false);
  });

  it('keeps the first failure as the reason', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.howl('music.mp3').failLoading('Decoding audio data failed.');
    deps.howl('win.mp3').failLoading(2);
    expect(bank.reason).toBe('sound off: music.mp3 failed to load (Decoding audio data failed)');
  });

  it("turns 'off' when creating the Howls throws (never reaches the game)", () => {
    const deps = fakeDeps(running());
    deps.createHowl = () => {
      throw new Error('no codecs');
    };
    const bank = new HowlerSoundBank(ON, deps, ALL);
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: could not start (no codecs)');
    expect(() => bank.play('paddle')).not.toThrow();
  });

  it('a play error with Web Audio after unlock turns sound off', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    deps.howl('cue.mp3').spec.onplayerror(1, 'Playback was unable to start.');
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: cue.mp3 failed to play (Playback was unable to start)');
  });

  it('a listener that throws does not break the bank or other listeners', () => {
    const deps = fakeDeps(running());
    const bank = new HowlerSoundBank(ON, deps, ALL);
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
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    expect(bank.status).toBe('locked');
    expect(bank.reason).toBe('sound starts after a click, tap or key press');
    bank.play('paddle');
    expect(deps.howl('paddle.mp3').calls).toEqual([]);
    expect(deps.has('music.mp3')).toBe(false);
  });

  it("becomes 'ready' and starts the music when the context starts running", () => {
    const ctx = new FakeContext('suspended');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    deps.gesture(); // with Web Audio a gesture alone is not enough: howler must resume the context
    expect(bank.status).toBe('locked');
    ctx.setState('running');
    expect(bank.status).toBe('loading'); // the music is fetched only now
    deps.loadAll();
    expect(bank.status).toBe('ready');
    expect(deps.howl('music.mp3').playing()).toBe(true);
  });

  it("stays 'ready' when howler auto-suspends an idle context later", () => {
    const ctx = new FakeContext('running');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    ctx.setState('suspended');
    expect(bank.status).toBe('ready');
  });

  it("howler's unlock event also unlocks", () => {
    const deps = fakeDeps(new FakeContext('suspended'));
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    deps.howl('paddle.mp3').spec.onunlock();
    deps.loadAll();
    expect(bank.status).toBe('ready');
  });

  it("HTML5 Audio: a play blocked before any gesture means 'locked'; a gesture unlocks", () => {
    const deps = fakeDeps(null);
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    expect(bank.status).toBe('ready');
    deps.howl('music.mp3').spec.onplayerror(1, 'NotAllowedError');
    expect(bank.status).toBe('locked');
    deps.gesture();
    expect(bank.status).toBe('ready');
    // After a gesture, a blocked play is a real failure.
    deps.howl('paddle.mp3').spec.onplayerror(2, 'NotAllowedError');
    expect(bank.status).toBe('off');
    expect(bank.reason).toBe('sound off: paddle.mp3 failed to play (NotAllowedError)');
  });

  it('dispose unloads everything, removes its listeners and reports off', () => {
    const ctx = new FakeContext('running');
    const deps = fakeDeps(ctx);
    const bank = new HowlerSoundBank(ON, deps, ALL);
    deps.loadAll();
    const listener = vi.fn();
    bank.onStatus(listener);
    expect(ctx.listenerCount).toBe(1);
    bank.dispose();
    expect(ctx.listenerCount).toBe(0);
    expect(deps.howls.every((h) => h.calls.includes('unload'))).toBe(true);
    expect(listener).toHaveBeenCalledWith('off', 'sound off: stopped');
    expect(() => bank.play('paddle')).not.toThrow();
    expect(deps.howl('paddle.mp3').calls).toEqual(['unload']);
  });
});
