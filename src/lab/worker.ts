/**
 * The lab's Web Worker: runs experiments with src/lab off the page's thread. Requests:
 * - `run`: a grid (run.ts runGrid, which first loads any engine compiled to WebAssembly that
 *   the plan asks for: src/lab/engineLoad.ts), a `progress` reply after every case, then `done`;
 * - `scaling`: the gas cases of planScaling({ ns, methods }) (scaling.ts), each measured with
 *   measureScalingCase, a `scaling-progress` reply after each, then `done`;
 * - `probe`: probe.ts's PROBE_PLAN through runGrid, answered with `probed`: the compiling
 *   runs' times and the timed runs' (this worker warm), for the page's time estimates
 *   (src/app/lab/estimates.ts);
 * - `cancel`: stops a run or a scaling run at the next case (both yield between cases so the
 *   message gets in).
 * Time is performance.now() (0.1 ms steps in a browser without cross-origin isolation; run.ts
 * batches runs so that does not matter).
 */
import './workerGuard'; // first: disables eval, Function and the network before any other code
import { loadEngines } from './engineLoad';
import { probe, type ProbeTimes } from './probe';
import { runGrid, type GridPlan, type Row } from './run';
import type { MethodName } from './names';
import { measureScalingCase, planScaling, type ScalingCase, type ScalingRow } from './scaling';

export type WorkerRequest =
  | { type: 'run'; plan: GridPlan }
  | { type: 'scaling'; ns: readonly number[]; methods: readonly MethodName[] }
  | { type: 'probe' }
  | { type: 'cancel' };
export type WorkerReply =
  | { type: 'progress'; done: number; total: number; row: Row }
  | { type: 'scaling-progress'; done: number; total: number; row: ScalingRow }
  | { type: 'done'; cancelled: boolean; count: number }
  | ({ type: 'probed' } & ProbeTimes)
  | { type: 'error'; message: string };

const scope = self as unknown as {
  postMessage(message: WorkerReply): void;
  addEventListener(type: 'message', listener: (e: MessageEvent<WorkerRequest>) => void): void;
};

const now = () => performance.now();
const yieldToEvents = () => new Promise<void>((resolve) => setTimeout(resolve, 0));
const fail = (err: unknown) =>
  scope.postMessage({ type: 'error', message: err instanceof Error ? err.message : String(err) });

let controller: AbortController | null = null;

/** Measures each case in turn, yielding between cases so a cancel can get in. */
async function runScaling(cases: readonly ScalingCase[], signal: AbortSignal): Promise<boolean> {
  // The engines compiled to WebAssembly that the cases need (one that fails to load makes its
  // cases error rows that say why).
  await loadEngines(cases.map((c) => c.method));
  for (let k = 0; k < cases.length; k++) {
    if (signal.aborted) return true;
    const row = measureScalingCase(cases[k]!, now);
    scope.postMessage({ type: 'scaling-progress', done: k + 1, total: cases.length, row });
    await yieldToEvents();
  }
  return signal.aborted;
}

scope.addEventListener('message', (e) => {
  const msg = e.data;
  if (msg.type === 'cancel') {
    controller?.abort();
    return;
  }
  if (msg.type === 'probe') {
    probe(now).then((p) => scope.postMessage({ type: 'probed', ...p }), fail);
    return;
  }
  if (msg.type !== 'run' && msg.type !== 'scaling') return;
  controller?.abort();
  const mine = new AbortController();
  controller = mine;
  if (msg.type === 'scaling') {
    const cases = planScaling({ ns: msg.ns, methods: msg.methods });
    runScaling(cases, mine.signal)
      .then((cancelled) =>
        scope.postMessage({ type: 'done', cancelled, count: cancelled ? 0 : cases.length }),
      )
      .catch(fail);
    return;
  }
  runGrid(msg.plan, {
    now,
    signal: mine.signal,
    onProgress: ({ done, total, row }) => scope.postMessage({ type: 'progress', done, total, row }),
    yieldToEvents,
  })
    .then((result) =>
      scope.postMessage({ type: 'done', cancelled: result.cancelled, count: result.rows.length }),
    )
    .catch(fail);
});
