/**
 * How long a grid should take on this page's workers before it has run, from measurement.
 *
 * The unit is the probe (src/lab/probe.ts): a few short cases run six times in each of the
 * page's own workers; the mean time of a run is the unit (probeUnitMs), the time this page's
 * workers take for a fixed piece of work under the load there is now. The workers' start-up (creating them, fetching and compiling their
 * script) is timed apart from it (workerPool.ts PoolProbe) and is not work: a run after the
 * probe finds the workers started. A grid's jobs (one per scene and speed, jobs.ts) have a
 * measured work in probe units (JOB_WORK); a grid's time is its jobs laid out on the workers
 * as the pool deals them (the next job to the first worker free) at this page's unit, plus
 * the probe itself when the run would have to wait for it. The probe and the run are timed on
 * the same machine under the same load, so a busy machine lengthens both; a load that changes
 * between the probe and the run is in neither, so on a shared machine one page's run can be a
 * third or more off its estimate (docs/lab.md gives the measured spread).
 *
 * The workers run the probe when the student comes to the experiment's controls (so the page's
 * first download stays small); no figure is shown before it answers. Should the probe fail, the
 * page-thread calibration (src/lab/calibrate.ts, advanceBall steps per second) stands in for it
 * through PROBE_STEPS.
 * During a run, the time left comes from the run's own jobs so far (timeLeftSeconds). DOM-free.
 */
import { BUILT_IN_METHODS } from '../../lab/names';
import type { GridPlan } from '../../lab/plans';
import type { SceneId } from '../../lab/scenes';
import { splitPlan } from './jobs';

/**
 * Each scene's two Try-it jobs (30 and 3000 r/s, the 12 built-in methods, half-length scenes as
 * in Quick) in probe units, as a just-probed worker's first job: scripts/measureJobWork.ts, 22
 * fresh pages in Chromium on the 2-core machine at load 12 to 17 (Quick 9 times, Try it on the
 * paper wall 9 and on wedge-15 4), each job's time from its worker taking it to its last case
 * over that page's probe unit, the median over pages (one page's figure is up to a third off
 * it). In Quick only pong's jobs are first jobs: the others are their later-job figure over
 * 0.81 (LATER_JOB's measure). Then × 1.08: a Try-it run ends with the slower of its two jobs,
 * which is slower than the slower job's median (those pages' runs took a median 1.06 of the
 * medians' estimate, 15 runs of tests/e2e/lab-estimate.test.ts at load 12 to 34 a mean 1.13).
 */
