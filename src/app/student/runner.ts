/**
 * The page's side of the code worker. `load` strips each exercise's TypeScript (sucrase, on this
 * thread: it only parses), builds the worker script and starts it as a Worker from a Blob URL;
 * student code runs only there. Every request has a watchdog: no answer within 1 s (an endless
 * loop) terminates the worker, says so, and starts a fresh one with the same code, so the page
 * never waits and never freezes. A syntax error the worker finds (one sucrase let through) is
 * mapped back to its exercise and line, and the others still load.
 */
import runtimeUrl from '../../student/runtime.worker.ts?worker&url';
import type { ExerciseReport } from '../../student/check';
import { type Exercise, EXERCISE_INFO, signature } from '../../student/exercises';
import { type LineRange, buildWorkerScript, compileSource, mapLine } from '../../student/program';
import type {
  FromWorker,
  LoadState,
  PongBatch,
  LabRequest,
  ToWorker,
  WorksheetBatch,
} from '../../student/protocol';
import type { UpdateOrder } from '../../student/reference';

export const TIMEOUT_MS = 1000;
/** How long the worker may take to start, before any student code runs (a busy machine is slow). */
export const START_MS = 20_000;

/** Why an exercise's code could not be loaded (syntax, size, an exception at its top). */
export type LoadProblems = Partial<Record<Exercise, string>>;

export type Checked = Readonly<{
  reports: ExerciseReport[];
  order: UpdateOrder | null;
  ms: number;
}>;

export class TimeoutError extends Error {}

type Pending = {
  resolve(m: FromWorker): void;
  reject(e: Error): void;
  timer: ReturnType<typeof setTimeout>;
  what: string;
};

export type RunnerOptions = Readonly<{ timeoutMs?: number; onRestart?: (why: string) => void }>;

export class CodeRunner {
  private worker: Worker | null = null;
  private url: string | null = null;
  private ranges: readonly LineRange[] = [];
  private sources: Partial<Record<Exercise, string>> = {};
  private pending = new Map<number, Pending>();
  private nextId = 1;
  private lastCase: { exercise: Exercise; name: string } | null = null;
  /** Problems found while loading, per exercise. */
  problems: LoadProblems = {};
  readonly timeoutMs: number;

  constructor(private readonly options: RunnerOptions = {}) {
    this.timeoutMs = options.timeoutMs ?? TIMEOUT_MS;
  }

  /** Compiles and starts the code for these exercises; resolves with the problems per exercise. */
  async load(sources: Partial<Record<Exercise, string>>): Promise<LoadProblems> {
    this.sources = { ...sources };
    const problems: LoadProblems = {};
    const programs: { exercise: Exercise; code: string }[] = [];
    for (const [id, source] of Object.entries(sources) as [Exercise, string][]) {
      const c = compileSource(id, source);
      if (c.ok) programs.push({ exercise: id, code: c.code });
      else problems[id] = c.message;
    }
    // A syntax error only the browser's parser finds drops that exercise and tries again.
    for (let attempt = 0; attempt <= programs.length; attempt++) {
      const result = await this.start(programs);
      if (result.kind === 'ready') {
        for (const [id, why] of Object.entries(result.loaded) as [Exercise, string | null][]) {
          if (why) problems[id] = why;
        }
        break;
      }
      if (result.kind === 'stopped') return problems; // a newer load took over
      if (result.kind === 'syntax' && result.exercise) {
        problems[result.exercise] = result.message;
        const i = programs.findIndex((p) => p.exercise === result.exercise);
        programs.splice(i, 1);
        continue;
      }
      if (result.kind === 'failed' && result.exercise === null && programs.length > 0) {
        // The browser gave no line (it hides details when requests are intercepted): load each
        // exercise on its own to find the one that does not parse.
        const culprit = await this.findUnparsable(programs);
        if (culprit === 'stopped') return problems;
        if (culprit) {
          problems[culprit] =
            'The browser could not parse this code (it gave no line): look for a name declared twice or a misplaced keyword.';
          programs.splice(
            programs.findIndex((p) => p.exercise === culprit),
            1,
          );
          continue;
        }
      }
      const who = result.exercise ?? programs[0]?.exercise;
      if (who) problems[who] = result.message;
      if (result.kind === 'timeout' && who) {
        programs.splice(
          programs.findIndex((p) => p.exercise === who),
          1,
        );
        continue;
      }
      break;
    }
    this.problems = problems;
    return problems;
  }

  private async findUnparsable(
    programs: { exercise: Exercise; code: string }[],
  ): Promise<Exercise | null | 'stopped'> {
    for (const p of programs) {
      const r = await this.start([p]);
      if (r.kind === 'stopped') return 'stopped';
      if (r.kind === 'failed') return p.exercise;
    }
    return null;
  }

