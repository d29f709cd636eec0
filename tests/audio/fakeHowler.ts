import type {
  AudioContextLike,
  HowlerDeps,
  HowlHandle,
  HowlSpec,
} from '../../src/audio/howlerSoundBank';

/** A stand-in for a howler Howl: records calls, and lets a test fire its load events. */
export class FakeHowl implements HowlHandle {
  loaded: 'unloaded' | 'loading' | 'loaded' = 'loading';
  readonly calls: string[] = [];
  private nextId = 1;
  private readonly playingIds = new Set<number>();
  throwOnPlay: Error | undefined;
  /** What `duration()` reports once loaded; 0 is a file with no audio in it (header only). */
  seconds = 0.1;

  constructor(readonly spec: HowlSpec) {}

  get file(): string {
    return this.spec.src[0]?.split('/').pop() ?? '';
  }

  finishLoading(): void {
    this.loaded = 'loaded';
    this.spec.onload();
  }

  failLoading(error: unknown): void {
    this.loaded = 'unloaded';
    this.spec.onloaderror(0, error);
  }

  play(spriteOrId?: string | number): number {
    if (this.throwOnPlay) throw this.throwOnPlay;
    const soundId = typeof spriteOrId === 'number' ? spriteOrId : this.nextId++;
    this.playingIds.add(soundId);
    this.calls.push(`play${spriteOrId === undefined ? '' : `:${spriteOrId}`}`);
    return soundId;
  }
  duration(): number {
    return this.loaded === 'loaded' ? this.seconds : 0;
  }
  pause(id?: number): void {
    if (id !== undefined) this.playingIds.delete(id);
    this.calls.push('pause');
  }
  stop(): void {
    this.playingIds.clear();
    this.calls.push('stop');
  }
  volume(volume: number, id?: number): void {
    this.calls.push(`volume:${volume}${id === undefined ? '' : `@${id}`}`);
  }
  rate(rate: number, id?: number): void {
    this.calls.push(`rate:${rate}@${id}`);
  }
  stereo(pan: number, id?: number): void {
    this.calls.push(`stereo:${pan}@${id}`);
  }
  playing(id?: number): boolean {
    return id === undefined ? this.playingIds.size > 0 : this.playingIds.has(id);
  }
  state(): 'unloaded' | 'loading' | 'loaded' {
    return this.loaded;
  }
  unload(): void {
    this.calls.push('unload');
  }
}

/** An AudioContext stand-in whose state a test can change. */
export class FakeContext implements AudioContextLike {
  private listeners: (() => void)[] = [];
  constructor(public state: string) {}
  addEventListener(_type: 'statechange', listener: () => void): void {
    this.listeners.push(listener);
  }
  removeEventListener(_type: 'statechange', listener: () => void): void {
    this.listeners = this.listeners.filter((l) => l !== listener);
  }
  setState(state: string): void {
    this.state = state;
    for (const l of this.listeners) l();
  }
  get listenerCount(): number {
    return this.listeners.length;
  }
}

/**
 * Fake howler dependencies: every Howl created, the context, a gesture trigger, and a clock that
 * only moves when the test calls `advance(ms)` (timers fire in time order as it passes them).
 */
export function fakeDeps(context: FakeContext | null): HowlerDeps & {
  howls: FakeHowl[];
  howl(file: string): FakeHowl;
  has(file: string): boolean;
  loadAll(): void;
  gesture(): void;
  advance(ms: number): void;
  readonly pendingTimers: number;
} {
  const howls: FakeHowl[] = [];
  let gestureListeners: (() => void)[] = [];
  let clock = 0;
  let timers: { at: number; callback: () => void }[] = [];
  return {
    howls,
    now: () => clock,
    setTimer: (callback, ms) => {
      const timer = { at: clock + ms, callback };
      timers.push(timer);
      return () => {
        timers = timers.filter((t) => t !== timer);
      };
    },
    advance(ms) {
      const end = clock + ms;
      for (;;) {
        const next = timers.filter((t) => t.at <= end).sort((a, b) => a.at - b.at)[0];
        if (!next) break;
        timers = timers.filter((t) => t !== next);
        clock = next.at;
        next.callback();
      }
      clock = end;
    },
    get pendingTimers() {
      return timers.length;
    },
    has: (file) => howls.some((h) => h.file === file),
    createHowl: (spec) => {
      const howl = new FakeHowl(spec);
      howls.push(howl);
      return howl;
    },
    audioContext: () => context,
    onUserGesture: (listener) => {
      gestureListeners.push(listener);
      return () => {
        gestureListeners = gestureListeners.filter((l) => l !== listener);
      };
    },
    howl(file) {
      const found = howls.find((h) => h.file === file);
      if (!found) throw new Error(`no howl for ${file}`);
      return found;
    },
    loadAll() {
      for (const h of howls) if (h.loaded !== 'loaded') h.finishLoading();
    },
    gesture() {
      for (const l of [...gestureListeners]) l();
    },
  };
}
