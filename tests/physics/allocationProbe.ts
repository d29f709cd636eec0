/**
 * Run by allocation.test.ts in a fresh node process (`node --import tsx`): a gas of N discs
 * stepped by a BallWorld, then the fewest bytes allocated per contact over a few windows of
 * steady state, measured as the bench does (scripts/benchGas.ts allocatedBy), printed as JSON.
 * A process of its own, because the test files of the unit project share one worker: the
 * others leave their garbage and their type feedback in it, and either can swamp a window.
 */
import { GCProfiler } from 'node:v8';
import { createBallWorld } from '../../src/physics/index';
import { gasScene } from '../../src/lab/scaling';

const n = Number(process.argv[2] ?? 1000);
const scene = gasScene(n, 1, 0.3);
const world = createBallWorld(scene.balls, scene.walls, { hits: false });
const STEPS = 30;
const run = (): number => {
  let contacts = 0;
  for (let k = 0; k < STEPS; k++) contacts += world.step(1 / 60).contacts;
  return contacts;
};
for (let k = 0; k < 20; k++) run();
let best = Infinity;
for (let w = 0; w < 8; w++) {
  const profiler = new GCProfiler();
  profiler.start();
  const u0 = process.memoryUsage().heapUsed;
  const contacts = run();
  const u1 = process.memoryUsage().heapUsed;
  let freed = 0;
  for (const gc of profiler.stop().statistics) {
    freed += gc.beforeGC.heapStatistics.usedHeapSize - gc.afterGC.heapStatistics.usedHeapSize;
  }
  best = Math.min(best, (u1 - u0 + freed) / contacts);
}
process.stdout.write(`${JSON.stringify({ n, bytesPerContact: best })}\n`);
