import {
  describeError,
  type AudioContextLike,
  type HowlerBankOptions,
  type HowlerDeps,
  type HowlHandle,
  type HowlSpec,
} from './howlerTypes';
import {
  clampFinite,
  DEFAULT_SOUND_SETTINGS,
  MUSIC_LOOP_MS,
  MUSIC_NAME,
  SOUND_FORMAT,
  type PlayOptions,
  type SoundBank,
  type SoundName,
  type SoundSettings,
  type SoundStatus,
} from './soundBank';
import { StatusEmitter } from './statusEmitter';

export type { AudioContextLike, HowlerBankOptions, HowlerDeps, HowlHandle, HowlSpec };

/** The music sits under the effects so hits stay clear. */
const MUSIC_GAIN = 0.45;
const LOCKED_REASON = 'sound starts after a click, tap or key press';
/** A file that has not arrived after this long turns sound off with a notice. */
export const DEFAULT_LOAD_TIMEOUT_MS = 8000;
/** An effect loaded on first use still plays if it arrives this soon after it was asked for. */
export const LATE_PLAY_MS = 250;
const MUSIC_SPRITE = 'loop';

/** The default folder: `<base>/audio/`, relative to the page so any sub-path works. */
function defaultBaseUrl(): string {
  const base = import.meta.env?.BASE_URL ?? './';
  return `${base.endsWith('/') ? base : `${base}/`}audio/`;
}

/** One file: its Howl, its name for messages, and the cancel for its load timeout. */
type Track = { howl: HowlHandle; file: string; cancelTimeout: () => void };

/**
 * A `SoundBank` on howler.js: one Howl per MP3 in `public/audio/`.
 *
 * What loads when (a class network is slow): the effects in `options.sounds` at once; any other
 * effect the first time it is played; the music only once it should play (switched on, not
 * muted, audio unlocked by a gesture). So nothing is downloaded that the page does not use.
 *
 * Status: 'off' once anything fails — a file that errors, one that does not arrive within
 * `loadTimeoutMs`, one that decodes to no audio (a header-only WAV/MP3 is a failure, not
 * "ready") — never thrown, and the reason names the file; else 'locked' until the browser unlocks
 * audio (AudioContext running, howler's 'unlock', or — for HTML5 Audio — a user gesture after a
 * blocked play); else 'loading' while a file it asked for is on its way; else 'ready'. Once
 * unlocked it stays unlocked (howler's idle auto-suspend is not a lock).
 */
export class HowlerSoundBank implements SoundBank {
  private readonly emitter = new StatusEmitter('loading');
  private readonly effects = new Map<SoundName, Track>();
  /** Effects asked for before they had loaded: when they were asked for, and how. */
  private readonly pending = new Map<SoundName, { at: number; options: PlayOptions | undefined }>();
  private music: Track | null = null;
  private musicId: number | undefined;
  private musicWanted: boolean;
  private mutedFlag: boolean;
  private level: number;
  private unlocked = false;
  private gestureSeen = false;
  private failure: string | undefined;
  private disposed = false;
  private creatingMusic = false;
  private readonly cleanups: (() => void)[] = [];
  private readonly baseUrl: string;
  private readonly loadTimeoutMs: number;
  private readonly setTimer: (callback: () => void, ms: number) => () => void;
  private readonly now: () => number;

  constructor(
    settings: SoundSettings,
    private readonly deps: HowlerDeps,
    options: HowlerBankOptions = {},
  ) {
    this.musicWanted = settings.music === true;
    this.mutedFlag = settings.muted === true;
    this.level = clampFinite(settings.volume, 0, 1, DEFAULT_SOUND_SETTINGS.volume);
    this.baseUrl = options.baseUrl ?? defaultBaseUrl();
    const timeout = options.loadTimeoutMs ?? DEFAULT_LOAD_TIMEOUT_MS;
    this.loadTimeoutMs =
      timeout > 0 && Number.isFinite(timeout) ? timeout : DEFAULT_LOAD_TIMEOUT_MS;
    this.setTimer =
      deps.setTimer ??
      ((callback, ms) => {
        const handle = setTimeout(callback, ms);
        return () => clearTimeout(handle);
      });
    this.now = deps.now ?? (() => performance.now());

    this.guard('sound off: could not start', () => {
      for (const name of new Set(options.sounds ?? [])) this.effect(name);
      this.watchUnlock();
    });
    this.update();
  }

  play(name: SoundName, options?: PlayOptions): void {
    if (this.mutedFlag || this.emitter.status === 'off' || this.emitter.status === 'locked') return;
    let track = this.effects.get(name);
    if (!track) {
      track = this.guarded(() => this.effect(name));
      this.update(); // 'loading' while it is on its way
      if (!track) return;
    }
    if (track.howl.state() !== 'loaded') {
      if (this.failure === undefined) this.pending.set(name, { at: this.now(), options });
      return;
    }
    this.playNow(name, track.howl, options);
  }

