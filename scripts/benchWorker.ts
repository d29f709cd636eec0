/** One bench worker thread (scripts/benchJobs.ts): runs each task it is sent and replies. */
import { parentPort } from 'node:worker_threads';
import { runGrid } from '../src/lab/run';
import { measureScalingCase } from '../src/lab/scaling';
import { clockOf, type Task, type TaskResult } from './benchJobs';

parentPort?.on('message', (task: Task) => {
  void (async () => {
    const now = clockOf(task.clock);
    let reply: TaskResult;
    if (task.kind === 'grid') {
      reply = { kind: 'grid', rows: (await runGrid(task.plan, { now })).rows };
    } else {
      reply = { kind: 'scaling', row: measureScalingCase(task.case, now) };
    }
    parentPort?.postMessage(reply);
  })();
});
