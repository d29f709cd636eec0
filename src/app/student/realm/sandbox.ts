/**
 * The page's side of a sandbox: a fresh classic Worker, from a Blob URL, whose script is only the
 * sealing code, the harness and the student's code (script.ts). One request at a time, each
 * under its own watchdog: a call that does not answer within `timeoutMs` (an endless loop, a
 * worker that closed itself, a harness the student broke) ends the worker and is reported as a
 * time-out on that call. Every message is read by `readSandboxMessage`; one that is not the
 * protocol ends the worker as "crashed". Nothing here ever resolves to a pass: it only carries
 * what the student's function answered to the judge (src/student/judge.ts).
 */
import type { CaseReply } from '../../../student/judge';
import type { Exercise } from '../../../student/exercises';
import { mapLine } from '../../../student/lines';
import {
  type FromSandbox,
  type LabCall,
  type Loaded,
  type ToSandbox,
  type Unnumbered,
  readSandboxMessage,
} from '../../../student/sandboxProtocol';
import { type RealmProgram, sandboxScript } from './script';

/** How long one call (or one exercise's top-level code) may run. */
export const TIMEOUT_MS = 1000;
/** How long the worker may take to start, before any student code runs (a busy machine is slow). */
export const START_MS = 20_000;

export type LabReply = Extract<FromSandbox, { t: 'lab' }>;

export type SandboxStarted =
  | Readonly<{ ok: true; sandbox: Sandbox; loaded: Readonly<Partial<Record<Exercise, Loaded>>> }>
  | Readonly<{
      ok: false;
      kind: 'syntax' | 'timeout' | 'crashed';
      exercise: Exercise | null;
      message: string;
      /** The line and column in the code that ran (the compiled program's). */
      line: number | null;
      column: number | null;
    }>;

type Pending = {
  id: number;
  resolve(m: FromSandbox | { t: 'timeout' } | { t: 'crashed'; why: string }): void;
};

export type SandboxOptions = Readonly<{ timeoutMs?: number; startMs?: number }>;

export class Sandbox {
  private nextId = 1;
  private pending: Pending | null = null;
  private timer: ReturnType<typeof setTimeout> | undefined;
  private dead: string | null = null;
  /** What the student's code printed, in order (at most a few hundred lines). */
  readonly log: string[] = [];

  private constructor(
    private readonly worker: Worker,
    private readonly url: string,
    readonly timeoutMs: number,
  ) {}

  /** Starts a sandbox with these programs and waits until their top-level code has run. */
  static start(
    programs: readonly RealmProgram[],
    options: SandboxOptions = {},
  ): Promise<SandboxStarted> {
    const timeoutMs = options.timeoutMs ?? TIMEOUT_MS;
    const script = sandboxScript(programs);
    const url = URL.createObjectURL(new Blob([script.source], { type: 'text/javascript' }));
    const worker = new Worker(url);
    const box = new Sandbox(worker, url, timeoutMs);
    return new Promise((resolve) => {
      let loading: Exercise | null = null;
      let started = false;
      const fail = (s: Extract<SandboxStarted, { ok: false }>) => {
        if (started) return;
        started = true;
        box.stop('it did not start');
        resolve(s);
      };
      const arm = (ms: number) => {
        clearTimeout(box.timer);
        box.timer = setTimeout(
          () =>
            fail({
              ok: false,
              kind: 'timeout',
              exercise: loading,
              message: loading
                ? `did not finish loading within ${ms / 1000} s`
                : `did not start within ${ms / 1000} s`,
              line: null,
              column: null,
            }),
          ms,
        );
      };
      arm(options.startMs ?? START_MS);
      worker.addEventListener('error', (ev: ErrorEvent) => {
        ev.preventDefault();
        const text = (ev.message || 'the code could not be loaded').replace(/^Uncaught /, '');
        if (started) {
          box.note(`Uncaught ${text}`);
          return;
        }
        const hit =
          typeof ev.lineno === 'number' && ev.lineno > 0 ? mapLine(script.ranges, ev.lineno) : null;
        fail({
          ok: false,
          kind: 'syntax',
          exercise: hit?.exercise ?? (programs.length === 1 ? programs[0]!.exercise : null),
          message: text,
          line: hit?.line ?? null,
          column: hit && ev.colno ? ev.colno : null,
        });
      });
      worker.addEventListener('messageerror', () => box.crash('a message could not be read'));
      worker.addEventListener('message', (ev: MessageEvent<unknown>) => {
        const m = readSandboxMessage(ev.data);
        if (m === null) {
          if (!started)
            fail({
              ok: false,
              kind: 'crashed',
              exercise: loading,
              message: 'it sent a message that is not part of the protocol',
              line: null,
              column: null,
            });
          else box.crash('it sent a message that is not part of the protocol');
          return;
        }
        if (m.t === 'log') return box.note(m.text);
        if (!started) {
          if (m.t === 'loading') {
            loading = m.exercise;
            arm(timeoutMs);
          } else if (m.t === 'ready') {
            started = true;
            clearTimeout(box.timer);
            resolve({ ok: true, sandbox: box, loaded: m.loaded });
          } else
            fail({
              ok: false,
              kind: 'crashed',
              exercise: loading,
              message: 'it answered before it was asked',
              line: null,
              column: null,
            });
          return;
        }
        const p = box.pending;
        if (!p || !('id' in m) || m.id !== p.id)
          return box.crash('it answered a question it was not asked');
        box.settle(m);
      });
    });
  }