  setMusic(on: boolean): void {
    this.musicWanted = on === true;
    this.syncMusic();
  }

  get musicOn(): boolean {
    return this.musicWanted;
  }

  setMuted(muted: boolean): void {
    this.mutedFlag = muted === true;
    if (this.mutedFlag) this.pending.clear();
    this.syncMusic();
  }

  get muted(): boolean {
    return this.mutedFlag;
  }

  setVolume(volume: number): void {
    if (!Number.isFinite(volume)) return;
    this.level = clampFinite(volume, 0, 1, this.level);
    const music = this.music?.howl;
    const id = this.musicId;
    if (music && id !== undefined) {
      this.guard(`sound off: ${MUSIC_NAME}.${SOUND_FORMAT} failed to play`, () =>
        music.volume(MUSIC_GAIN * this.level, id),
      );
    }
  }

  get volume(): number {
    return this.level;
  }

  get status(): SoundStatus {
    return this.emitter.status;
  }

  get reason(): string | undefined {
    return this.emitter.reason;
  }

  onStatus(listener: (status: SoundStatus, reason: string | undefined) => void): () => void {
    return this.emitter.subscribe(listener);
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const cleanup of this.cleanups.splice(0)) {
      try {
        cleanup();
      } catch {
        // Removing a listener cannot usefully fail; keep disposing the rest.
      }
    }
    for (const track of this.tracks()) {
      track.cancelTimeout();
      try {
        track.howl.unload();
      } catch {
        // Already unloaded or half-created: nothing left to release.
      }
    }
    this.effects.clear();
    this.pending.clear();
    this.music = null;
    this.musicId = undefined;
    this.emitter.set('off', 'sound off: stopped');
    this.emitter.clear();
  }

  private tracks(): Track[] {
    return [...this.effects.values(), ...(this.music ? [this.music] : [])];
  }

  /** The effect's track, creating (and so starting to load) it the first time. */
  private effect(name: SoundName): Track {
    const existing = this.effects.get(name);
    if (existing) return existing;
    const track = this.createTrack(name, false, () => this.playPending(name));
    this.effects.set(name, track);
    return track;
  }

  private createTrack(stem: string, isMusic: boolean, onLoaded: () => void): Track {
    const file = `${stem}.${SOUND_FORMAT}`;
    const track: Track = { howl: null as unknown as HowlHandle, file, cancelTimeout: () => {} };
    let created = false;
    let loadedEarly = false;
    const loaded = (): void => {
      track.cancelTimeout();
      const seconds = this.guarded(() => track.howl.duration());
      if (!(typeof seconds === 'number' && seconds > 0 && Number.isFinite(seconds))) {
        this.fail(`sound off: ${file} holds no audio (an empty or cut-off file)`);
        return;
      }
      onLoaded();
      this.update();
    };
    const spec: HowlSpec = {
      src: [`${this.baseUrl}${file}`],
      format: [SOUND_FORMAT],
      loop: isMusic,
      preload: true,
      ...(isMusic ? { sprite: { [MUSIC_SPRITE]: [...MUSIC_LOOP_MS, true] } } : {}),
      onload: () => {
        // A Howl that loads while it is being created (a cached file) is handled just after.
        if (created) loaded();
        else loadedEarly = true;
      },
      onloaderror: (_id, error) => {
        track.cancelTimeout();
        this.fail(`sound off: ${file} failed to load (${describeError(error)})`);
      },
      onplayerror: (_id, error) => this.playFailed(file, error),
      onunlock: () => this.markUnlocked(),
    };
    // The timeout starts before the Howl exists: a fake or real Howl may load synchronously.
    let settled = false;
    const cancel = this.setTimer(() => {
      if (settled || this.disposed) return;
      if (created && track.howl.state() === 'loaded') return;
      this.fail(
        `sound off: ${file} did not arrive within ${Number((this.loadTimeoutMs / 1000).toFixed(1))} s`,
      );
    }, this.loadTimeoutMs);
    track.cancelTimeout = () => {
      settled = true;
      cancel();
    };
    track.howl = this.deps.createHowl(spec);
    created = true;
    if (loadedEarly) loaded();
    return track;
  }

  /** Plays an effect that was asked for while it loaded, unless that was too long ago. */
  private playPending(name: SoundName): void {
    const waiting = this.pending.get(name);
    this.pending.delete(name);
    const track = this.effects.get(name);
    if (!waiting || !track || this.now() - waiting.at > LATE_PLAY_MS) return;
    if (this.mutedFlag || this.failure !== undefined || !this.unlocked) return;
    this.playNow(name, track.howl, waiting.options);
  }

  private playNow(name: SoundName, howl: HowlHandle, options: PlayOptions | undefined): void {
    this.guard(`sound off: ${name}.${SOUND_FORMAT} failed to play`, () => {
      const volume = clampFinite(options?.volume ?? 1, 0, 1, 1) * this.level;
      const rate = clampFinite(options?.rate ?? 1, 0.5, 2, 1);
      const pan = clampFinite(options?.pan ?? 0, -1, 1, 0);
      const id = howl.play();
      howl.volume(volume, id);
      if (rate !== 1) howl.rate(rate, id);
      if (pan !== 0) howl.stereo(pan, id);
    });
  }

  /** Decides when audio counts as unlocked, and listens for the moment it does. */
  private watchUnlock(): void {
    const ctx = this.deps.audioContext();
    if (ctx) {
      if (ctx.state === 'running') this.unlocked = true;
      const onChange = (): void => {
        if (ctx.state === 'running') this.markUnlocked();
      };
      ctx.addEventListener?.('statechange', onChange);
      this.cleanups.push(() => ctx.removeEventListener?.('statechange', onChange));
    } else {
      // HTML5 Audio has no context to ask; assume unlocked until a play is blocked.
      this.unlocked = true;
    }
    this.cleanups.push(
      this.deps.onUserGesture(() => {
        this.gestureSeen = true;
        // HTML5 Audio: a gesture is what unlocks it. Web Audio: howler resumes the context and
        // the statechange above reports it, so wait for that.
        if (!ctx) this.markUnlocked();
      }),
    );
  }

  private markUnlocked(): void {
    if (this.unlocked) return;
    this.unlocked = true;
    this.update();
  }

  /** A blocked play before any gesture means "locked"; after one, sound is really off. */
  private playFailed(file: string, error: unknown): void {
    if (!this.gestureSeen && !this.deps.audioContext()) {
      this.unlocked = false;
      this.update();
      return;
    }
    this.fail(`sound off: ${file} failed to play (${describeError(error)})`);
  }

  private fail(reason: string): void {
    if (this.failure !== undefined || this.disposed) return;
    this.failure = reason;
    this.pending.clear();
    for (const track of this.tracks()) track.cancelTimeout();
    try {
      this.music?.howl.stop();
    } catch {
      // Sound is being turned off anyway.
    }
    this.update();
  }

  /** Runs `action`; any exception turns sound off with `reason` instead of reaching the game. */
  private guard(reason: string, action: () => void): void {
    try {
      action();
    } catch (error) {
      this.fail(`${reason} (${describeError(error)})`);
    }
  }

  /** `action`'s result, or undefined (and sound off) if it throws. */
  private guarded<T>(action: () => T): T | undefined {
    try {
      return action();
    } catch (error) {
      this.fail(`sound off: could not start (${describeError(error)})`);
      return undefined;
    }
  }

  private computeStatus(): [SoundStatus, string | undefined] {
    if (this.disposed) return ['off', 'sound off: stopped'];
    if (this.failure !== undefined) return ['off', this.failure];
    if (!this.unlocked) return ['locked', LOCKED_REASON];
    if (this.tracks().some((track) => track.howl.state() !== 'loaded'))
      return ['loading', undefined];
    return ['ready', undefined];
  }

  private update(): void {
    if (this.disposed) return;
    const [status, reason] = this.computeStatus();
    this.emitter.set(status, reason);
    this.syncMusic();
  }

  /** Plays the loop while wanted, unmuted and unlocked (loading it then); pauses it otherwise. */
  private syncMusic(): void {
    if (this.disposed || this.failure !== undefined) return;
    const shouldPlay = this.musicWanted && !this.mutedFlag && this.unlocked;
    if (shouldPlay && !this.music) {
      if (this.creatingMusic) return;
      this.creatingMusic = true;
      this.guard(`sound off: could not start ${MUSIC_NAME}.${SOUND_FORMAT}`, () => {
        this.music = this.createTrack(MUSIC_NAME, true, () => {});
      });
      this.creatingMusic = false;
      this.update(); // 'loading' while the music is on its way, or playing if it is already here
      return;
    }
    const music = this.music?.howl;
    if (!music || music.state() !== 'loaded') return;
    this.guard(`sound off: ${MUSIC_NAME}.${SOUND_FORMAT} failed to play`, () => {
      if (shouldPlay && !music.playing(this.musicId)) {
        this.musicId = music.play(this.musicId ?? MUSIC_SPRITE);
        music.volume(MUSIC_GAIN * this.level, this.musicId);
      } else if (!shouldPlay && this.musicId !== undefined && music.playing(this.musicId)) {
        music.pause(this.musicId);
      }
    });
  }
}
