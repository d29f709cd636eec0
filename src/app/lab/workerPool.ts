/**
 * Runs a grid on a pool of Web Workers (one per core, `navigator.hardwareConcurrency`): the grid
 * is cut into one job per (scene, speed) (src/app/lab/jobs.ts), each idle worker takes the next
 * job, and rows come back as they finish. The rows are the same as one worker's; only their
 * arrival order and the timings differ (tests/e2e/lab-worker.test.ts compares them). A scaling
 * run (src/lab/scaling.ts cases) is shared the same way, one job per case.
 *
 * Cancel asks every busy worker to stop after its current case; a worker that has not answered
 * within `cancelGraceMs` is terminated. A worker error stops the whole run with its message.
 *
 * `probe()` starts every worker and times PROBE_PLAN in each (src/lab/worker.ts), for the time
 * estimates; the workers stay, warm, for the runs. A run asked for during the probe waits for
 * each worker's probe to end before that worker takes a job.
 */
import type { GridPlan } from '../../lab/plans';
import type { Row } from '../../lab/run';
import type { MethodName } from '../../lab/names';
import type { ScalingRow } from '../../lab/scaling';
import type { ProbeTimes } from '../../lab/probe';
import type { WorkerReply, WorkerRequest } from '../../lab/worker';
import { caseCount, splitPlan } from './jobs';

export type RunEnd = Readonly<{
  state: 'done' | 'cancelled' | 'failed';
  count: number;
  message?: string;
}>;

export type RunEvents<R = Row> = Readonly<{
  onRow(row: R, done: number, total: number): void;
  onEnd(end: RunEnd): void;
}>;

type Job = Extract<WorkerRequest, { type: 'run' | 'scaling' }>;
type Slot = { worker: Worker; job: Job | null; probing: boolean };

/**
 * One probe of the pool, on the page's clock: `readyMs` from asking for the probe to the last
 * worker's answer; for each worker (in the order they answered) its compiling and timed runs
 * (src/lab/probe.ts) and its start-up, the time from asking to its answer less its runs
 * (creating the worker, fetching and compiling its script, the messages).
 */
export type PoolProbe = Readonly<{
  workers: number;
  readyMs: number;
  startupMs: readonly number[];
  compileMs: readonly (readonly number[])[];
  timedMs: readonly (readonly number[])[];
}>;
type AnyEvents = RunEvents<Row> | RunEvents<ScalingRow>;

export class WorkerPool {
  private slots: Slot[] = [];
  private queue: Job[] = [];
  private events: AnyEvents | null = null;
  private done = 0;
  private total = 0;
  private cancelling = false;
  private cancelTimer: ReturnType<typeof setTimeout> | null = null;
  private probed: Promise<PoolProbe> | null = null;
  private probeAnswers: {
    answer(times: ProbeTimes): void;
    fail(message: string): void;
  } | null = null;

  constructor(
    private readonly create: () => Worker,
    readonly size: number,
    private readonly cancelGraceMs = 3000,
    private readonly now: () => number = () => performance.now(),
  ) {}

  /**
   * Starts every worker and times the probe in each; the same promise on every call. Rejects
   * when a worker fails or the pool is terminated first (the message says why).
   */
  probe(): Promise<PoolProbe> {
    this.probed ??= new Promise<PoolProbe>((resolve, reject) => {
      const t0 = this.now();
      while (this.slots.length < this.size) this.slots.push(this.spawn());
      const idle = this.slots.filter((s) => s.job === null);
      const startupMs: number[] = [];
      const compileMs: (readonly number[])[] = [];
      const timedMs: (readonly number[])[] = [];
      this.probeAnswers = {
        answer: (times) => {
          const at = this.now() - t0;
          compileMs.push([...times.compileMs]);
          timedMs.push([...times.timedMs]);
          const runs = [...times.compileMs, ...times.timedMs].reduce((sum, t) => sum + t, 0);
          startupMs.push(Math.max(0, at - runs));
          if (this.slots.some((s) => s.probing)) return;
          this.probeAnswers = null;
          resolve({ workers: timedMs.length, readyMs: at, startupMs, compileMs, timedMs });
        },
        fail: (message) => {
          this.probeAnswers = null;
          for (const s of this.slots) s.probing = false;
          reject(new Error(message));
        },
      };
      if (idle.length === 0) this.probeAnswers.fail('every worker is busy with a run');
      for (const slot of idle) {
        slot.probing = true;
        this.post(slot, { type: 'probe' });
      }
    });
    return this.probed;
  }

  get running(): boolean {
    return this.events !== null;
  }

  /** Workers with a job in hand now (0 once a run has ended: no more rows can arrive). */
  get busy(): number {
    return this.slots.filter((s) => s.job !== null).length;
  }

  /** The workers started so far (they stay for the next run). */
  get started(): number {
    return this.slots.length;
  }

