/**
 * The lab page's probe of this machine's speed: four short cases, timed in each of the page's own
 * workers through runGrid, the path every grid takes (the warm-up of every method, the clock's
 * resolution, the exact reference, the metrics run and the timed repeats), so the machine's
 * load is in it as it is in a run. Its first runs compile; the runs after them time warm code.
 * src/app/lab/estimates.ts turns the runs into the page's unit of work (probeUnitMs). Clock-
 * injected: node measures the same probe.
 */
import { runGrid } from './run';
import { QUICK_PLAN, type GridPlan } from './plans';

/**
 * The probe's cases: four of Ricochet's own methods (a step, a push-out, sub-steps, the sweep)
 * on the paper wall at 1000 r/s for a quarter of its length; 1000 r/s is in none of the page's
 * grids, so the reference the probe caches never serves a run. All twelve built-in methods
 * made each run 1 to 3.5 s and the probe 12 to 27 s in Chromium at load 16 to 26 (four
 * methods: 0.15 to 0.9 s a run, 2.5 to 5.5 s in all at load 12 to 15).
 */
export const PROBE_PLAN: GridPlan = {
  ...QUICK_PLAN,
  scenes: ['paper-wall'],
  methods: ['discrete', 'pushout', 'substep-4', 'swept'],
  speeds: [1000],
  durationScale: 0.25,
};

/**
 * The probe's runs in each worker; the first PROBE_WARMUP_RUNS compile (in node, CPU time:
 * about 140, 70 and 80 ms, then 27 to 39 ms each), the rest time warm code.
 */
export const PROBE_RUNS = 6;
export const PROBE_WARMUP_RUNS = 3;

/** One worker's probe: its compiling runs' and its timed runs' times (ms), each in order. */
export type ProbeTimes = Readonly<{ compileMs: readonly number[]; timedMs: readonly number[] }>;

/** PROBE_PLAN through runGrid PROBE_RUNS times, each run timed whole. */
export async function probe(now: () => number): Promise<ProbeTimes> {
  const runsMs: number[] = [];
  for (let k = 0; k < PROBE_RUNS; k++) {
    const t0 = now();
    await runGrid(PROBE_PLAN, { now });
    runsMs.push(now() - t0);
  }
  return {
    compileMs: runsMs.slice(0, PROBE_WARMUP_RUNS),
    timedMs: runsMs.slice(PROBE_WARMUP_RUNS),
  };
}
