/**
 * How long a grid should take on this page's workers before it has run, from measurement.
 *
 * The unit is the probe (src/lab/probe.ts): a few short cases run six times in each of the
 * page's own workers, timed from asking for it to the last worker's answer, so the workers'
 * start-up, the compiler's warm-up and the machine's load are in it as they are in a run. A
 * grid's jobs (one per scene and speed, jobs.ts) have a measured work in probe units
 * (JOB_WORK); a grid's time is its jobs laid out on the workers as the pool deals them (the
 * next job to the first worker free) at this page's probe time, plus the probe itself when the
 * run would have to wait for it. The probe and the run are timed on the same machine under the
 * same load, so a busy machine lengthens both: the ratio holds where an absolute figure would not
 * (the short warm runs alone do not: at load 14 to 20 their median ranged 290 to 990 ms while
 * the Try-it runs took 3.9 to 5.7 s).
 *
 * Until the workers have run the probe (they start when the student comes to the experiment's
 * controls, so the page's first download stays small), the page-thread calibration (src/lab/calibrate.ts, advanceBall
 * steps per second) stands in for it through PROBE_STEPS. During a run, the time left comes
 * from the work done so far (workLeftSeconds). DOM-free.
 */
import { BUILT_IN_METHODS } from '../../lab/names';
import type { GridPlan } from '../../lab/plans';
import type { SceneId } from '../../lab/scenes';
import { splitPlan } from './jobs';

/**
 * Each scene's two Try-it jobs (30 and 3000 r/s, the 12 built-in methods, half-length scenes as
 * in Quick) in probe units: the job's time (its last case's arrival) over the probe's, in
 * Chromium on two workers, the probe and the job each on both workers at once, each scene on a
 * fresh page (the mean of two at load 14 to 22 on the 2-core machine, which differed by up to
 * 50 %; grazing and pool-break once), then × 0.8: there the probe started after the page had
 * settled, while a student (and tests/e2e/lab-estimate.test.ts) comes to the controls at once,
 * and five such runs of Try it took 0.64 to 0.93 (mean 0.75) of the unscaled figure. The paper
 * wall's pair, then × 0.89: in three whole `npm test` runs (load 9.6 to 13.8, two files at a
 * time) its nine Try-it runs took 0.75 to 1.15 (mean 0.89) of the estimate, Quick 0.95 to 1.03.
 */
export const JOB_WORK: Readonly<Record<SceneId, readonly [slow: number, fast: number]>> = {
  pong: [0.45, 0.54],
  'bounce-house': [0.4, 0.56],
  'paper-wall': [0.55, 0.54],
  'wedge-5': [0.62, 0.8],
  'wedge-15': [0.49, 0.63],
  'wedge-30': [0.5, 0.55],
  grazing: [0.46, 0.51],
  'pool-break': [0.69, 1.18],
};

/**
 * Maps' work over the Try-it grid's, per scene (node, CPU seconds, maps ÷ Try it): pong 3.9 and
 * 2.2 in two runs (3 kept), paper-wall 5.7, pool-break 23.4 (60000 r/s breaks make the exact
 * truth slow); the other single-ball scenes are not measured and take paper-wall's.
 */
export const MAPS_OVER_SCENE: Readonly<Record<SceneId, number>> = {
  pong: 3,
  'bounce-house': 5.7,
  'paper-wall': 5.7,
  'wedge-5': 5.7,
  'wedge-15': 5.7,
  'wedge-30': 5.7,
  grazing: 5.7,
  'pool-break': 23.4,
};

/**
 * Full's work over the sum of every scene's Maps work: derived (7 speeds against 5, scenes twice
 * as long, 7 timed batches against 3), 5.04; checked on pong alone, where Full took 31.9 CPU s
 * against Maps' 5.77 (5.5). Full is not measured whole (about an hour), so it is shown as rough.
 */
export const FULL_OVER_MAPS = (7 / 5) * 2 * ((7 + 2) / (3 + 2));

/**
 * advanceBall steps of the page-thread calibration per probe: the probe's time × the
 * calibration's rate on the same page loads as JOB_WORK, 0.1 to 2.5 million (median 0.6): the
 * calibration, 0.2 s of one chunk size on a page still compiling, is a rough stand-in.
 */
export const PROBE_STEPS = 6e5;

export type GridKindOf = 'scene' | 'quick' | 'maps' | 'full';

/**
 * This page's speed: the probe's time in ms, and the time a run would still wait before its
 * first job (the probe itself, until the workers have answered it; then 0).
 */
