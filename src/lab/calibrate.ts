/**
 * A short calibration of this machine's speed, for the lab's first time estimates. It steps one ball with src/physics `advanceBall` (swept, the exact method) round
 * the bounce house at 3000 radii per second, the collision maths every lab case spends its time
 * in, and counts the steps it does per second. The lab page runs it on its own thread in short
 * chunks when the page is idle (its code is already loaded: the grids' workers are not started,
 * so the page weighs no more), and src/app/lab/estimates.ts scales each grid's measured work by
 * it. The bench can run the same function in node. Clock-injected, DOM-free.
 */
import { advanceBall, type Ball } from '../physics/index';
import { LAB_MAX_BOUNCES } from './names';
import { buildScene } from './scenes';

export type CalibrationResult = Readonly<{
  /**
   * advanceBall steps per second in the fastest chunk: on a busy machine most chunks are slowed
   * by other programs, and the fastest is the nearest to this machine's own speed (the usual
   * minimum-of-repeats rule), so the figure does not swing with the load.
   */
  stepsPerSecond: number;
  /** Measured time in ms (the first chunk, the warm-up, is not counted). */
  measuredMs: number;
  chunks: number;
}>;

const SCENE = buildScene('bounce-house', 3000);
const DT = 1 / 60;

/** Runs `steps` swept steps from where `ball` is and returns where it ends. */
function run(ball: Ball, steps: number): Ball {
  let b = ball;
  for (let k = 0; k < steps; k++) {
    b = advanceBall(b, SCENE.walls, DT, {
      method: 'swept',
      restitution: SCENE.wallRestitution,
      maxBounces: LAB_MAX_BOUNCES,
    }).ball;
  }
  return b;
}

/**
 * Steps in chunks of `chunkSteps` until `budgetMs` of measured time (after a warm-up chunk),
 * awaiting `pause()` between chunks so the page stays responsive; stops early (rejecting) when
 * `signal` aborts. Each chunk (about 10 ms on a laptop) is timed as a whole, so a 0.1 ms clock
 * costs about 1 %.
 */
export async function calibrate(
  now: () => number,
  options: Readonly<{
    budgetMs?: number;
    chunkSteps?: number;
    pause?: () => Promise<void>;
    signal?: AbortSignal;
  }> = {},
): Promise<CalibrationResult> {
  const budget = options.budgetMs ?? 150;
  const chunk = options.chunkSteps ?? 5000;
  let ball = SCENE.balls[0]!;
  ball = run(ball, chunk); // warm-up: not counted
  let ms = 0;
  let best = Infinity;
  let chunks = 0;
  while (ms < budget) {
    if (options.signal?.aborted) throw new Error('calibration stopped');
    await options.pause?.();
    const t0 = now();
    ball = run(ball, chunk);
    const t = now() - t0;
    ms += t;
    if (t > 0) best = Math.min(best, t);
    chunks++;
    if (chunks > 10_000) break; // a clock that never moves: give up with what there is
  }
  return { stepsPerSecond: (chunk * 1000) / best, measuredMs: ms, chunks };
}
