/**
 * Runs a grid on a pool of Web Workers (one per core, `navigator.hardwareConcurrency`): the grid
 * is cut into one job per (scene, speed) (src/app/lab/jobs.ts), each idle worker takes the next
 * job, and rows come back as they finish. The rows are the same as one worker's; only their
 * arrival order and the timings differ (tests/e2e/lab-worker.test.ts compares them). A scaling
 * run (src/lab/scaling.ts cases) is shared the same way, one job per case.
 *
 * Cancel asks every busy worker to stop after its current case; a worker that has not answered
 * within `cancelGraceMs` is terminated. A worker error stops the whole run with its message.
 */
import type { GridPlan } from '../../lab/plans';
import type { Row } from '../../lab/run';
import type { MethodName } from '../../lab/names';
import type { ScalingRow } from '../../lab/scaling';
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
type Slot = { worker: Worker; job: Job | null };
type AnyEvents = RunEvents<Row> | RunEvents<ScalingRow>;

export class WorkerPool {
  private slots: Slot[] = [];
  private queue: Job[] = [];
  private events: AnyEvents | null = null;
  private done = 0;
  private total = 0;
  private cancelling = false;
  private cancelTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private readonly create: () => Worker,
    readonly size: number,
    private readonly cancelGraceMs = 3000,
  ) {}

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
    for (const s of this.slots) s.worker.terminate();
    this.slots = [];
  }

  private spawn(): Slot {
    const slot: Slot = { worker: this.create(), job: null };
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
    const job = this.cancelling ? undefined : this.queue.shift();
    slot.job = job ?? null;
    if (job) this.post(slot, job);
  }

  private onMessage(slot: Slot, msg: WorkerReply): void {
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
    if (!this.events) return;
    this.terminate();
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