  run(plan: GridPlan, events: RunEvents<Row>): void {
    this.start(
      splitPlan(plan).map((job) => ({ type: 'run', plan: job })),
      caseCount(plan),
      events,
    );
  }

  /**
   * Measures the gas at sizes `ns` for `methods` (the worker plans the cases with scaling.ts
   * planScaling; this page never imports it, since it brings the engines): one job per size and
   * method, the biggest n first, so no long case is left for last.
   */
  runScaling(
    ns: readonly number[],
    methods: readonly MethodName[],
    events: RunEvents<ScalingRow>,
  ): void {
    const sizes = [...new Set(ns)].sort((a, b) => b - a);
    const jobs: Job[] = sizes.flatMap((n) =>
      [...new Set(methods)].map((m) => ({ type: 'scaling' as const, ns: [n], methods: [m] })),
    );
    this.start(jobs, jobs.length, events);
  }

  private start(jobs: Job[], total: number, events: AnyEvents): void {
    if (this.running) throw new Error('A run is already in progress');
    this.events = events;
    this.queue = jobs;
    this.total = total;
    this.done = 0;
    this.cancelling = false;
    const want = Math.min(this.size, this.queue.length);
    while (this.slots.length < want) this.slots.push(this.spawn());
    for (const slot of this.slots) this.dispatch(slot);
    if (this.queue.length === 0 && this.slots.every((s) => s.job === null)) this.end('done');
  }

  cancel(): void {
    if (!this.running || this.cancelling) return;
    this.cancelling = true;
    this.queue = [];
    const busy = this.slots.filter((s) => s.job !== null);
    if (busy.length === 0) {
      this.end('cancelled');
      return;
    }
    for (const s of busy) this.post(s, { type: 'cancel' });
    this.cancelTimer = setTimeout(() => {
      // A case in progress did not finish in time: stop those workers (new ones start next run).
      for (const s of this.slots.filter((x) => x.job !== null)) s.worker.terminate();
      this.slots = this.slots.filter((x) => x.job === null);
      this.end('cancelled');
    }, this.cancelGraceMs);
  }

  /** Stops every worker (the page is going away, or a worker failed). */
  terminate(): void {
    this.probeAnswers?.fail("The lab's workers were stopped before the probe ended.");
    for (const s of this.slots) s.worker.terminate();
    this.slots = [];
  }

  private spawn(): Slot {
    const slot: Slot = { worker: this.create(), job: null, probing: false };
    slot.worker.addEventListener('message', (e: MessageEvent<WorkerReply>) =>
      this.onMessage(slot, e.data),
    );
    slot.worker.addEventListener('error', (e: ErrorEvent) => {
      e.preventDefault();
      this.fail(`The lab's worker failed: ${e.message || 'it could not start'}.`);
    });
    slot.worker.addEventListener('messageerror', () =>
      this.fail("The lab's worker sent a message that could not be read."),
    );
    return slot;
  }

  private post(slot: Slot, msg: WorkerRequest): void {
    slot.worker.postMessage(msg);
  }

  private dispatch(slot: Slot): void {
    if (slot.probing) return; // it takes a job when its probe answers
    const job = this.cancelling ? undefined : this.queue.shift();
    slot.job = job ?? null;
    if (job) this.post(slot, job);
  }

  private onMessage(slot: Slot, msg: WorkerReply): void {
    if (slot.probing && (msg.type === 'probed' || msg.type === 'error')) {
      slot.probing = false;
      if (msg.type === 'error') this.probeAnswers?.fail(`The lab's probe failed: ${msg.message}`);
      else this.probeAnswers?.answer(msg);
      if (this.events) this.dispatch(slot);
      return;
    }
    if (!this.events || slot.job === null) return; // a late message after a stop
    if (msg.type === 'progress' || msg.type === 'scaling-progress') {
      this.done++;
      // A grid job answers with grid rows and a scaling job with scaling rows (start() pairs
      // each run's jobs with its events), so the row goes to the events it belongs to.
      (this.events.onRow as (row: Row | ScalingRow, done: number, total: number) => void)(
        msg.row,
        this.done,
        this.total,
      );
    } else if (msg.type === 'done') {
      this.dispatch(slot);
      if (this.slots.every((s) => s.job === null)) this.end(this.cancelling ? 'cancelled' : 'done');
    } else if (msg.type === 'error') {
      this.fail(`The experiment stopped with an error: ${msg.message}`);
    }
  }

  private fail(message: string): void {
    this.probeAnswers?.fail(message);
    this.terminate(); // a failed worker takes no more jobs: the next run starts fresh ones
    if (!this.events) return;
    this.end('failed', message);
  }

  private end(state: RunEnd['state'], message?: string): void {
    if (this.cancelTimer) clearTimeout(this.cancelTimer);
    this.cancelTimer = null;
    const events = this.events;
    this.events = null;
    this.queue = [];
    for (const s of this.slots) s.job = null;
    events?.onEnd({ state, count: this.done, ...(message ? { message } : {}) });
  }
}
