/**
 * scripts/benchPoolBreak.ts, without timing anything that matters: a fake table whose breaks
 * settle after a known number of steps checks the bookkeeping (which steps are timed, how many
 * rounds), and a fixed report checks the ready-to-paste table.
 */
import { describe, expect, it } from 'vitest';
import {
  type PoolModule,
  breakStates,
  loadPool,
  poolBreakTable,
  timePoolBreak,
} from '../../scripts/benchPoolBreak';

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

  it('refuses an --against module without the table functions', async () => {
    await expect(
      loadPool(new URL('../../src/physics/vec2.ts', import.meta.url).pathname),
    ).rejects.toThrow(/does not export rackBreak/);
  });
});
