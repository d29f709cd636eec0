/**
 * The page's side of the player: the module worker that plays a scene on the student's checked
 * code (src/student/play.worker.ts, started from a Blob built by realm/script.ts). Student code
 * runs only there and in the sandboxes (realm/checker.ts), never on the page's thread. Every
 * request has a watchdog: no answer within 1 s (an endless loop) terminates the worker, says so,
 * and starts a fresh one with the same code, so the page never waits and never freezes.
 */
import playerUrl from '../../student/play.worker.ts?worker&url';
import type { CompiledProgram } from '../../student/language';
import { type Exercise, EXERCISE_INFO, signature } from '../../student/exercises';
import type { FromWorker, PongBatch, ToWorker, WorksheetBatch } from '../../student/protocol';
import { playerScript } from './realm/script';
import { TIMEOUT_MS } from './realm/sandbox';

export { TIMEOUT_MS };
/** How long the worker may take to start, before any student code runs (a busy machine is slow). */
export const START_MS = 20_000;

/** Why an exercise's code could not be loaded into the player. */
export type LoadProblems = Partial<Record<Exercise, string>>;

export class TimeoutError extends Error {}

type Pending = {
  resolve(m: FromWorker): void;
  reject(e: Error): void;
  timer: ReturnType<typeof setTimeout>;
};

export type RunnerOptions = Readonly<{ timeoutMs?: number; onRestart?: (why: string) => void }>;

export class CodeRunner {
  private worker: Worker | null = null;
  private url: string | null = null;
  private programs: readonly CompiledProgram[] = [];
  private pending = new Map<number, Pending>();
  private nextId = 1;
  private lastCase: { exercise: Exercise; name: string } | null = null;
  private isReady = false;
  private starting: ((r: LoadProblems | null) => void) | null = null;
  /** Problems found while loading, per exercise. */
  problems: LoadProblems = {};
  readonly timeoutMs: number;

  constructor(private readonly options: RunnerOptions = {}) {
    this.timeoutMs = options.timeoutMs ?? TIMEOUT_MS;
  }

  /** Starts the player with these (already checked) programs; resolves with the problems. */
  load(programs: readonly CompiledProgram[]): Promise<LoadProblems> {
    this.stop();
    this.programs = programs;
    const absolute = new URL(playerUrl, document.baseURI).href;
    const script = playerScript(
      absolute,
      programs.map((p) => ({ exercise: p.exercise, code: p.code })),
    );
    this.url = URL.createObjectURL(new Blob([script.source], { type: 'text/javascript' }));
    const worker = new Worker(this.url, { type: 'module' });
    this.worker = worker;
    this.lastCase = null;
    return new Promise<LoadProblems>((resolve) => {
      let timer: ReturnType<typeof setTimeout>;
      const finish = (r: LoadProblems | null) => {
        clearTimeout(timer);
        this.starting = null;
        this.problems = r ?? {};
        resolve(this.problems);
      };
      this.starting = finish;
      const arm = (ms: number) => {
        clearTimeout(timer);
        timer = setTimeout(() => {
          const at = this.lastCase;
          this.stop();
          finish(
            at
              ? {
                  [at.exercise]: `Your code for ${EXERCISE_INFO[at.exercise].fn} did not finish loading within ${ms / 1000} s.`,
                }
              : Object.fromEntries(
                  programs.map((p) => [
                    p.exercise,
                    `The code worker did not start within ${ms / 1000} s.`,
                  ]),
                ),
          );
        }, ms);
      };
      arm(START_MS);
      worker.addEventListener('error', (ev: ErrorEvent) => {
        ev.preventDefault();
        if (this.worker !== worker || this.isReady) return;
        const text = (ev.message || 'the code could not be loaded').replace(/^Uncaught /, '');
        this.stop();
        finish(
          Object.fromEntries(
            programs.map((p) => [p.exercise, `The code worker could not start: ${text}.`]),
          ),
        );
      });
      worker.addEventListener('message', (ev: MessageEvent<FromWorker>) => {
        if (this.worker !== worker) return;
        const m = ev.data;
        if (m.type === 'case') {
          this.lastCase = { exercise: m.exercise, name: m.name };
          if (!this.isReady) arm(this.timeoutMs);
          return;
        }
        if (m.type === 'ready') {
          this.isReady = true;
          const problems: LoadProblems = {};
          for (const [id, why] of Object.entries(m.loaded) as [Exercise, string | null][]) {
            if (why) problems[id] = why;
          }
          finish(problems);
          return;
        }
        const p = this.pending.get(m.id);
        if (!p) return;
        clearTimeout(p.timer);
        this.pending.delete(m.id);
        p.resolve(m);
      });
    });
  }

  private request(msg: ToWorker, what: string): Promise<FromWorker> {
    const worker = this.worker;
    if (!worker || !this.isReady)
      return Promise.reject(new Error('The code worker is not running.'));
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.pending.delete(msg.id);
        const at = this.lastCase;
        const where = at ? `${signature(at.exercise)} during play` : what;
        reject(
          new TimeoutError(
            `${where} did not finish within ${this.timeoutMs / 1000} s (an endless loop?), so the code worker was stopped and restarted.`,
          ),
        );
        this.restart(where);
      }, this.timeoutMs);
      this.pending.set(msg.id, { resolve, reject, timer });
      this.lastCase = null;
      worker.postMessage(msg);
    });
  }

  /** Plays a batch of Pong steps in the worker. */
  async pong(
    batch: Omit<PongBatch, 'type' | 'id'>,
  ): Promise<Extract<FromWorker, { type: 'pong' }>> {
    const what = `${signature(batch.use.includes('updateOrder') ? 'updateOrder' : 'boundary')} during play`;
    const m = await this.request({ type: 'pong', id: this.nextId++, ...batch }, what);
    if (m.type !== 'pong') throw new Error('unexpected reply from the code worker');
    return m;
  }

  /** Plays a batch of worksheet steps (or, with 0 steps, probes the state) in the worker. */
  async worksheet(
    batch: Omit<WorksheetBatch, 'type' | 'id'>,
  ): Promise<Extract<FromWorker, { type: 'worksheet' }>> {
    const m = await this.request(
      { type: 'worksheet', id: this.nextId++, ...batch },
      'your code during play',
    );
    if (m.type !== 'worksheet') throw new Error('unexpected reply from the code worker');
    return m;
  }

  /** Stops the worker and starts it again with the same code (after a timeout). */
  private restart(why: string): void {
    this.stop();
    this.options.onRestart?.(why);
    void this.load(this.programs);
  }

  /** True once a loaded worker is answering. */
  get ready(): boolean {
    return this.isReady && this.worker !== null;
  }

  stop(): void {
    for (const p of this.pending.values()) {
      clearTimeout(p.timer);
      p.reject(new Error('The code worker was stopped.'));
    }
    this.pending.clear();
    const starting = this.starting;
    this.starting = null;
    starting?.(null);
    this.worker?.terminate();
    this.worker = null;
    this.isReady = false;
    if (this.url) URL.revokeObjectURL(this.url);
    this.url = null;
  }
}
