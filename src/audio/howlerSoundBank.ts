import {
  clampFinite,
  DEFAULT_SOUND_SETTINGS,
  MUSIC_NAME,
  SOUND_NAMES,
  type PlayOptions,
  type SoundBank,
  type SoundName,
  type SoundSettings,
  type SoundStatus,
} from './soundBank';
import { StatusEmitter } from './statusEmitter';

/** The part of a howler `Howl` this bank uses (a real `Howl` fits; tests pass fakes). */
export interface HowlHandle {
  play(id?: number): number;
  pause(id?: number): unknown;
  stop(id?: number): unknown;
  volume(volume: number, id?: number): unknown;
  rate(rate: number, id?: number): unknown;
  stereo(pan: number, id?: number): unknown;
  playing(id?: number): boolean;
  state(): 'unloaded' | 'loading' | 'loaded';
  unload(): unknown;
}

/** What the bank passes when it creates a Howl (a subset of howler's `HowlOptions`). */
export type HowlSpec = Readonly<{
  src: string[];
  format: string[];
  loop: boolean;
  preload: boolean;
  onload: () => void;
  onloaderror: (id: number, error: unknown) => void;
  onplayerror: (id: number, error: unknown) => void;
  onunlock: () => void;
}>;

/** The part of an `AudioContext` the bank watches to know whether audio is unlocked. */
export type AudioContextLike = {
  readonly state: string;
  addEventListener?(type: 'statechange', listener: () => void): void;
  removeEventListener?(type: 'statechange', listener: () => void): void;
};

/** The bank's window on howler and the page; `realHowlerDeps` in createSoundBank.ts wires the real one. */
export interface HowlerDeps {
  createHowl(spec: HowlSpec): HowlHandle;
  /** howler's shared AudioContext (`Howler.ctx`), or null when it uses HTML5 Audio. */
  audioContext(): AudioContextLike | null;
  /** Calls `listener` on the first click, tap or key press; returns an unsubscribe function. */
  onUserGesture(listener: () => void): () => void;
}

export type HowlerBankOptions = Readonly<{
  /** URL of the folder holding the WAVs, ending in '/'; relative URLs resolve against the page. */
  baseUrl?: string;
}>;

/** The music sits under the effects so hits stay clear. */
const MUSIC_GAIN = 0.45;
const LOCKED_REASON = 'sound starts after a click, tap or key press';

/** Turns howler's error (a code, a message or an Error) into a short phrase, no final period. */
function describeError(error: unknown): string {
  const phrase = (text: string): string => text.trim().replace(/\.+$/, '') || 'unknown error';
  if (error instanceof Error) return phrase(error.message);
  if (typeof error === 'string' && error.length > 0) return phrase(error);
  if (typeof error === 'number') {
    // howler passes MediaError codes for HTML5 Audio.
    const codes: Record<number, string> = {
      1: 'aborted',
      2: 'network error',
      3: 'could not decode',
      4: 'file missing or format not supported',
    };
    return codes[error] ?? `error ${error}`;
  }
  return 'unknown error';
}

/** The default folder: `<base>/audio/`, relative to the page so any sub-path works. */
function defaultBaseUrl(): string {
  const base = import.meta.env?.BASE_URL ?? './';
  return `${base.endsWith('/') ? base : `${base}/`}audio/`;
}

/**
 * A `SoundBank` on howler.js: one Howl per WAV in `public/audio/`, plus the music loop.
 * Status: 'off' once anything fails (never thrown; the reason names the file), else 'locked'
 * until the browser unlocks audio (AudioContext running, howler's 'unlock', or — for HTML5
 * Audio — a user gesture after a blocked play), else 'loading' until every file has loaded,
 * else 'ready'. Once unlocked it stays unlocked (howler's idle auto-suspend is not a lock).
 */
export class HowlerSoundBank implements SoundBank {
  private readonly emitter = new StatusEmitter('loading');
  private readonly effects = new Map<SoundName, HowlHandle>();
  private music: HowlHandle | null = null;
  private musicId: number | undefined;
  private musicWanted: boolean;
  private mutedFlag: boolean;
  private level: number;
  private unlocked = false;
  private gestureSeen = false;
  private failure: string | undefined;
  private disposed = false;
  private readonly cleanups: (() => void)[] = [];

