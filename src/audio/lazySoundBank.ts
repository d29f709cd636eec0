/**
 * A `SoundBank` whose real bank (howler and its wrapper, about 40 KB) is fetched only once sound
 * can play: on the first click, tap or key press, or at once where the browser already lets audio
 * start (an autoplay policy that allows it, a page the user has already used). Until then it is
 * 'locked' with the same reason a howler bank gives, so a page's first download carries no sound
 * code at all. Settings changed meanwhile are kept and handed to the real bank; an effect asked
 * for while it loads still plays if the bank arrives within `LATE_PLAY_MS`. A load that fails
 * turns sound 'off' with the reason; the game goes on.
 */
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

/** Builds the real bank once its code has arrived. */
export type BankFactory = (settings: SoundSettings) => SoundBank;

export type LazyBankDeps = Readonly<{
  /** Fetches the real bank's code. */
  load(): Promise<BankFactory>;
  /** Calls `start` once sound may play (at most once); returns a cancel function. */
  whenWanted(start: () => void): () => void;
  /** Milliseconds from a monotonic clock. Default: performance.now. */
  now?(): number;
}>;

const LOCKED_REASON = 'sound starts after a click, tap or key press';
/** An effect asked for while the bank's code loads still plays if it arrives this soon after. */
const LATE_PLAY_MS = 250;

export class LazySoundBank implements SoundBank {
  private readonly emitter = new StatusEmitter('locked', LOCKED_REASON);
  private inner: SoundBank | null = null;
  private settings: SoundSettings;
  private readonly pending = new Map<SoundName, { at: number; options: PlayOptions | undefined }>();
  private readonly cancelWait: () => void;
  private loading = false;
  private disposed = false;
  private readonly now: () => number;

  constructor(
    settings: SoundSettings,
    private readonly deps: LazyBankDeps,
  ) {
    this.settings = {
      muted: settings.muted === true,
      music: settings.music === true,
      volume: clampFinite(settings.volume, 0, 1, DEFAULT_SOUND_SETTINGS.volume),
    };
    this.now = deps.now ?? (() => performance.now());
    this.cancelWait = deps.whenWanted(() => this.start());
  }

  play(name: SoundName, options?: PlayOptions): void {
    if (this.inner) return this.inner.play(name, options);
    if (this.loading && !this.settings.muted) this.pending.set(name, { at: this.now(), options });
  }

  setMusic(on: boolean): void {
    this.settings = { ...this.settings, music: on === true };
    this.inner?.setMusic(on);
  }

  get musicOn(): boolean {
    return this.inner ? this.inner.musicOn : this.settings.music;
  }

  setMuted(muted: boolean): void {
    this.settings = { ...this.settings, muted: muted === true };
    if (this.settings.muted) this.pending.clear();
    this.inner?.setMuted(muted);
  }

  get muted(): boolean {
    return this.inner ? this.inner.muted : this.settings.muted;
  }

  setVolume(volume: number): void {
    if (!Number.isFinite(volume)) return;
    this.settings = { ...this.settings, volume: clampFinite(volume, 0, 1, this.settings.volume) };
    this.inner?.setVolume(volume);
  }

  get volume(): number {
    return this.inner ? this.inner.volume : this.settings.volume;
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
    this.cancelWait();
    this.pending.clear();
    this.inner?.dispose();
    this.emitter.set('off', 'sound off: stopped');
    this.emitter.clear();
  }

  private start(): void {
    if (this.loading || this.inner || this.disposed) return;
    this.loading = true;
    this.emitter.set('loading');
    this.deps.load().then(
      (factory) => this.adopt(factory),
      (error: unknown) => {
        this.loading = false;
        this.pending.clear();
        if (this.disposed) return;
        const detail = error instanceof Error ? error.message : String(error);
        this.emitter.set('off', `sound off: the sound code did not load (${detail})`);
      },
    );
  }

  private adopt(factory: BankFactory): void {
    this.loading = false;
    if (this.disposed) return;
    let bank: SoundBank;
    try {
      bank = factory(this.settings);
    } catch (error) {
      const detail = error instanceof Error ? error.message : String(error);
      this.emitter.set('off', `sound off: could not start audio (${detail})`);
      return;
    }
    this.inner = bank;
    bank.onStatus((status, reason) => this.emitter.set(status, reason));
    this.emitter.set(bank.status, bank.reason);
    const now = this.now();
    for (const [name, { at, options }] of this.pending) {
      if (now - at <= LATE_PLAY_MS) bank.play(name, options);
    }
    this.pending.clear();
  }
}

/**
 * The page's trigger for `LazySoundBank`: the first pointer press, key press or tap (capture
 * phase, so a control that stops the event still counts), or at once when the browser already
 * lets an AudioContext run — it has seen a gesture (`userActivation`), or its autoplay policy
 * needs none (a probe context reports 'running').
 */
export function firstGestureOrAutoplay(
  start: () => void,
  scope: Window & typeof globalThis = window,
): () => void {
  const events = ['pointerdown', 'keydown', 'touchend'] as const;
  let probe: AudioContext | null = null;
  let done = false;
  const finish = (): void => {
    if (done) return;
    done = true;
    remove();
    start();
  };
  const remove = (): void => {
    for (const type of events) scope.document.removeEventListener(type, finish, true);
    const ctx = probe;
    probe = null;
    if (ctx) ctx.close().catch(() => undefined);
  };
  for (const type of events) scope.document.addEventListener(type, finish, true);
  if (scope.navigator.userActivation?.hasBeenActive) {
    queueMicrotask(finish);
    return remove;
  }
  const Context =
    scope.AudioContext ??
    (scope as unknown as { webkitAudioContext?: typeof AudioContext }).webkitAudioContext;
  if (Context) {
    try {
      probe = new Context();
      if (probe.state === 'running') queueMicrotask(finish);
      else probe.addEventListener('statechange', () => probe?.state === 'running' && finish());
    } catch {
      probe = null; // no context: wait for a gesture
    }
  }
  return remove;
}
