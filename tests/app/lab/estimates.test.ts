/**
 * The lab's time estimates: a grid's jobs in probe units laid out on the workers as the pool
 * deals them, at the speed the probe measured in the page's own workers (or, before it, the
 * page-thread calibration, with the probe the run would wait for added), and the time left during a run
 * from the work done. Hand-derived figures; the clock is the caller's, so nothing here is timed.
 */
import { describe, expect, it } from 'vitest';
import {
  calibrationSpeed,
  FULL_OVER_MAPS,
  gridSeconds,
  JOB_WORK,
  jobKeys,
  LATER_JOB,
  jobWorks,
  makespan,
  MAPS_OVER_SCENE,
  PROBE_STEPS,
  PROBE_WAIT_UNITS,
  probeSpeed,
  probeUnitMs,
  timeLeftSeconds,
} from '../../../src/app/lab/estimates';
import { planFor } from '../../../src/app/lab/runPanel';
import { QUICK_PLAN } from '../../../src/lab/plans';
import { METHOD_NAMES } from '../../../src/lab/names';

describe('makespan', () => {
  it('deals each job in order to the worker free first, as the pool does', () => {
    expect(makespan([4, 1, 1, 1], 2)).toBe(4); // 4 | 1+1+1
    // 1 | 1, then 5 goes to the first free (worker 0), 1 to worker 1: 6, not the optimum 5.
    expect(makespan([1, 1, 5, 1], 2)).toBe(6);
    expect(makespan([3, 3], 8)).toBe(3); // idle workers do not help
    expect(makespan([2, 2, 2], 1)).toBe(6);
    expect(makespan([], 2)).toBe(0);
    // A broken worker count is one worker, not NaN or a crash.
    expect(makespan([2, 2], 0)).toBe(4);
    expect(makespan([2, 2], NaN)).toBe(4);
  });

  it("takes each worker's later jobs at `later` of their time (its compiler is warm)", () => {
    expect(makespan([4, 4, 2, 2], 2, 0.5)).toBe(5); // 4 + 2·0.5 on each
    expect(makespan([4, 4], 2, 0.5)).toBe(4); // first jobs only: no discount
    expect(makespan([3, 3, 3], 1, 0.5)).toBe(6);
  });
});

describe('jobWorks', () => {
  it("Try it is the scene's two jobs, slow then fast; Quick is every scene's, in order", () => {
    expect(jobWorks('scene', planFor('scene', 'pool-break'))).toEqual([...JOB_WORK['pool-break']]);
    const quick = jobWorks('quick', planFor('quick', 'pong'));
    expect(quick).toEqual(QUICK_PLAN.scenes.flatMap((s) => [...JOB_WORK[s]]));
  });

  it("Maps and Full share a scene's scaled Try-it work between its speeds", () => {
    const maps = jobWorks('maps', planFor('maps', 'grazing'));
    expect(maps).toHaveLength(5);
    const [slow, fast] = JOB_WORK.grazing;
    const total = maps.reduce((a, b) => a + b, 0);
    expect(total).toBeCloseTo((slow + fast) * MAPS_OVER_SCENE.grazing, 9);
    const full = jobWorks('full', planFor('full', 'pong'));
    expect(full).toHaveLength(8 * 7);
    expect(FULL_OVER_MAPS).toBeCloseTo(5.04, 9); // 7/5 speeds × 2 (length) × 9/5 (batches)
  });

  it('scales by the methods chosen: the engines add cases, fewer methods take less', () => {
    const all = jobWorks('scene', planFor('scene', 'pong', METHOD_NAMES));
    const built = jobWorks('scene', planFor('scene', 'pong'));
    expect(all[0]! / built[0]!).toBeCloseTo(16 / 12, 9);
    expect(jobWorks('scene', planFor('scene', 'pong', ['swept']))[1]).toBeCloseTo(
      JOB_WORK.pong[1] / 12,
      9,
    );
  });
});

