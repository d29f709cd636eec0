/**
 * scripts/benchPoolBreak.ts, without timing anything that matters: a fake table whose breaks
 * settle after a known number of steps checks the bookkeeping (which steps are timed, how many
 * rounds), and a fixed report checks the ready-to-paste table.
 */
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import type { PoolModule } from '../../scripts/benchPlayed';
import {
  breakStates,
  loadPool,
  playInChild,
  poolBreakTable,
  timePoolBreak,
} from '../../scripts/benchPoolBreak';
import { INITIAL_STEPS, StepLog } from '../../scripts/benchStepLog';

/** A table of one number: the break with seed k settles after k steps. */
function fakePool(calls: { steps: number }): PoolModule {
  type S = { left: number };
  return {
    rackBreak: ({ seed }) => ({ left: seed }),
    isSettled: (s: never) => (s as S).left === 0,
    stepTable: (s: never) => {
      calls.steps++;
      return { state: { left: (s as S).left - 1 } };
    },
  };
}

describe('pool break bench', () => {
  it('times every step of every break until it settles, once per round, after 3 warm-ups', () => {
    // Breaks 1…4 settle after 1…4 steps: 10 states. Collecting them steps 10 times, the warm-up
    // 3 × 10, the 5 rounds 5 × 10.
    const calls = { steps: 0 };
    const pool = fakePool(calls);
    expect(breakStates(pool, 4)).toHaveLength(10);
    calls.steps = 0;
    const report = timePoolBreak([{ label: 'fake', pool }], 5, 4);
    expect(calls.steps).toBe(10 + 30 + 50);
    const row = report.rows[0]!;
    expect([row.label, row.breaks, row.steps, row.repeats]).toEqual(['fake', 4, 10, 5]);
    expect(row.worstStepUs).toBeGreaterThanOrEqual(row.meanStepUs);
    expect(row.worstStep).toBeGreaterThanOrEqual(0);
    expect(report.load).toHaveLength(3);
  });

  it('prints one Markdown row per solver with the load', () => {
    const text = poolBreakTable({
      load: [1.25, 2, 3],
      loadAfter: [4, 5, 6],
      rows: [
        {
          label: 'this branch',
          breaks: 20,
          steps: 12263,
          repeats: 15,
          worstStepUs: 61.04,
          worstStep: 7,
          meanStepUs: 9.26,
          medianStepUs: 8,
          p99StepUs: 25.55,
          cpuMeanStepUs: 30,
        },
      ],
    });
    expect(text).toContain('load average 1.3, 2.0, 3.0 before, 4.0, 5.0, 6.0 after');
    expect(text).toContain('| this branch | 61.0 | 9.3 | 8.0 | 25.6 | 30.0 |');
    expect(text.split('\n').filter((l) => l.startsWith('|'))).toHaveLength(3);
  });

  it("sizes the played steps' record for the run, not its cap, and grows it keeping every row", () => {
    // Allocated for 100 breaks of 4000 steps (12.8 MB) up front, the record made V8 start an
    // incremental mark in the first break's first steps, every run: a pause the game was
    // charged for (benchStepLog.ts).
    const log = new StepLog();
    expect(log.bytes()).toBeLessThanOrEqual(32 * 65536);
    for (let k = 0; k < INITIAL_STEPS + 3; k++) {
      log.room();
      const i = log.count++;
      log.t0[i] = k + 0.5;
      log.t1[i] = k + 0.75;
      log.cpuUs[i] = 2 * k;
      log.seed[i] = k % 100;
      log.step[i] = k;
    }
    expect(log.t0.length).toBe(2 * INITIAL_STEPS);
    for (const k of [0, INITIAL_STEPS - 1, INITIAL_STEPS, INITIAL_STEPS + 2]) {
      expect([log.t0[k], log.t1[k], log.cpuUs[k], log.seed[k], log.step[k]]).toEqual([
        k + 0.5,
        k + 0.75,
        2 * k,
        k % 100,
        k,
      ]);
    }
  });

  it('plays the breaks in a fresh process that loads only the module given', () => {
    // Breaks 1…3 of the fake module settle after 1…3 steps: 6 steps, each timed once.
    const path = fileURLToPath(new URL('./fakePoolModule.ts', import.meta.url));
    const r = playInChild('fake', path, 3);
    expect([r.label, r.breaks, r.steps]).toEqual(['fake', 3, 6]);
    expect(r.worstBreak).toBeGreaterThanOrEqual(1);
    expect(r.meanStepUs).toBeGreaterThan(0);
    expect(() => playInChild('no module', '/nonexistent/pool.ts', 3)).toThrow(/nonexistent/);
  });

  it('refuses an --against module without the table functions', async () => {
    await expect(
      loadPool(new URL('../../src/physics/vec2.ts', import.meta.url).pathname),
    ).rejects.toThrow(/does not export rackBreak/);
  });
});