  constructor(
    settings: SoundSettings,
    private readonly deps: HowlerDeps,
    options: HowlerBankOptions = {},
  ) {
    this.musicWanted = settings.music === true;
    this.mutedFlag = settings.muted === true;
    this.level = clampFinite(settings.volume, 0, 1, DEFAULT_SOUND_SETTINGS.volume);
    const baseUrl = options.baseUrl ?? defaultBaseUrl();

    this.guard('sound off: could not start', () => {
      for (const name of SOUND_NAMES) {
        this.effects.set(name, this.createHowl(`${baseUrl}${name}.wav`, `${name}.wav`, false));
      }
      this.music = this.createHowl(`${baseUrl}${MUSIC_NAME}.wav`, `${MUSIC_NAME}.wav`, true);
      this.watchUnlock();
    });
    this.update();
  }

  play(name: SoundName, options?: PlayOptions): void {
    if (this.mutedFlag || this.emitter.status === 'off' || this.emitter.status === 'locked') return;
    const howl = this.effects.get(name);
    if (!howl || howl.state() !== 'loaded') return;
    this.guard(`sound off: ${name}.wav failed to play`, () => {
      const volume = clampFinite(options?.volume ?? 1, 0, 1, 1) * this.level;
      const rate = clampFinite(options?.rate ?? 1, 0.5, 2, 1);
      const pan = clampFinite(options?.pan ?? 0, -1, 1, 0);
      const id = howl.play();
      howl.volume(volume, id);
      if (rate !== 1) howl.rate(rate, id);
      if (pan !== 0) howl.stereo(pan, id);
    });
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
    this.syncMusic();
  }

  get muted(): boolean {
    return this.mutedFlag;
  }

  setVolume(volume: number): void {
    if (!Number.isFinite(volume)) return;
    this.level = clampFinite(volume, 0, 1, this.level);
    if (this.music && this.musicId !== undefined) {
      const music = this.music;
      const id = this.musicId;
      this.guard('sound off: music.wav failed to play', () =>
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
    for (const howl of [...this.effects.values(), ...(this.music ? [this.music] : [])]) {
      try {
        howl.unload();
      } catch {
        // Already unloaded or half-created: nothing left to release.
      }
    }
    this.effects.clear();
    this.music = null;
    this.musicId = undefined;
    this.emitter.set('off', 'sound off: stopped');
    this.emitter.clear();
  }

  private createHowl(url: string, file: string, loop: boolean): HowlHandle {
    return this.deps.createHowl({
      src: [url],
      format: ['wav'],
      loop,
      preload: true,
      onload: () => this.update(),
      onloaderror: (_id, error) =>
        this.fail(`sound off: ${file} failed to load (${describeError(error)})`),
      onplayerror: (_id, error) => this.playFailed(file, error),
      onunlock: () => this.markUnlocked(),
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
    this.stopMusic();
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

  private computeStatus(): [SoundStatus, string | undefined] {
    if (this.disposed) return ['off', 'sound off: stopped'];
    if (this.failure !== undefined) return ['off', this.failure];
    if (!this.unlocked) return ['locked', LOCKED_REASON];
    const all = [...this.effects.values(), ...(this.music ? [this.music] : [])];
    if (all.length === 0 || all.some((howl) => howl.state() !== 'loaded'))
      return ['loading', undefined];
    return ['ready', undefined];
  }

  private update(): void {
    if (this.disposed) return;
    const [status, reason] = this.computeStatus();
    this.emitter.set(status, reason);
    this.syncMusic();
  }

  /** Plays the loop while wanted, unmuted and ready; pauses it otherwise. */
  private syncMusic(): void {
    const music = this.music;
    if (!music || this.disposed) return;
    const shouldPlay = this.musicWanted && !this.mutedFlag && this.emitter.status === 'ready';
    this.guard('sound off: music.wav failed to play', () => {
      if (shouldPlay && !music.playing(this.musicId)) {
        this.musicId = music.play(this.musicId);
        music.volume(MUSIC_GAIN * this.level, this.musicId);
      } else if (!shouldPlay && this.musicId !== undefined && music.playing(this.musicId)) {
        music.pause(this.musicId);
      }
    });
  }

  private stopMusic(): void {
    try {
      this.music?.stop();
    } catch {
      // Sound is being turned off anyway.
    }
  }
}
