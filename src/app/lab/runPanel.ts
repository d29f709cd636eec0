/**
 * The experiment controls: which grid, Run and Cancel, the progress bar, and honest time
 * estimates. Each grid's option says how many cases it has and how long it should take here,
 * and where that figure comes from: the last finished run of that grid (and scene) in this
 * browser (saved), or else the probe timed in the page's own workers (estimates.ts); until the
 * probe has answered, no figure (the page-thread calibration spreads tenfold and more on a busy
 * machine, and ran 1.7-3.7x high even on a quiet one), save the calibration's where the probe
 * failed.
 * During a run the time left comes from the work done so far.
 */
import { BUILT_IN_METHODS, type MethodName } from '../../lab/names';
import type { GridPlan } from '../../lab/plans';
import { FULL_PLAN, mapsPlan, QUICK_PLAN } from '../../lab/plans';
import type { SceneId } from '../../lab/scenes';
import { loadSettings, saveSettings, settingsKey } from '../storage';
import {
  calibrationSpeed,
  gridSeconds,
  jobKeys,
  jobWorks,
  probeSpeed,
  timeLeftSeconds,
  type JobProgress,
  type MachineSpeed,
  type ProbeRuns,
} from './estimates';
import { durationLabel } from './format';
import { caseCount, estimateSeconds, parseRate, type MeasuredRate } from './jobs';
import type { CalibrationResult } from '../../lab/calibrate';

export const GRID_KINDS = ['scene', 'quick', 'maps', 'full'] as const;
export type GridKind = (typeof GRID_KINDS)[number];

/**
 * The plan of each grid kind; `scene` and `maps` cover the selected scene only. `methods`: the
 * page's choice (engineChoice.ts); by default the built-in methods, no engine to download.
 */
export function planFor(
  kind: GridKind,
  scene: SceneId,
  methods: readonly MethodName[] = BUILT_IN_METHODS,
): GridPlan {
  const base =
    kind === 'scene'
      ? { ...QUICK_PLAN, scenes: [scene] }
      : kind === 'maps'
        ? mapsPlan(scene)
        : kind === 'full'
          ? FULL_PLAN
          : QUICK_PLAN;
  return { ...base, methods };
}

const NAMES: Record<GridKind, string> = {
  scene: 'Try it: this scene, 2 speeds, 1 step',
  quick: 'Quick: every scene, 2 speeds, 1 step',
  maps: 'Maps: this scene, 5 speeds × 4 steps',
  full: 'Full: every scene and cell',
};

/** Saved rates: `quick`, `full`, or `scene:ID` / `maps:ID` (their cost depends on the scene). */
type Rates = Readonly<Record<string, MeasuredRate>>;

const KEY = settingsKey('lab');
const VERSION = 2; // 1 kept one rate per kind, for whichever scene was run: dropped

/** The saved-rate key of a grid: the scene's own for the one-scene grids. */
export function rateKey(kind: GridKind, scene: SceneId): string {
  return kind === 'scene' || kind === 'maps' ? `${kind}:${scene}` : kind;
}

function validateRates(raw: unknown): Rates | undefined {
  if (typeof raw !== 'object' || raw === null || Array.isArray(raw)) return undefined;
  const out: Record<string, MeasuredRate> = {};
  for (const [k, v] of Object.entries(raw as Record<string, unknown>)) {
    if (!/^(quick|full|(scene|maps):[a-z0-9-]{1,40})$/.test(k)) continue;
    const r = parseRate(v);
    if (r) out[k] = r;
  }
  return out;
}

/** Where an estimate comes from. */
export type EstimateSource = 'last run' | 'probe' | 'calibration' | 'none';

export class RunPanel {
  private rates: Rates;
  private calibration: CalibrationResult | null = null;
  private probe: MachineSpeed | null = null;
  /** The probe has been asked for (the workers are being timed), and whether it gave no time. */
  private probing = false;
  private probeFailed = false;
  private startedAt = 0;
  private runKey = '';
  /** The run's jobs as they stand, and the workers' busy time so far (for the time left). */
  private runJobs = new Map<string, JobProgress>();
  private busy = { seconds: 0, at: 0, jobsLeft: 0 };
  readonly notice: string | undefined;
  /** The methods a run covers (the page's engine choice); the case counts follow it. */
  methods: readonly MethodName[] = BUILT_IN_METHODS;

  constructor(
    private readonly select: HTMLSelectElement,
    private readonly progress: HTMLProgressElement,
    private readonly text: HTMLElement,
    private readonly workers: number,
    /** A visible line saying the chosen grid's estimate (a phone cuts the option's text). */
    private readonly estimateLine: HTMLElement | null = null,
    private readonly now: () => number = () => performance.now(),
  ) {
    const loaded = loadSettings<Rates>(KEY, VERSION, validateRates, {});
    this.rates = loaded.value;
    this.notice = loaded.notice;
  }

  get kind(): GridKind {
    return this.select.value as GridKind;
  }

  /** The page-thread calibration's result: the figure should the probe fail. */
  setCalibration(c: CalibrationResult | null): void {
    this.calibration = c;
  }

