/**
 * The experiment controls: which grid, Run and Cancel, the progress bar, and honest time
 * estimates. Each grid's option says how many cases it has and how long it should take here:
 * from the last run of that grid in this browser (saved), or else from a run measured on a
 * 2-core laptop in Chromium; during a run the time left comes from the rate measured so far.
 */
import type { GridPlan } from '../../lab/plans';
import { FULL_PLAN, mapsPlan, QUICK_PLAN } from '../../lab/plans';
import type { SceneId } from '../../lab/scenes';
import { loadSettings, saveSettings, settingsKey } from '../storage';
import { durationLabel } from './format';
import { caseCount, estimateSeconds, parseRate, secondsLeft, type MeasuredRate } from './jobs';

export const GRID_KINDS = ['scene', 'quick', 'maps', 'full'] as const;
export type GridKind = (typeof GRID_KINDS)[number];

/** The plan of each grid kind; `scene` and `maps` cover the selected scene only. */
export function planFor(kind: GridKind, scene: SceneId): GridPlan {
  if (kind === 'scene') return { ...QUICK_PLAN, scenes: [scene] };
  if (kind === 'maps') return mapsPlan(scene);
  if (kind === 'full') return FULL_PLAN;
  return QUICK_PLAN;
}

const NAMES: Record<GridKind, string> = {
  scene: 'Try it: this scene, 2 speeds, 1 step',
  quick: 'Quick: every scene, 2 speeds, 1 step',
  maps: 'Maps: this scene, 5 speeds × 4 steps',
  full: 'Full: every scene and cell',
};

/**
 * Rates measured in headless Chromium on a 2-core machine (load ≈ 2, two workers), used until
 * this browser has run a grid of that kind itself.
 */
export const MEASURED_RATES: Record<GridKind, MeasuredRate> = {
  scene: { seconds: 9, cases: 24, workers: 2 },
  quick: { seconds: 60, cases: 168, workers: 2 },
  maps: { seconds: 60, cases: 240, workers: 2 },
  full: { seconds: 3600, cases: 2688, workers: 2 },
};

type Rates = Partial<Record<GridKind, MeasuredRate>>;

const KEY = settingsKey('lab');
const VERSION = 1;

function validateRates(raw: unknown): Rates | undefined {
  if (typeof raw !== 'object' || raw === null) return undefined;
  const out: Rates = {};
  for (const k of GRID_KINDS) {
    const v = (raw as Record<string, unknown>)[k];
    if (v === undefined) continue;
    const r = parseRate(v);
    if (r) out[k] = r;
  }
  return out;
}

export class RunPanel {
  private rates: Rates;
  private startedAt = 0;
  readonly notice: string | undefined;

  constructor(
    private readonly select: HTMLSelectElement,
    private readonly progress: HTMLProgressElement,
    private readonly text: HTMLElement,
    private readonly workers: number,
    private readonly now: () => number = () => performance.now(),
  ) {
    const loaded = loadSettings<Rates>(KEY, VERSION, validateRates, {});
    this.rates = loaded.value;
    this.notice = loaded.notice;
  }

  get kind(): GridKind {
    return this.select.value as GridKind;
  }

  /** Seconds the grid of `kind` should take on this page's workers, and where the figure comes from. */
  estimate(kind: GridKind, scene: SceneId): { seconds: number; measuredHere: boolean } {
    const saved = this.rates[kind];
    const rate = saved ?? MEASURED_RATES[kind];
    return {
      seconds: estimateSeconds(rate, caseCount(planFor(kind, scene)), this.workers),
      measuredHere: !!saved,
    };
  }

  /** Rewrites each option: name, case count, time estimate. */
  label(scene: SceneId): void {
    for (const opt of Array.from(this.select.options)) {
      const kind = opt.value as GridKind;
      if (!GRID_KINDS.includes(kind)) continue;
      const n = caseCount(planFor(kind, scene));
      const e = this.estimate(kind, scene);
      const time = durationLabel(e.seconds);
      opt.textContent = `${NAMES[kind]} (${n} cases, ${time}${e.measuredHere ? ' here last time' : ''})`;
    }
  }

  start(total: number): void {
    this.startedAt = this.now();
    this.progress.value = 0;
    this.progress.max = Math.max(1, total);
    this.text.textContent = `Starting ${this.workers} worker${this.workers === 1 ? '' : 's'}…`;
  }

  step(done: number, total: number, what: string): void {
    this.progress.max = total;
    this.progress.value = done;
    const left = secondsLeft((this.now() - this.startedAt) / 1000, done, total);
    this.text.textContent =
      `${done} / ${total} cases (${what})` + (left === null ? '' : `, ${durationLabel(left)} left`);
  }

  /** Ends a run; a finished run's time is saved as this browser's rate for the grid. */
  end(state: 'done' | 'cancelled' | 'failed', count: number, scene: SceneId): void {
    const seconds = (this.now() - this.startedAt) / 1000;
    if (state === 'done') {
      this.rates = { ...this.rates, [this.kind]: { seconds, cases: count, workers: this.workers } };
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
