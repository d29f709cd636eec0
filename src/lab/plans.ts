/**
 * The experiment grids, as plain data (no engines imported, so the lab page can read them
 * without bundling matter-js and planck outside the worker).
 */
import { METHOD_NAMES, type MethodName } from './names';
import type { SceneId } from './scenes';

export type GridPlan = Readonly<{
  scenes: readonly SceneId[];
  methods: readonly MethodName[];
  /** Speeds of the (fastest) ball, in radii per second. */
  speeds: readonly number[];
  /** Time steps, in seconds. */
  dts: readonly number[];
  /** Timed repeats per case (the median is reported). */
  repeats: number;
  /**
   * Each timed repeat is a batch of runs that lasts at least this long by the clock, and at
   * least 20 of its ticks (run.ts timeRuns); 0 times single runs (tests with fake clocks).
   */
  minRepeatMs: number;
  /** Scales every scene's simulated duration (the quick grid runs shorter scenes). */
  durationScale?: number;
}>;

/** Every method, in the order of the tables and charts (names.ts METHOD_NAMES). */
export const ALL_METHODS: readonly MethodName[] = METHOD_NAMES;

/** The grids: quick (a few seconds on 2 cores) and full (every speed and step). */
export const QUICK_PLAN: GridPlan = {
  scenes: ['pong', 'bounce-house', 'paper-wall', 'wedge-5', 'wedge-30', 'grazing', 'pool-break'],
  methods: ALL_METHODS,
  speeds: [30, 3000],
  dts: [1 / 60],
  repeats: 3,
  minRepeatMs: 1,
  durationScale: 0.5,
};

export const FULL_PLAN: GridPlan = {
  ...QUICK_PLAN,
  scenes: [
    'pong',
    'bounce-house',
    'paper-wall',
    'wedge-5',
    'wedge-15',
    'wedge-30',
    'grazing',
    'pool-break',
  ],
  speeds: [6, 30, 120, 600, 3000, 15000, 60000],
  dts: [1 / 30, 1 / 60, 1 / 120, 1 / 240],
  repeats: 7,
  minRepeatMs: 5,
  durationScale: 1,
};

/** The lab page's map grid for one scene: 5 speeds × 4 steps, every method. */
export function mapsPlan(scene: SceneId): GridPlan {
  return {
    ...QUICK_PLAN,
    scenes: [scene],
    speeds: [30, 300, 3000, 15000, 60000],
    dts: [1 / 30, 1 / 60, 1 / 120, 1 / 240],
    durationScale: 0.5,
  };
}
