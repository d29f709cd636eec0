/** One bench worker thread (scripts/benchJobs.ts): runs each task it is sent and replies. */
import { parentPort } from 'node:worker_threads';
import { loadEngines } from '../src/lab/engineLoad';
import { runGrid } from '../src/lab/run';
import { measureScalingCase } from '../src/lab/scaling';
import { clockOf, type Task, type TaskResult } from './benchJobs';
import { useNodeEngines } from './nodeEngines';

useNodeEngines();

parentPort?.on('message', (task: Task) => {
  void (async () => {
    const now = clockOf(task.clock);
    let reply: TaskResult;
    if (task.kind === 'grid') {
      reply = { kind: 'grid', rows: (await runGrid(task.plan, { now })).rows };
    } else {
      await loadEngines([task.case.method]);
      reply = { kind: 'scaling', row: measureScalingCase(task.case, now) };
    }
    parentPort?.postMessage(reply);
  })();
});
