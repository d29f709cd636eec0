/**
 * Timing a lab case with a clock of any resolution: runs are batched until one
 * measured span covers many ticks, so a 0.1 ms browser clock measures a 30 µs run as well as
 * node's microsecond clock does, without repeating it thousands of times. Clock-injected and
 * DOM-free: the bench (node) and the lab's workers call the same code.
 */
import type { Simulation } from './simulation';
import type { GridPlan } from './plans';

function median(xs: number[]): number {
  const s = xs.slice().sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

/** What timeRuns needs of a simulation: steps, and letting go of it. */
export type Timeable = Pick<Simulation, 'step' | 'dispose'>;

/** Most fresh simulations timed in one batch (they all exist at once, so memory bounds this). */
export const MAX_BATCH = 1024;

/** A timed batch must span at least this many ticks of the clock (±1 tick is ±5 %). */
export const MIN_TICKS = 20;

/**
 * Milliseconds taken by `runs` fresh runs of `steps` steps of dt, measured once around the whole
 * batch: the simulations are created first and disposed after, so neither is timed.
 */
function timeBatch(
  create: () => Timeable,
  runs: number,
  steps: number,
  dt: number,
  now: () => number,
): number {
  const sims: Timeable[] = [];
  try {
    for (let i = 0; i < runs; i++) sims.push(create());
    const t0 = now();
    for (const sim of sims) for (let k = 0; k < steps; k++) sim.step(dt);
    return now() - t0;
  } finally {
    for (const sim of sims) sim.dispose();
  }
}

/**
 * The smallest step between two distinct readings of `now` (ms): 0.1 ms for performance.now()
 * in a browser page or worker without cross-origin isolation (Chromium, measured: readings move
 * in 0.1 ms steps), about 1 µs in node. Reads at most `maxReads` times; a clock that never moves
 * in that time is taken as 1 ms.
 */
export function clockResolution(now: () => number, maxReads = 200_000): number {
  let best = Infinity;
  let changes = 0;
  let last = now();
  for (let i = 0; i < maxReads && changes < 5; i++) {
    const t = now();
    if (t !== last) {
      best = Math.min(best, t - last);
      changes++;
      last = t;
    }
  }
  return Number.isFinite(best) && best > 0 ? best : 1;
}

/**
 * The median time of one run (ms). Timing each run on its own fails with a coarse clock: with a
 * 0.1 ms clock a 30 µs run reads 0 or 0.1 ms, so a case that read 0 would be repeated 1000 times
 * per sample while one that read 0.1 ms got 10 runs and a ±50 % figure. So runs are batched:
 * the batch grows until one measured span lasts at least `minSpanMs`
 * (≥ MIN_TICKS ticks of the clock); the first `repeats` batches that do are the samples, and
 * the first run is the warm-up. `minSpanMs` 0 times single runs (tests with fake clocks).
 */
export function timeRuns(
  create: () => Timeable,
  steps: number,
  dt: number,
  repeats: number,
  minSpanMs: number,
  now: () => number,
): { msPerRun: number; runsPerSample: number } {
  let runs = 1;
  let span = timeBatch(create, runs, steps, dt, now); // the warm-up: never a sample
  const samples: number[] = [];
  while (samples.length < Math.max(1, repeats)) {
    if (span < minSpanMs && runs < MAX_BATCH) {
      // Aim 1.2× past the target from the rate seen (a span of 0 says only "much faster": × 8).
      const next = span > 0 ? Math.ceil((runs * 1.2 * minSpanMs) / span) : runs * 8;
      runs = Math.min(MAX_BATCH, Math.max(runs * 2, next));
    }
    span = timeBatch(create, runs, steps, dt, now);
    // A batch long enough (or as big as allowed) is a sample; a short one only sizes the next.
    if (span >= minSpanMs || runs >= MAX_BATCH) samples.push(span / runs);
  }
  return { msPerRun: median(samples), runsPerSample: runs };
}

/** The span a timed batch must reach: the plan's minimum, and at least MIN_TICKS clock ticks. */
export function minSpanFor(plan: Pick<GridPlan, 'minRepeatMs'>, resolutionMs: number): number {
  return plan.minRepeatMs > 0 ? Math.max(plan.minRepeatMs, MIN_TICKS * resolutionMs) : 0;
}
