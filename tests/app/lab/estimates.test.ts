/**
 * The lab's time estimates: a grid's jobs in probe units laid out on the workers as the pool
 * deals them, at the speed the probe measured in the page's own workers (or, before it, the
 * page-thread calibration, with the probe the run would wait for added), and the time left during a run
 * from the work done. Hand-derived figures; the clock is the caller's, so nothing here is timed.
 */
import { describe, expect, it } from 'vitest';
import {
  calibrationSpeed,
  caseWorks,
  FULL_OVER_MAPS,
  gridSeconds,
  JOB_WORK,
  LATER_JOB,
  jobWorks,
  makespan,
  MAPS_OVER_SCENE,
  PROBE_STEPS,
  probeSpeed,
  workLeftSeconds,
} from '../../../src/app/lab/estimates';
import { planFor } from '../../../src/app/lab/runPanel';
import { caseCount } from '../../../src/app/lab/jobs';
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
  it('from the probe: its time; the workers are warm, so a run waits for nothing', () => {
    expect(probeSpeed(1200)).toEqual({ unitMs: 1200, startMs: 0 });
    // A broken answer is no speed, not NaN seconds.
    for (const bad of [0, -5, NaN, Infinity]) expect(probeSpeed(bad)).toBeNull();
  });

  it('from the calibration: PROBE_STEPS per probe, and a run first waits for the probe', () => {
    const s = calibrationSpeed(5e5)!;
    expect(s.unitMs).toBeCloseTo((PROBE_STEPS / 5e5) * 1000, 9);
    expect(s.startMs).toBeCloseTo(s.unitMs, 9);
    expect(calibrationSpeed(0)).toBeNull();
    expect(calibrationSpeed(NaN)).toBeNull();
    expect(calibrationSpeed(Infinity)).toBeNull();
  });
});

describe('the time left during a run', () => {
  it('is the elapsed time per unit of work done times the work left', () => {
    expect(workLeftSeconds(10, 20, 100, 5)).toBeCloseTo(40, 9);
    expect(workLeftSeconds(10, 20, 100, 2)).toBeNull(); // too few cases to say
    expect(workLeftSeconds(0, 20, 100, 5)).toBeNull();
    expect(workLeftSeconds(5, 0, 100, 5)).toBeNull();
    expect(workLeftSeconds(5, 100, 100, 24)).toBe(0);
  });

  it('weighs each case by its job: a slow job done early does not promise a quick end', () => {
    const plan = planFor('scene', 'pool-break');
    const w = caseWorks('scene', plan);
    const perJob = caseCount(plan) / 2;
    expect(w.get('pool-break@30')! * perJob).toBeCloseTo(JOB_WORK['pool-break'][0], 9);
    expect(w.get('pool-break@3000')! * perJob).toBeCloseTo(JOB_WORK['pool-break'][1], 9);
  });
});
