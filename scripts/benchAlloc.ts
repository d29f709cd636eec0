/**
 * Bytes allocated on the JavaScript heap while `f` runs: the growth of the used heap plus what
 * every garbage collection in between freed (v8.GCProfiler reports each one's used size before
 * and after). Exact for the heap (an engine's WebAssembly memory is not in it). The measure of
 * the gas table's bytes per contact (benchGas.ts) and of tests/physics/allocation.test.ts.
 */
import { GCProfiler } from 'node:v8';

export function allocatedBy(f: () => void): number {
  const profiler = new GCProfiler();
  profiler.start();
  const u0 = process.memoryUsage().heapUsed;
  f();
  const u1 = process.memoryUsage().heapUsed;
  let freed = 0;
  for (const gc of profiler.stop().statistics) {
    freed += gc.beforeGC.heapStatistics.usedHeapSize - gc.afterGC.heapStatistics.usedHeapSize;
  }
  return u1 - u0 + freed;
}