  /** The probe has been asked for: the options say the machine is being timed. */
  setProbing(): void {
    this.probing = true;
  }

  /**
   * The probe's runs in each of the page's workers, ms (workerPool.ts PoolProbe). A reply with
   * no usable time, before any good one, counts as a failed probe (see setProbeFailed).
   */
  setProbe(probe: ProbeRuns): void {
    this.probe = probeSpeed(probe) ?? this.probe;
    if (!this.probe) this.probeFailed = true;
  }

  /** The probe could not time the workers: the calibration's figure, if any, stands in. */
  setProbeFailed(): void {
    this.probeFailed = true;
  }

  /** Seconds the grid of `kind` should take on this page's workers, and where that comes from. */
  estimate(kind: GridKind, scene: SceneId): { seconds: number | null; source: EstimateSource } {
    const plan = planFor(kind, scene, this.methods);
    const saved = this.rates[rateKey(kind, scene)];
    if (saved) {
      return { seconds: estimateSeconds(saved, caseCount(plan), this.workers), source: 'last run' };
    }
    const c = this.calibration;
    const fromCalibration = c ? calibrationSpeed(c.stepsPerSecond) : null;
    const speed = this.probe ?? (this.probeFailed ? fromCalibration : null);
    if (!speed) return { seconds: null, source: 'none' };
    return {
      seconds: gridSeconds(kind, plan, speed, this.workers),
      source: this.probe ? 'probe' : 'calibration',
    };
  }

  /** Rewrites each option: name, case count, time estimate and its source. */
  label(scene: SceneId): void {
    for (const opt of Array.from(this.select.options)) {
      const kind = opt.value as GridKind;
      if (!GRID_KINDS.includes(kind)) continue;
      const n = caseCount(planFor(kind, scene, this.methods));
      const e = this.estimate(kind, scene);
      const time =
        e.seconds === null
          ? this.probeFailed
            ? 'time unknown'
            : this.probing
              ? 'timing this machine…'
              : 'timed when you use the controls'
          : e.source === 'last run'
            ? `${durationLabel(e.seconds)}, as last time here`
            : `${kind === 'full' ? durationLabel(e.seconds).replace(/^(about )?/, 'roughly ') : durationLabel(e.seconds)}, from a test run here`;
      opt.textContent = `${NAMES[kind]} (${n} cases, ${time})`;
      if (opt.selected && this.estimateLine) {
        this.estimateLine.textContent = `This experiment: ${n} cases, ${time}.`;
      }
      opt.dataset.estimate = e.seconds === null ? '' : String(e.seconds);
      opt.dataset.source = e.source;
    }
  }

  start(total: number, scene: SceneId): void {
    this.runKey = rateKey(this.kind, scene);
    const plan = planFor(this.kind, scene, this.methods);
    const keys = jobKeys(plan);
    const works = jobWorks(this.kind, plan);
    const cases = total / Math.max(1, keys.length);
    this.runJobs = new Map(keys.map((k, i) => [k, { work: works[i]!, cases, done: 0 }]));
    this.startedAt = this.now();
    this.busy = { seconds: 0, at: this.startedAt, jobsLeft: keys.length };
    this.progress.value = 0;
    this.progress.max = Math.max(1, total);
    this.text.textContent = `Starting ${this.workers} worker${this.workers === 1 ? '' : 's'}…`;
  }

  /**
   * A case of the run is in: `job` is its `scene@speed`. Until then every worker with a job
   * left to take was busy: min(workers, jobs not finished) of them.
   */
  step(done: number, total: number, what: string, job = ''): void {
    this.progress.max = total;
    this.progress.value = done;
    const t = this.now();
    const b = this.busy;
    b.seconds += (Math.max(0, t - b.at) / 1000) * Math.min(this.workers, b.jobsLeft);
    b.at = t;
    const j = this.runJobs.get(job);
    if (j && j.done < j.cases && ++j.done >= j.cases) b.jobsLeft--;
    const left =
      done >= total ? 0 : timeLeftSeconds(b.seconds, [...this.runJobs.values()], this.workers);
    this.text.textContent =
      `${done} / ${total} cases (${what})` + (left === null ? '' : `, ${durationLabel(left)} left`);
  }

  /** Ends a run; a finished run's time is saved as this browser's rate for the grid. */
  end(state: 'done' | 'cancelled' | 'failed', count: number, scene: SceneId): void {
    const seconds = (this.now() - this.startedAt) / 1000;
    if (state === 'done') {
      this.rates = {
        ...this.rates,
        [this.runKey]: { seconds, cases: count, workers: this.workers },
      };
      saveSettings(KEY, VERSION, this.rates);
      this.label(scene);
      this.text.textContent = `Done: ${count} cases in ${durationLabel(seconds)}, timed in this browser on ${this.workers} worker${this.workers === 1 ? '' : 's'}.`;
    } else if (state === 'cancelled') {
      this.text.textContent = `Cancelled after ${count} cases; they stay on the page.`;
    } else {
      this.text.textContent = 'Stopped by an error.';
    }
  }
}
