/**
 * The lab page's worker pool cuts a grid into one job per (scene, speed). Running the jobs one by
 * one (in any order, as several workers would) must give exactly the rows of the whole grid run
 * at once: every field but the timing. And the time estimates come from measured rates.
 */
import { describe, expect, it } from 'vitest';
import {
  caseCount,
  estimateSeconds,
  parseRate,
  splitPlan,
  workerCount,
} from '../../../src/app/lab/jobs';
import type { GridPlan } from '../../../src/lab/plans';
import { planCases, runGrid, type Row } from '../../../src/lab/run';

const PLAN: GridPlan = {
  scenes: ['pong', 'paper-wall'],
  methods: ['discrete', 'swept', 'planck'],
  speeds: [30, 3000],
  dts: [1 / 60, 1 / 120],
  repeats: 1,
  minRepeatMs: 0,
  durationScale: 0.25,
};

const clock = (): number => performance.now();

/** A row without its timing, keyed by its case. */
function untimed(r: Row): [string, Partial<Row>] {
  const rest: { -readonly [K in keyof Row]?: Row[K] } = { ...r };
  delete rest.nsPerSimSecond;
  return [`${r.scene}|${r.method}|${r.speed}|${r.dt}`, rest];
}

describe('splitPlan', () => {
  it('covers every case of the plan exactly once, one job per scene and speed', () => {
    const jobs = splitPlan(PLAN);
    expect(jobs).toHaveLength(4);
    const all = jobs.flatMap((j) => planCases(j).map((c) => JSON.stringify(c)));
    const want = planCases(PLAN).map((c) => JSON.stringify(c));
    expect(all.slice().sort()).toEqual(want.slice().sort());
    expect(new Set(all).size).toBe(all.length);
    expect(jobs.reduce((n, j) => n + caseCount(j), 0)).toBe(caseCount(PLAN));
  });

  it('gives the same rows as one worker running the whole grid, whatever the job order', async () => {
    const whole = await runGrid(PLAN, { now: clock });
    const jobs = splitPlan(PLAN).reverse(); // another order, as a second worker would finish first
    const parts: Row[] = [];
    for (const j of jobs) parts.push(...(await runGrid(j, { now: clock })).rows);
    expect(parts).toHaveLength(whole.rows.length);
    expect(new Map(parts.map(untimed))).toEqual(new Map(whole.rows.map(untimed)));
  }, 60_000);
});

describe('workerCount', () => {
  it('uses the reported cores, at least 1, at most the jobs and the cap', () => {
    expect(workerCount(4, 14)).toBe(4);
    expect(workerCount(16, 3)).toBe(3);
    expect(workerCount(64, 100, 8)).toBe(8);
    expect(workerCount(undefined, 10)).toBe(1);
    expect(workerCount(NaN, 10)).toBe(1);
    expect(workerCount(0, 10)).toBe(1);
  });
});

describe('time estimates', () => {
  it('scale a measured rate by cases and workers', () => {
    // 60 s for 168 cases on 2 workers is 60·2/168 worker-seconds per case.
    const rate = { seconds: 60, cases: 168, workers: 2 };
    expect(estimateSeconds(rate, 168, 2)).toBeCloseTo(60, 9);
    expect(estimateSeconds(rate, 24, 2)).toBeCloseTo((60 * 24) / 168, 9);
    expect(estimateSeconds(rate, 168, 4)).toBeCloseTo(30, 9);
    expect(estimateSeconds(rate, 168, 1)).toBeCloseTo(120, 9);
  });

  it('ignore a corrupt saved rate', () => {
    expect(parseRate({ seconds: 12, cases: 24, workers: 2 })).toEqual({
      seconds: 12,
      cases: 24,
      workers: 2,
    });
    for (const bad of [
      null,
      7,
      'x',
      {},
      { seconds: -1, cases: 1, workers: 1 },
      { seconds: 1, cases: 0, workers: 1 },
      { seconds: NaN, cases: 1, workers: 1 },
      { seconds: 1, cases: 1, workers: 1e9 },
    ]) {
      expect(parseRate(bad)).toBeUndefined();
    }
  });
});