  private note(text: string): void {
    if (this.log.length < 300) this.log.push(text);
  }

  private settle(m: Parameters<Pending['resolve']>[0]): void {
    const p = this.pending;
    this.pending = null;
    clearTimeout(this.timer);
    p?.resolve(m);
  }

  private crash(why: string): void {
    this.settle({ t: 'crashed', why });
    this.stop(why);
  }

  private ask(msg: Unnumbered<ToSandbox>, timeoutMs: number) {
    return new Promise<Parameters<Pending['resolve']>[0]>((resolve) => {
      if (this.dead !== null) return resolve({ t: 'crashed', why: this.dead });
      if (this.pending) return resolve({ t: 'crashed', why: 'it was asked two things at once' });
      const id = this.nextId++;
      this.pending = { id, resolve };
      this.timer = setTimeout(() => {
        this.settle({ t: 'timeout' });
        this.stop('it ran too long');
      }, timeoutMs);
      this.worker.postMessage({ ...msg, id } as ToSandbox);
    });
  }

  /** Calls `exercise`'s function once on (a structured clone of) `args`. */
  async call(
    exercise: Exercise,
    args: readonly unknown[],
    timeoutMs = this.timeoutMs,
  ): Promise<CaseReply> {
    const m = await this.ask({ t: 'call', exercise, args }, timeoutMs);
    switch (m.t) {
      case 'timeout':
        return { kind: 'timeout', ms: timeoutMs };
      case 'crashed':
        return { kind: 'crashed', message: m.why };
      case 'returned':
        return { kind: 'returned', value: m.value, calls: m.calls };
      case 'threw':
        return { kind: 'threw', error: m.error };
      case 'promise':
        return { kind: 'promise' };
      case 'unreadable':
        return { kind: 'unreadable', message: m.message };
      default:
        this.crash('it answered with the wrong kind of message');
        return { kind: 'crashed', message: 'it answered with the wrong kind of message' };
    }
  }

  /** Steps a lab scene on the student's isCollidingWith and collisionResponse. */
  async lab(
    request: Omit<LabCall, 't' | 'id'>,
    timeoutMs: number,
  ): Promise<LabReply | { t: 'timeout' } | { t: 'crashed'; why: string }> {
    const m = await this.ask({ t: 'lab', ...request }, timeoutMs);
    if (m.t === 'lab' || m.t === 'timeout' || m.t === 'crashed') return m;
    this.crash('it answered with the wrong kind of message');
    return { t: 'crashed', why: 'it answered with the wrong kind of message' };
  }

  /** False once the worker has been stopped (after a time-out, a crash or `stop`). */
  get alive(): boolean {
    return this.dead === null;
  }

  stop(why = 'it was stopped'): void {
    if (this.dead !== null) return;
    this.dead = why;
    clearTimeout(this.timer);
    this.worker.terminate();
    URL.revokeObjectURL(this.url);
    const p = this.pending;
    this.pending = null;
    p?.resolve({ t: 'crashed', why });
  }
}
