/**
 * The lab's Web Worker: runs a grid with src/lab/run.ts off the page's thread, posting progress
 * after every case. A 'cancel' message aborts at the next case (runGrid yields between cases so
 * the message gets in).
 */
import './workerGuard'; // first: disables eval, Function and the network before any other code
import { runGrid, type GridPlan, type Row } from './run';

export type WorkerRequest = { type: 'run'; plan: GridPlan } | { type: 'cancel' };
export type WorkerReply =
  | { type: 'progress'; done: number; total: number; row: Row }
  | { type: 'done'; cancelled: boolean; count: number }
  | { type: 'error'; message: string };

const scope = self as unknown as {
  postMessage(message: WorkerReply): void;
  addEventListener(type: 'message', listener: (e: MessageEvent<WorkerRequest>) => void): void;
};

let controller: AbortController | null = null;

scope.addEventListener('message', (e) => {
  const msg = e.data;
  if (msg.type === 'cancel') {
    controller?.abort();
    return;
  }
  if (msg.type !== 'run') return;
  controller?.abort();
  const mine = new AbortController();
  controller = mine;
  runGrid(msg.plan, {
    now: () => performance.now(),
    signal: mine.signal,
    onProgress: ({ done, total, row }) => scope.postMessage({ type: 'progress', done, total, row }),
    yieldToEvents: () => new Promise((resolve) => setTimeout(resolve, 0)),
  })
    .then((result) =>
      scope.postMessage({ type: 'done', cancelled: result.cancelled, count: result.rows.length }),
    )
    .catch((err: unknown) =>
      scope.postMessage({
        type: 'error',
        message: err instanceof Error ? err.message : String(err),
      }),
    );
});
