/**
 * How the lab page shares a grid between several workers, and how long a grid will take.
 * DOM-free, so node tests can check that the split gives exactly the rows of one worker.
 *
 * A grid is scene × speed × dt × method. runGrid solves one exact reference per (scene, speed)
 * and reuses it for every dt and method, so the grid is cut into one job per (scene, speed):
 * each job is itself a GridPlan with a single scene and speed, and no reference is solved twice.
 * Every case is computed from its own inputs only (the scenes are seeded, the methods are
 * deterministic), so which worker runs a job cannot change its rows; only the timings differ.
 */
import type { GridPlan } from '../../lab/plans';

/** One job per (scene, speed) of `plan`, in the plan's order. */
export function splitPlan(plan: GridPlan): GridPlan[] {
  const jobs: GridPlan[] = [];
  for (const scene of plan.scenes) {
    for (const speed of plan.speeds) jobs.push({ ...plan, scenes: [scene], speeds: [speed] });
  }
  return jobs;
}

/** The number of cases in a plan. */
export function caseCount(plan: GridPlan): number {
  return plan.scenes.length * plan.speeds.length * plan.dts.length * plan.methods.length;
}

/** How many workers to start: the cores the browser reports, within [1, min(jobs, cap)]. */
export function workerCount(
  hardwareConcurrency: number | undefined,
  jobs: number,
  cap = 8,
): number {
  const cores =
    typeof hardwareConcurrency === 'number' && Number.isFinite(hardwareConcurrency)
      ? Math.floor(hardwareConcurrency)
      : 1;
  return Math.max(1, Math.min(cores, jobs, cap));
}

/** A measured run of one kind of grid: how long it took for how many cases on how many workers. */
export type MeasuredRate = Readonly<{ seconds: number; cases: number; workers: number }>;

/**
 * The time a grid of `cases` cases should take on `workers` workers, from a measured run of the
 * same kind of grid (same repeats and scene lengths): seconds per case per worker, scaled. More
 * workers than cores do not help, so `workers` should already be capped by the caller.
 */
export function estimateSeconds(rate: MeasuredRate, cases: number, workers: number): number {
  const perCaseWorkerSeconds = (rate.seconds * Math.max(1, rate.workers)) / Math.max(1, rate.cases);
  return (perCaseWorkerSeconds * cases) / Math.max(1, workers);
}

/** Reads a saved MeasuredRate, or undefined when it is not one (corrupt storage is ignored). */
export function parseRate(raw: unknown): MeasuredRate | undefined {
  if (typeof raw !== 'object' || raw === null) return undefined;
  const r = raw as Record<string, unknown>;
  const ok = (x: unknown, min: number): x is number =>
    typeof x === 'number' && Number.isFinite(x) && x >= min;
  if (!ok(r.seconds, 0) || !ok(r.cases, 1) || !ok(r.workers, 1)) return undefined;
  if (r.seconds > 7 * 24 * 3600 || r.workers > 256) return undefined;
  return { seconds: r.seconds, cases: r.cases, workers: r.workers };
}
