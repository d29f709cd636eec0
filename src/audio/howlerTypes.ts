/**
 * The parts of howler.js and the page that `HowlerSoundBank` uses, as small interfaces: the real
 * ones are wired in howlerBank.ts, tests pass fakes (tests/audio/fakeHowler.ts).
 */
import type { SoundName } from './soundBank';

/** The part of a howler `Howl` this bank uses (a real `Howl` fits; tests pass fakes). */
export interface HowlHandle {
  /** Plays a sprite by name, resumes a sound by id, or plays the whole file. */
  play(spriteOrId?: string | number): number;
  pause(id?: number): unknown;
  stop(id?: number): unknown;
  volume(volume: number, id?: number): unknown;
  rate(rate: number, id?: number): unknown;
  stereo(pan: number, id?: number): unknown;
  playing(id?: number): boolean;
  state(): 'unloaded' | 'loading' | 'loaded';
  /** Seconds of decoded audio (0 for a file that holds none). */
  duration(): number;
  unload(): unknown;
}

/** What the bank passes when it creates a Howl (a subset of howler's `HowlOptions`). */
export type HowlSpec = Readonly<{
  src: string[];
  format: string[];
  loop: boolean;
  preload: boolean;
  /** name → [start ms, duration ms, loop]; the music loops a sprite that skips the MP3 padding. */
  sprite?: Record<string, [number, number, boolean]>;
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

/** The bank's window on howler and the page; `realHowlerDeps` in howlerBank.ts wires the real one. */
export interface HowlerDeps {
  createHowl(spec: HowlSpec): HowlHandle;
  /** howler's shared AudioContext (`Howler.ctx`), or null when it uses HTML5 Audio. */
  audioContext(): AudioContextLike | null;
  /** Calls `listener` on the first click, tap or key press; returns an unsubscribe function. */
  onUserGesture(listener: () => void): () => void;
  /** Runs `callback` after `ms` milliseconds; returns a cancel function. Default: setTimeout. */
  setTimer?(callback: () => void, ms: number): () => void;
  /** Milliseconds from a monotonic clock. Default: performance.now. */
  now?(): number;
}

export type HowlerBankOptions = Readonly<{
  /** URL of the folder holding the sounds, ending in '/'; relative URLs resolve against the page. */
  baseUrl?: string;
  /**
   * The effects this page plays (e.g. PONG_SOUNDS), loaded at once. Any other effect is loaded
   * the first time it is played (and played then if it arrives within LATE_PLAY_MS). Default:
   * none up front, so a page never downloads sounds it does not use.
   */
  sounds?: readonly SoundName[];
  /** How long a file may take to arrive before sound turns off with a notice. Default 8000 ms. */
  loadTimeoutMs?: number;
}>;

/** Turns howler's error (a code, a message or an Error) into a short phrase, no final period. */
export function describeError(error: unknown): string {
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