  private start(
    programs: { exercise: Exercise; code: string }[],
  ): Promise<
    | { kind: 'ready'; loaded: LoadState }
    | { kind: 'syntax' | 'timeout' | 'failed'; exercise: Exercise | null; message: string }
    | { kind: 'stopped' }
  > {
    this.stop();
    const absolute = new URL(runtimeUrl, document.baseURI).href;
    const module = import.meta.env.DEV;
    const script = buildWorkerScript(absolute, programs, module);
    this.ranges = script.ranges;
    this.url = URL.createObjectURL(new Blob([script.source], { type: 'text/javascript' }));
    const worker = new Worker(this.url, module ? { type: 'module' } : {});
    this.worker = worker;
    this.lastCase = null;
    return new Promise((resolve) => {
      let timer: ReturnType<typeof setTimeout>;
      const finish: typeof resolve = (r) => {
        clearTimeout(timer);
        this.starting = null;
        resolve(r);
      };
      this.starting = finish;
      // Until the runtime has started (a busy machine can take seconds), wait longer; from then
      // on each exercise's top-level code gets `timeoutMs`.
      const arm = (ms: number) => {
        clearTimeout(timer);
        timer = setTimeout(() => {
          const at = this.lastCase;
          this.starting = null;
          this.stop();
          finish({
            kind: 'timeout',
            exercise: at?.exercise ?? null,
            message: at
              ? `Your code for ${EXERCISE_INFO[at.exercise].fn} did not finish loading within ${ms / 1000} s (an endless loop at the top of the code?), so the code worker was stopped and restarted without it.`
              : `The code worker did not start within ${ms / 1000} s.`,
          });
        }, ms);
      };
      arm(START_MS);
      worker.addEventListener('error', (ev: ErrorEvent) => {
        ev.preventDefault();
        if (this.worker !== worker || this.isReady) return;
        const hit = typeof ev.lineno === 'number' ? mapLine(this.ranges, ev.lineno) : null;
        const text = (ev.message || 'the code could not be loaded').replace(/^Uncaught /, '');
        this.starting = null;
        this.stop();
        finish({
          kind: hit ? 'syntax' : 'failed',
          exercise: hit?.exercise ?? null,
          message: hit
            ? `${text} at line ${hit.line}${ev.colno ? `, column ${ev.colno}` : ''}.`
            : `The code worker could not start: ${text}.`,
        });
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
          finish({ kind: 'ready', loaded: m.loaded });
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

  private isReady = false;
  private starting: ((r: { kind: 'stopped' }) => void) | null = null;

  private request(msg: ToWorker, what: string): Promise<FromWorker> {
    const worker = this.worker;
    if (!worker || !this.isReady)
      return Promise.reject(new Error('The code worker is not running.'));
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.pending.delete(msg.id);
        const at = this.lastCase;
        const where =
          at && at.name !== '(loading the code)' && msg.type === 'check'
            ? `${signature(at.exercise)} on the case “${at.name}”`
            : at && msg.type === 'worksheet'
              ? `${signature(at.exercise)} during play`
              : at && msg.type === 'lab'
                ? `${signature(at.exercise)} on the lab scene ${msg.scene}`
                : what;
        reject(
          new TimeoutError(
            `${where} did not finish within ${this.timeoutMs / 1000} s (an endless loop?), so the code worker was stopped and restarted.`,
          ),
        );
        this.restart(where);
      }, this.timeoutMs);
      this.pending.set(msg.id, { resolve, reject, timer, what });
      this.lastCase = null;
      worker.postMessage(msg);
    });
  }

  /** Checks these exercises (each must have been loaded). */
  async check(exercises: readonly Exercise[]): Promise<Checked> {
    const m = await this.request({ type: 'check', id: this.nextId++, exercises }, 'the checks');
    if (m.type !== 'checked') throw new Error('unexpected reply from the code worker');
    return { reports: [...m.reports], order: m.order, ms: m.ms };
  }

  /** Plays a batch of Pong steps in the worker. */
  async pong(
    batch: Omit<PongBatch, 'type' | 'id'>,
  ): Promise<Extract<FromWorker, { type: 'pong' }>> {
    const what = batch.use.includes('boundary')
      ? `${signature('boundary')} during play`
      : `${signature('updateOrder')} during play`;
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

  /** Measures one lab cell on the student's isCollidingWith and collisionResponse. */
  async lab(cell: Omit<LabRequest, 'type' | 'id'>): Promise<Extract<FromWorker, { type: 'lab' }>> {
    const m = await this.request(
      { type: 'lab', id: this.nextId++, ...cell },
      'your code on the lab scene',
    );
    if (m.type !== 'lab') throw new Error('unexpected reply from the code worker');
    return m;
  }

  /** Stops the worker and starts it again with the same code (after a timeout). */
  private restart(why: string): void {
    this.stop();
    this.options.onRestart?.(why);
    void this.load(this.sources);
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
    starting?.({ kind: 'stopped' });
    this.worker?.terminate();
    this.worker = null;
    this.isReady = false;
    if (this.url) URL.revokeObjectURL(this.url);
    this.url = null;
  }
}