export type MachineSpeed = Readonly<{ unitMs: number; startMs: number }>;

/** The speed the probe measured (its time, ms); the workers are warm, so no wait. */
export function probeSpeed(readyMs: number): MachineSpeed | null {
  return readyMs > 0 && Number.isFinite(readyMs) ? { unitMs: readyMs, startMs: 0 } : null;
}

/** The speed the page-thread calibration stands for; a run would first wait for the probe. */
export function calibrationSpeed(stepsPerSecond: number): MachineSpeed | null {
  if (!(stepsPerSecond > 0) || !Number.isFinite(stepsPerSecond)) return null;
  const unitMs = (PROBE_STEPS / stepsPerSecond) * 1000;
  return { unitMs, startMs: unitMs };
}

/**
 * The work of each job of a grid of `kind`, in probe units, in the order the pool deals them.
 * Try it and Quick are JOB_WORK's jobs; Maps and Full share a scene's scaled Try-it work
 * evenly between its speeds. Methods beyond the built-in twelve (the engines compiled to
 * WebAssembly) scale a job by its case count, which is rough: their cost is not in the table.
 */
export function jobWorks(kind: GridKindOf, plan: GridPlan): number[] {
  const methods = plan.methods.length / BUILT_IN_METHODS.length;
  return splitPlan(plan).map((job) => {
    const scene = job.scenes[0]!;
    const [slow, fast] = JOB_WORK[scene];
    if (kind === 'scene' || kind === 'quick') return (job.speeds[0]! < 300 ? slow : fast) * methods;
    const maps = ((slow + fast) * MAPS_OVER_SCENE[scene]) / plan.speeds.length;
    return maps * (kind === 'full' ? FULL_OVER_MAPS : 1) * methods;
  });
}

/**
 * Each case's share of the grid's work, keyed by its job (`scene@speed`): a job's work split
 * evenly between its cases, for the time left during a run.
 */
export function caseWorks(kind: GridKindOf, plan: GridPlan): Map<string, number> {
  const works = jobWorks(kind, plan);
  const cases = plan.dts.length * plan.methods.length;
  return new Map(
    splitPlan(plan).map((job, k) => [`${job.scenes[0]}@${job.speeds[0]}`, works[k]! / cases]),
  );
}

/**
 * A worker's later jobs over its first: JOB_WORK is a just-probed worker's first job, which
 * still compiles most of the twelve methods; the jobs after it in the same worker ran at 0.55
 * to 0.63 of that at load 3 (paper-wall's two jobs inside Quick against its Try-it run), but
 * with 0.6 Quick took 1.15 and 1.26 of its estimate at load 18 to 26, so 0.7.
 */
export const LATER_JOB = 0.7;

/**
 * The time `durations` take on `workers` workers dealt as the pool deals them: each job, in
 * order, to the worker that is free first (jobs.ts splitPlan's order; workerPool.ts dispatch),
 * each worker's jobs after its first at `later` of their duration.
 */
export function makespan(durations: readonly number[], workers: number, later = 1): number {
  const free = new Array<number>(Math.max(1, Math.floor(workers) || 1)).fill(0);
  const jobs = free.map(() => 0);
  for (const d of durations) {
    let k = 0;
    for (let i = 1; i < free.length; i++) if (free[i]! < free[k]!) k = i;
    free[k]! += jobs[k]! > 0 ? d * later : d;
    jobs[k]!++;
  }
  return Math.max(...free);
}

/** Seconds the grid of `kind` should take here, from a start like now, at `speed`. */
export function gridSeconds(
  kind: GridKindOf,
  plan: GridPlan,
  speed: MachineSpeed,
  workers: number,
): number {
  const ms = makespan(jobWorks(kind, plan), workers, LATER_JOB) * speed.unitMs;
  return (speed.startMs + ms) / 1000;
}

/**
 * Seconds left in a run, from the work done so far: the elapsed time per unit of work done,
 * times the work left. Null until `minCases` cases are in, or while no time has passed.
 */
export function workLeftSeconds(
  elapsedSeconds: number,
  doneWork: number,
  totalWork: number,
  doneCases: number,
  minCases = 3,
): number | null {
  if (doneWork >= totalWork) return 0;
  if (doneCases < minCases || !(elapsedSeconds > 0) || !(doneWork > 0)) return null;
  return (elapsedSeconds / doneWork) * (totalWork - doneWork);
}
