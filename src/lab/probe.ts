/**
 * The lab page's probe of this machine's speed: four short cases, timed in each of the page's own
 * workers through runGrid, the path every grid takes (the warm-up of every method, the clock's
 * resolution, the exact reference, the metrics run and the timed repeats), so the compiler's
 * warm-up and the machine's load are in it as they are in a run. src/app/lab/estimates.ts
 * gives each grid's work in units of the probe's warm time. Clock-injected: node measures the
 * same probe for that table.
 */
import { runGrid } from './run';
import { QUICK_PLAN, type GridPlan } from './plans';

/**
 * The probe's cases: four of Ricochet's own methods (a step, a push-out, sub-steps, the sweep)
 * on the paper wall at 1000 r/s for a quarter of its length, about a tenth of a Try-it job;
 * 1000 r/s is in none of the page's grids, so the reference the probe caches never serves a run.
 */
export const PROBE_PLAN: GridPlan = {
  ...QUICK_PLAN,
  scenes: ['paper-wall'],
  methods: ['discrete', 'pushout', 'substep-4', 'swept'],
  speeds: [1000],
  durationScale: 0.25,
};

/**
 * The probe's runs: the first three warm the compiler up (in node, CPU time: about 270, 140 and
 * 90 ms, then 42 to 48 ms for each run after them), the last PROBE_WARM_RUNS are its time.
 */
export const PROBE_RUNS = 6;
export const PROBE_WARM_RUNS = 3;

/**
 * PROBE_PLAN through runGrid PROBE_RUNS times, each timed whole (ms): the first run (cold) and
 * the last PROBE_WARM_RUNS (warm).
 */
export async function probe(now: () => number): Promise<{ coldMs: number; warmMs: number[] }> {
  const times: number[] = [];
  for (let k = 0; k < PROBE_RUNS; k++) {
    const t0 = now();
    await runGrid(PROBE_PLAN, { now });
    times.push(now() - t0);
  }
  return { coldMs: times[0]!, warmMs: times.slice(PROBE_RUNS - PROBE_WARM_RUNS) };
}