describe('gridSeconds', () => {
  it("a Try-it grid on two workers is its longer job at the probe's speed", () => {
    const speed = { unitMs: 100, startMs: 0 };
    const [slow, fast] = JOB_WORK.pong;
    const plan = planFor('scene', 'pong');
    expect(gridSeconds('scene', plan, speed, 2)).toBeCloseTo(Math.max(slow, fast) / 10, 9);
    // One worker: the second job after the first, its compiler warm.
    expect(gridSeconds('scene', plan, speed, 1)).toBeCloseTo((slow + fast * LATER_JOB) / 10, 9);
    // Two jobs: eight workers are no faster than two.
    expect(gridSeconds('scene', plan, speed, 8)).toBeCloseTo(Math.max(slow, fast) / 10, 9);
    // A machine twice as slow (or twice as loaded), twice the time.
    expect(gridSeconds('scene', plan, { unitMs: 200, startMs: 0 }, 2)).toBeCloseTo(
      Math.max(slow, fast) / 5,
      9,
    );
  });

  it('adds the start-up still to pay', () => {
    const plan = planFor('scene', 'paper-wall');
    const warm = gridSeconds('scene', plan, { unitMs: 50, startMs: 0 }, 2);
    expect(gridSeconds('scene', plan, { unitMs: 50, startMs: 1500 }, 2)).toBeCloseTo(warm + 1.5, 9);
  });

  it('Quick on two workers: the pool-break jobs come last and set the end', () => {
    const plan = planFor('quick', 'pong');
    const works = jobWorks('quick', plan);
    const free = [0, 0];
    const first = [true, true];
    for (const w of works) {
      const k = free[0]! <= free[1]! ? 0 : 1;
      free[k]! += first[k] ? w : w * LATER_JOB;
      first[k] = false;
    }
    expect(gridSeconds('quick', plan, { unitMs: 1000, startMs: 0 }, 2)).toBeCloseTo(
      Math.max(...free),
      9,
    );
    // Never less than half the warm work (two workers), never more than all of it cold.
    const sum = works.reduce((a, b) => a + b, 0);
    expect(Math.max(...free)).toBeGreaterThanOrEqual((sum * LATER_JOB) / 2);
    expect(Math.max(...free)).toBeLessThanOrEqual(sum);
  });
});

describe('the speed', () => {
  it("from the probe: the mean of every worker's runs; the workers are warm, so no wait", () => {
    // Worker 1: (600 + 400 + 200 + 200) / 4 = 350; worker 2: (500 + 300) / 2 = 400.
    const probe = {
      compileMs: [[600, 400], [500]],
      timedMs: [[200, 200], [300]],
    };
    expect(probeUnitMs(probe)).toBe(375);
    expect(probeSpeed(probe)).toEqual({ unitMs: 375, startMs: 0 });
  });

  it('a broken probe is no speed, never NaN, Infinity or a negative time', () => {
    expect(probeSpeed({ compileMs: [], timedMs: [] })).toBeNull();
    expect(probeSpeed({ compileMs: [[], []], timedMs: [[], []] })).toBeNull();
    for (const bad of [0, -5, NaN, Infinity]) {
      expect(probeSpeed({ compileMs: [[300]], timedMs: [[bad]] })).toBeNull();
    }
    // Not a probe at all (a reply is a message from another thread).
    for (const bad of [null, undefined, {}, { compileMs: 'x', timedMs: [[1]] }, [[200]]]) {
      expect(probeUnitMs(bad as never)).toBeNull();
    }
    // A worker with a bad run is left out; the other counts.
    expect(probeUnitMs({ compileMs: [[300], [NaN]], timedMs: [[100], [200]] })).toBe(200);
  });

  it('from the calibration: PROBE_STEPS per unit, and a run first waits for the probe', () => {
    const s = calibrationSpeed(5e5)!;
    expect(s.unitMs).toBeCloseTo((PROBE_STEPS / 5e5) * 1000, 9);
    expect(s.startMs).toBeCloseTo(s.unitMs * PROBE_WAIT_UNITS, 9);
    expect(calibrationSpeed(0)).toBeNull();
    expect(calibrationSpeed(-1)).toBeNull();
    expect(calibrationSpeed(NaN)).toBeNull();
    expect(calibrationSpeed(Infinity)).toBeNull();
  });
});

