import type { SoundStatus } from './soundBank';

type Listener = (status: SoundStatus, reason: string | undefined) => void;

/** Holds a bank's status and reason, and tells listeners when either changes. */
export class StatusEmitter {
  private current: SoundStatus;
  private why: string | undefined;
  private readonly listeners = new Set<Listener>();

  constructor(status: SoundStatus, reason?: string) {
    this.current = status;
    this.why = reason;
  }

  get status(): SoundStatus {
    return this.current;
  }

  get reason(): string | undefined {
    return this.why;
  }

  /** Sets the status; listeners hear about it only if status or reason changed. */
  set(status: SoundStatus, reason?: string): void {
    if (status === this.current && reason === this.why) return;
    this.current = status;
    this.why = reason;
    for (const listener of [...this.listeners]) {
      try {
        listener(status, reason);
      } catch (error) {
        // A page's listener must not break sound for the others (or throw into howler).
        console.error('sound status listener failed', error);
      }
    }
  }

  /** Adds a listener; returns a function that removes it. */
  subscribe(listener: Listener): () => void {
    this.listeners.add(listener);
    return () => {
      this.listeners.delete(listener);
    };
  }

  clear(): void {
    this.listeners.clear();
  }
}
