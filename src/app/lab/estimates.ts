/**
 * How long a grid should take on this machine before it has been run here, measured, not
 * guessed. When the page opens it times
 * src/lab/calibrate.ts (advanceBall steps per second, on the page's thread, about 0.15 s); a
 * grid's estimate is its work, in calibration steps of one worker, divided by that rate and by
 * the workers it can keep busy.
 *
 * The work table was measured in node (the same V8 as Chromium) on the 2-core machine this
 * project is built on, in CPU time (process.cpuUsage), so the load of that busy session (14–16)
 * does not enter it: each scene's "Try it" grid (2 speeds × 12 methods) in CPU seconds, times the
 * calibration rate timed the same way in the same process before the grids (1.04 million steps
 * per CPU second); the products are kept, so a faster or slower machine scales them by its own
 * rate. The estimate is for a machine doing nothing else: a busy one takes longer, and says so
 * during the run (the time left comes from the measured rate). Quick is the
 * sum of its scenes' Try-it grids (it is exactly those cases); Maps is a scene's Try-it work
 * times its MAPS_OVER_SCENE; Full is not measured (it takes about an hour):
 * its factor is derived from Maps' (7 speeds against 5, scenes twice as long, 7 timed batches
 * against 3), so it is labelled as rough. DOM-free.
 */
import type { GridPlan } from '../../lab/plans';
import type { SceneId } from '../../lab/scenes';
import { splitPlan } from './jobs';

/** Each scene's Try-it grid on one worker, in calibration steps (measured; see above). */
export const SCENE_WORK: Readonly<Record<SceneId, number>> = {
  pong: 2.61e6, // the first grid of a fresh worker: includes compiling the code
  'bounce-house': 1.41e6,
  'paper-wall': 0.68e6,
  'wedge-5': 1.07e6,
  'wedge-15': 0.66e6,
  'wedge-30': 0.39e6,
  grazing: 0.47e6,
  'pool-break': 4.21e6,
};

/**
 * Maps' work over the Try-it grid's, per scene. Measured (CPU seconds, maps ÷ Try it): pong 3.9
 * and 2.2 in two runs (3 kept), paper-wall 5.7, pool-break 23.4 (60000 r/s breaks make the exact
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
 * Full's work over the sum of every scene's Maps work: derived (see above), 5.04; checked on
 * pong alone afterwards, where Full took 31.9 CPU s against Maps' 5.77 (5.5).
 */
export const FULL_OVER_MAPS = (7 / 5) * 2 * ((7 + 2) / (3 + 2));

export type GridKindOf = 'scene' | 'quick' | 'maps' | 'full';

/** A grid of `kind`'s work in calibration steps of one worker (scene: the selected scene). */
export function gridWork(kind: GridKindOf, scene: SceneId, plan: GridPlan): number {
  const sum = (ids: readonly SceneId[]) => ids.reduce((n, id) => n + SCENE_WORK[id], 0);
  if (kind === 'scene') return SCENE_WORK[scene];
  if (kind === 'maps') return SCENE_WORK[scene] * MAPS_OVER_SCENE[scene];
  if (kind === 'quick') return sum(plan.scenes);
  const maps = plan.scenes.reduce((n, id) => n + SCENE_WORK[id] * MAPS_OVER_SCENE[id], 0);
  return maps * FULL_OVER_MAPS;
}

/**
 * Seconds the grid should take here: its work ÷ this machine's calibration rate ÷ the workers
 * it can keep busy (no more than its jobs, one per scene and speed).
 */
export function calibratedSeconds(
  kind: GridKindOf,
  scene: SceneId,
  plan: GridPlan,
  stepsPerSecond: number,
  workers: number,
): number {
  const busy = Math.max(1, Math.min(workers, splitPlan(plan).length));
  return gridWork(kind, scene, plan) / stepsPerSecond / busy;
}