describe('the time left during a run', () => {
  const job = (work: number, done: number, cases = 12) => ({ work, cases, done });

  it("is the work left laid out on the workers, at this run's cost per unit so far", () => {
    // 6 busy worker-seconds for 3 units done (half of A's 2, half of B's 4): 2 s a unit. A's
    // 1 unit left and B's 2 run side by side: 4 s.
    expect(timeLeftSeconds(6, [job(2, 6), job(4, 6)], 2)).toBeCloseTo(4, 9);
    // On one worker they follow each other: 6 s.
    expect(timeLeftSeconds(6, [job(2, 6), job(4, 6)], 1)).toBeCloseTo(6, 9);
  });

  it('does not share a lone last job between two workers', () => {
    // A done (2 units), B half done (2 of 4): 4 units for 8 busy worker-seconds, 2 s a unit.
    // B's 2 units left are on one worker: 4 s, where the work left over both would say 2 s.
    expect(timeLeftSeconds(8, [job(2, 12), job(4, 6)], 2)).toBeCloseTo(4, 9);
  });

  it('weighs each case by its job: a slow job done early does not promise a quick end', () => {
    // The heavy job (9 units) is done first on its worker in 18 s; the light one (1 unit) has
    // not begun: 9 units in 18 worker-seconds, 2 s a unit, so 2 s left, not the 18 s that
    // counting cases (12 done, 12 to go) would say.
    expect(timeLeftSeconds(18, [job(9, 12), job(1, 0)], 2)).toBeCloseTo(2, 9);
  });

  it('the jobs under way go first, one to a worker, then the rest in order', () => {
    // C (under way, 3 left) and D (dealt, no case in yet) run side by side, E after the first
    // to finish: 3 | 1 + 4 → 5 units at 1 s a unit.
    const jobs = [job(2, 12), job(6, 6), job(1, 0), job(4, 0)];
    expect(timeLeftSeconds(5, jobs, 2)).toBeCloseTo(5, 9);
  });

  it('says nothing before three cases are in or before time has passed; 0 when all are in', () => {
    expect(timeLeftSeconds(6, [job(2, 1), job(4, 1)], 2)).toBeNull();
    expect(timeLeftSeconds(0, [job(2, 6), job(4, 6)], 2)).toBeNull();
    expect(timeLeftSeconds(NaN, [job(2, 6), job(4, 6)], 2)).toBeNull();
    expect(timeLeftSeconds(6, [job(2, 12), job(4, 12)], 2)).toBe(0);
    expect(timeLeftSeconds(6, [], 2)).toBe(0);
  });

  it('a job with broken work counts as none: never NaN, Infinity or a negative time', () => {
    for (const bad of [NaN, -3, Infinity]) {
      const left = timeLeftSeconds(6, [job(2, 6), job(bad, 6)], 2);
      expect(left === null || (Number.isFinite(left) && left >= 0), String(left)).toBe(true);
    }
    // Only the broken job's cases are in: no work to say a cost from.
    expect(timeLeftSeconds(6, [job(NaN, 6), job(4, 0)], 2)).toBeNull();
  });

  it("knows a grid's jobs by scene and speed, in the order the pool deals them", () => {
    expect(jobKeys(planFor('scene', 'grazing'))).toEqual(['grazing@30', 'grazing@3000']);
    expect(jobKeys(planFor('quick', 'pong'))).toHaveLength(QUICK_PLAN.scenes.length * 2);
  });
});
