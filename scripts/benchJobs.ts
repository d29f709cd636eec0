/**
 * `--jobs N` for the bench: independent tasks (a grid's scenes, scaling cases) run in N node
 * worker threads (scripts/benchWorker.ts), results gathered back in task order, so the output
 * is the same as one job's except for the timings (each task is timed in its own thread).
 */
import { performance } from 'node:perf_hooks';
import { Worker } from 'node:worker_threads';
import type { GridPlan, Row } from '../src/lab/run';
import type { ScalingCase, ScalingRow } from '../src/lab/scaling';

export type Clock = 'wall' | 'cpu';

export type Task =
  | { kind: 'grid'; plan: GridPlan; clock: Clock }
  | { kind: 'scaling'; case: ScalingCase; clock: Clock };
export type TaskResult = { kind: 'grid'; rows: Row[] } | { kind: 'scaling'; row: ScalingRow };

/** Milliseconds from the chosen clock: performance.now, or this process's CPU time. */
export function clockOf(clock: Clock): () => number {
  if (clock === 'wall') return () => performance.now();
  return () => {
    const u = process.cpuUsage();
    return (u.user + u.system) / 1000;
  };
}

/** Runs `tasks` on `jobs` worker threads; results in task order. */
export function runJobs(
  tasks: readonly Task[],
  jobs: number,
  onDone?: (done: number, total: number) => void,
): Promise<TaskResult[]> {
  const results: TaskResult[] = new Array<TaskResult>(tasks.length);
  let next = 0;
  let done = 0;
  return new Promise((resolve, reject) => {
    if (tasks.length === 0) {
      resolve([]);
      return;
    }
    const count = Math.min(jobs, tasks.length);
    let alive = count;
    for (let w = 0; w < count; w++) {
      // A worker thread does not inherit tsx's loader: register it, then load the worker module.
      const api = JSON.stringify(import.meta.resolve('tsx/esm/api'));
      const file = JSON.stringify(new URL('./benchWorker.ts', import.meta.url).href);
      const worker = new Worker(
        `import(${api}).then((tsx) => { tsx.register(); return import(${file}); });`,
        { eval: true },
      );
      const feed = () => {
        if (next >= tasks.length) {
          void worker.terminate();
          alive--;
          if (alive === 0) resolve(results);
          return;
        }
        const k = next++;
        worker.once('message', (r: TaskResult) => {
          results[k] = r;
          onDone?.(++done, tasks.length);
          feed();
        });
        worker.postMessage(tasks[k]);
      };
      worker.on('error', reject);
      feed();
    }
  });
}
