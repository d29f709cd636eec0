import {
  clampFinite,
  DEFAULT_SOUND_SETTINGS,
  type PlayOptions,
  type SoundBank,
  type SoundName,
  type SoundSettings,
  type SoundStatus,
} from './soundBank';
import { StatusEmitter } from './statusEmitter';

/** One recorded `play` call. */
export type RecordedPlay = Readonly<{ name: SoundName; options: PlayOptions | undefined }>;

/**
 * A bank that makes no sound and records what it was asked to play. Used by tests, and as the
 * fallback when the browser has no audio (then it is 'off' with the reason).
 */
export class SilentSoundBank implements SoundBank {
  /** Every `play` call while not muted and not disposed, oldest first. */
  readonly plays: RecordedPlay[] = [];
  private readonly emitter: StatusEmitter;
  private music: boolean;
  private mutedFlag: boolean;
  private level: number;
  private disposed = false;

  constructor(
    settings: SoundSettings = DEFAULT_SOUND_SETTINGS,
    status: SoundStatus = 'off',
    reason: string | undefined = status === 'off' ? 'sound off' : undefined,
  ) {
    this.emitter = new StatusEmitter(status, reason);
    this.music = settings.music === true;
    this.mutedFlag = settings.muted === true;
    this.level = clampFinite(settings.volume, 0, 1, DEFAULT_SOUND_SETTINGS.volume);
  }

  play(name: SoundName, options?: PlayOptions): void {
    if (this.mutedFlag || this.disposed) return;
    this.plays.push({ name, options });
  }

  /** The names played so far, in order (handy in tests). */
  playedNames(): SoundName[] {
    return this.plays.map((p) => p.name);
  }

  setMusic(on: boolean): void {
    this.music = on === true;
  }

  get musicOn(): boolean {
    return this.music;
  }

  setMuted(muted: boolean): void {
    this.mutedFlag = muted === true;
  }

  get muted(): boolean {
    return this.mutedFlag;
  }

  setVolume(volume: number): void {
    if (!Number.isFinite(volume)) return;
    this.level = clampFinite(volume, 0, 1, this.level);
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

  /** Changes the status as a real bank would (for tests of pages that show it). */
  setStatus(status: SoundStatus, reason?: string): void {
    this.emitter.set(status, reason);
  }

  onStatus(listener: (status: SoundStatus, reason: string | undefined) => void): () => void {
    return this.emitter.subscribe(listener);
  }

  dispose(): void {
    this.disposed = true;
    this.emitter.set('off', 'sound off: stopped');
    this.emitter.clear();
  }
}
