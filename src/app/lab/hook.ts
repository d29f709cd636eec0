/**
 * `window.ricochetLab`: the lab page's hook for end-to-end tests and curious students in the
 * console (the lab is not a game, so it has no `window.ricochet` loop hook).
 */
import type { CalibrationResult } from '../../lab/calibrate';
import type { Row } from '../../lab/run';
import type { ScalingRow as MeasuredScalingRow } from '../../lab/scaling';
import type { LazyCostChart } from './lazyCharts';
import type { PoolProbe } from './workerPool';

export type LabHook = {
  /** Every case measured so far, in arrival order. */
  rows(): Row[];
  /** How many workers a run uses. */
  readonly workers: number;
  /** Workers holding a job now (0 once a run has ended: no more rows can arrive). */
  busyWorkers(): number;
  /** The cost-against-error chart (Chart.js loads the first time it has points to draw). */
  readonly chart: LazyCostChart;
  /** Draws the cost-against-n chart and its table from scaling rows (as a run does). */
  showScaling(rows: readonly MeasuredScalingRow[]): void;
  /** The scaling rows measured (or shown) so far. */
  scaling(): readonly MeasuredScalingRow[];
  /** Points the cost-against-n chart draws per method ({} until Chart.js has loaded). */
  scalingChart(): Record<string, number>;
  /** This machine's calibration (src/lab/calibrate.ts), or null until it has run. */
  calibration(): CalibrationResult | null;
  /** The probe's answer (src/lab/probe.ts, in every worker), or null until all have given it. */
  probed(): PoolProbe | null;
};

declare global {
  interface Window {
    ricochetLab?: LabHook;
  }
}
