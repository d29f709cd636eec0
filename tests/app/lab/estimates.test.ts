/**
 * The lab's time estimates before a first run come from measurement (issue 10 item 8): a
 * calibration rate timed here and the grids' measured work. These check the arithmetic against
 * hand-derived figures, and the calibration against a fake clock on which some chunks are slowed
 * as on a busy machine.
 */
import { describe, expect, it } from 'vitest';
import {
  calibratedSeconds,
  FULL_OVER_MAPS,
  gridWork,
  MAPS_OVER_SCENE,
  SCENE_WORK,
} from '../../../src/app/lab/estimates';
import { planFor } from '../../../src/app/lab/runPanel';
import { calibrate } from '../../../src/lab/calibrate';
import { QUICK_PLAN } from '../../../src/lab/plans';

describe('calibratedSeconds', () => {
  it("a scene's Try-it grid: its work ÷ the rate ÷ the workers its 2 jobs can keep busy", () => {
    const plan = planFor('scene', 'pool-break');
    const w = SCENE_WORK['pool-break'];
    expect(calibratedSeconds('scene', 'pool-break', plan, 1e6, 1)).toBeCloseTo(w / 1e6, 9);
    expect(calibratedSeconds('scene', 'pool-break', plan, 1e6, 2)).toBeCloseTo(w / 2e6, 9);
    // Two speeds are two jobs: an eight-core machine is no faster than a two-core one here.
    expect(calibratedSeconds('scene', 'pool-break', plan, 1e6, 8)).toBeCloseTo(w / 2e6, 9);
    // Twice as fast a machine, half the time.
    expect(calibratedSeconds('scene', 'pool-break', plan, 2e6, 2)).toBeCloseTo(w / 4e6, 9);
  });

  it('Quick is exactly the sum of its scenes; Maps and Full scale a scene', () => {
    const quick = QUICK_PLAN.scenes.reduce((n, s) => n + SCENE_WORK[s], 0);
    expect(gridWork('quick', 'pong', planFor('quick', 'pong'))).toBeCloseTo(quick, 3);
    expect(gridWork('maps', 'grazing', planFor('maps', 'grazing'))).toBeCloseTo(
      SCENE_WORK.grazing * MAPS_OVER_SCENE.grazing,
      3,
    );
    // Quick has 7 scenes × 2 speeds = 14 jobs: 2 workers halve it.
    expect(calibratedSeconds('quick', 'pong', planFor('quick', 'pong'), 1e6, 2)).toBeCloseTo(
      quick / 2e6,
      9,
    );
    expect(FULL_OVER_MAPS).toBeCloseTo(5.04, 9); // 7/5 speeds × 2 (length) × 9/5 (batches)
    for (const w of Object.values(SCENE_WORK)) expect(w).toBeGreaterThan(0);
  });
});

describe('calibrate', () => {
  it('reports the fastest chunk, so chunks slowed by other programs do not lower it', async () => {
    // A fake clock: each chunk "takes" 10 ms, but every third one 40 ms (another program ran).
    let t = 0;
    let reads = 0;
    const now = () => {
      reads++;
      if (reads % 2 === 0) t += reads % 6 === 0 ? 40 : 10; // the end of a chunk
      return t;
    };
    const r = await calibrate(now, { budgetMs: 150, chunkSteps: 1000 });
    expect(r.stepsPerSecond).toBeCloseTo(1000 / 0.01, 6); // 1000 steps in 10 ms
    expect(r.measuredMs).toBeGreaterThanOrEqual(150);
    expect(r.chunks).toBeGreaterThan(5);
  });

  it('stops when the signal aborts (a run started)', async () => {
    const ctrl = new AbortController();
    ctrl.abort();
    await expect(calibrate(() => performance.now(), { signal: ctrl.signal })).rejects.toThrow(
      /calibration stopped/,
    );
  });
});
