/**
 * `window.ricochetLab`: the lab page's hook for end-to-end tests and curious students in the
 * console (the lab is not a game, so it has no `window.ricochet` loop hook).
 */
import type { Row } from '../../lab/run';
import type { CostChart } from './costChart';
import type { ScalingRow } from './scalingChart';

export type LabHook = {
  /** Every case measured so far, in arrival order. */
  rows(): Row[];
  /** How many workers a run uses. */
  readonly workers: number;
  /** Workers holding a job now (0 once a run has ended: no more rows can arrive). */
  busyWorkers(): number;
  readonly chart: CostChart;
  /** Draws the cost-against-n chart from scaling rows (and shows its section). */
  showScaling(rows: readonly ScalingRow[]): void;
};

declare global {
  interface Window {
    ricochetLab?: LabHook;
  }
}