export const JOB_WORK: Readonly<Record<SceneId, readonly [slow: number, fast: number]>> = {
  pong: [3.84, 4.86],
  'bounce-house': [3.24, 5.77],
  'paper-wall': [3.8, 4.32],
  'wedge-5': [3.33, 5.24],
  'wedge-15': [4.57, 7.8],
  'wedge-30': [3.8, 4.2],
  grazing: [3.53, 2.95],
  'pool-break': [8.01, 10.61],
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
 * advanceBall steps of the page-thread calibration per probe unit: the unit × the calibration's
 * rate on the pages of JOB_WORK, median 2.7e5 (12 pages; 0.36e5 to 10e5 steps per second on
 * successive loads at load 13 to 17). The calibration, 0.2 s of one chunk size on a page still
 * compiling, is a rough stand-in until the probe answers.
 */
export const PROBE_STEPS = 2.7e5;

/**
 * The probe's whole wait in probe units, from asking for it to the last worker's answer (the
 * workers' start-up and the six runs), median 7.0 on the pages of JOB_WORK: what a run asked
 * for before the probe has answered waits first.
 */
export const PROBE_WAIT_UNITS = 7;

export type GridKindOf = 'scene' | 'quick' | 'maps' | 'full';

/**
 * This page's speed: the probe unit in ms, and the time a run would still wait before its
 * first job (the probe itself, until the workers have answered it; then 0).
 */
export type MachineSpeed = Readonly<{ unitMs: number; startMs: number }>;

/** One probe's runs in each worker (ms): its compiling runs, then its timed ones. */
export type ProbeRuns = Readonly<{
  compileMs: readonly (readonly number[])[];
  timedMs: readonly (readonly number[])[];
}>;

/**
 * The probe unit (ms): the mean time of a run of the probe, every run of every worker, the
 * compiling ones too; the workers' start-up is not in it (workerPool.ts times it apart). The
 * whole probe, not the median of its timed runs: the probe's seconds average the load better
 * than its last runs' fraction of a second. On 25 pages of tests/e2e/lab-estimate.test.ts at
 * load 9 to 26 the run over the estimate spread less so (log standard deviation, Try it 0.24
 * against 0.27, Quick 0.21 against 0.26), and likewise on the 22 pages of JOB_WORK. A worker
 * whose reply holds anything but positive finite times is left out; null when none is left.
 */
export function probeUnitMs(probe: ProbeRuns): number | null {
  const means: number[] = [];
  const compile = Array.isArray(probe?.compileMs) ? probe.compileMs : [];
  const timed = Array.isArray(probe?.timedMs) ? probe.timedMs : [];
  for (let w = 0; w < Math.max(compile.length, timed.length); w++) {
    // A worker's reply is a message: anything but arrays of times is no time.
    const runs: unknown[] = [compile[w], timed[w]].flatMap((r) => (Array.isArray(r) ? r : [NaN]));
    const ok = runs.every((t) => typeof t === 'number' && t > 0 && Number.isFinite(t));
    if (ok && runs.length > 0)
      means.push((runs as number[]).reduce((a, b) => a + b, 0) / runs.length);
  }
  return means.length > 0 ? means.reduce((a, b) => a + b, 0) / means.length : null;
}

/** The speed the probe measured (its workers' runs, ms); the workers are warm: no wait. */
export function probeSpeed(probe: ProbeRuns): MachineSpeed | null {
  const unitMs = probeUnitMs(probe);
  return unitMs === null ? null : { unitMs, startMs: 0 };
}

/** The speed the page-thread calibration stands for; a run would first wait for the probe. */
export function calibrationSpeed(stepsPerSecond: number): MachineSpeed | null {
  if (!(stepsPerSecond > 0) || !Number.isFinite(stepsPerSecond)) return null;
  const unitMs = (PROBE_STEPS / stepsPerSecond) * 1000;
  return { unitMs, startMs: unitMs * PROBE_WAIT_UNITS };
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

/** A job's name, `scene@speed`: what a run's progress (RunPanel.step) names its case's job by. */
export const jobKey = (scene: string, speed: number): string => `${scene}@${speed}`;

/** Each job of a grid by jobKey, in the order the pool deals them (jobs.ts splitPlan). */
export function jobKeys(plan: GridPlan): string[] {
  return splitPlan(plan).map((job) => jobKey(job.scenes[0]!, job.speeds[0]!));
}

/**
 * A worker's later jobs over its first: a just-probed worker's first job still compiles the
 * eight methods the probe does not run. The paper wall's jobs as later jobs in Quick over the
 * same jobs first in Try it (scripts/measureJobWork.ts, the pages of JOB_WORK): 0.94 and 0.68,
 * 0.81; over JOB_WORK's 1.08 (which is the end of a Try-it run, not of a later job), 0.75.
 */
export const LATER_JOB = 0.75;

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

/** One job of a run as it stands: its work (probe units), its cases, and how many are in. */
export type JobProgress = { readonly work: number; readonly cases: number; done: number };

/**
 * Seconds left in a run, from its own jobs so far: the work still to do in each job (its work
 * times the share of its cases not in), laid out on the workers as the pool deals it (the jobs
 * under way first, one to a worker, then the rest in order; makespan), at the cost this run has
 * shown: the workers' busy seconds over the work done. So a slow job done first does not
 * promise a quick end, and a lone last job on one worker is not shared between two. Null until
 * `minCases` cases are in, or while no time has passed.
 */
export function timeLeftSeconds(
  busyWorkerSeconds: number,
  jobs: readonly JobProgress[],
  workers: number,
  minCases = 3,
): number | null {
  let doneWork = 0;
  let doneCases = 0;
  const underWay: number[] = [];
  const waiting: number[] = [];
  for (const j of jobs) {
    const share = j.cases > 0 ? Math.min(1, Math.max(0, j.done / j.cases)) : 1;
    const work = Number.isFinite(j.work) && j.work > 0 ? j.work : 0;
    doneWork += work * share;
    doneCases += j.done;
    if (share >= 1) continue;
    (j.done > 0 ? underWay : waiting).push(work * (1 - share));
  }
  if (underWay.length + waiting.length === 0) return 0;
  if (doneCases < minCases || !(busyWorkerSeconds > 0) || !(doneWork > 0)) return null;
  const left = makespan([...underWay, ...waiting], workers) * (busyWorkerSeconds / doneWork);
  return Number.isFinite(left) ? left : null;
}
