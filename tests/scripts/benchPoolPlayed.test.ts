/**
 * The pool break as a game plays it (scripts/benchPlayed.ts playPoolBreaks), on a fake table
 * whose breaks settle after a known number of steps: every step is timed once (no warm-up, no
 * repeats), the slow step is found where it is, and the GC pauses V8 reports are counted, with
 * the table saying where the worst step was and what was in it.
 */
import { performance } from 'node:perf_hooks';
import { describe, expect, it } from 'vitest';
import { type PoolModule, playedTable, playPoolBreaks } from '../../scripts/benchPlayed';

/** Break k settles after k steps; the step that leaves 2 to go in break 3 busy-waits 30 ms. */
function fakePool(calls: { steps: number }): PoolModule {
  type S = { seed: number; left: number };
  return {
    rackBreak: ({ seed }) => ({ seed, left: seed }),
    isSettled: (s: never) => (s as S).left === 0,
    stepTable: (s: never) => {
      const state = s as S;
      calls.steps++;
      if (state.seed === 3 && state.left === 2) {
        const t0 = performance.now();
        while (performance.now() - t0 < 30) {
          // the slow step
        }
      }
      return { state: { seed: state.seed, left: state.left - 1 } };
    },
  };
}

describe('pool breaks as played', () => {
  it('times each step once and finds the slow one (break 3, its second step)', async () => {
    const calls = { steps: 0 };
    const r = await playPoolBreaks('fake', fakePool(calls), 4);
    expect(calls.steps).toBe(1 + 2 + 3 + 4);
    expect([r.label, r.breaks, r.steps]).toEqual(['fake', 4, 10]);
    expect([r.worstBreak, r.worstStepInBreak]).toEqual([3, 1]);
    expect(r.worstStepUs).toBeGreaterThanOrEqual(30_000);
    expect(r.over2ms).toBeGreaterThanOrEqual(1);
    // A busy wait is CPU: not descheduled (unless the machine took the core for 15 ms of it).
    expect(r.slowest[0]!.cpuUs).toBeGreaterThan(0);
    expect(r.medianStepUs).toBeLessThan(r.worstStepUs);
    expect(r.p99StepUs).toBeLessThanOrEqual(r.worstStepUs);
    expect(r.gc.count).toBeGreaterThanOrEqual(0);
  });

  it('sees a GC pause that happens during the breaks', async () => {
    // Each step allocates ~8 MB of short-lived arrays: the young generation fills, V8 collects.
    const pool: PoolModule = {
      rackBreak: () => ({ left: 40 }),
      isSettled: (s: never) => (s as { left: number }).left === 0,
      stepTable: (s: never) => {
        let keep = 0;
        for (let i = 0; i < 1000; i++) keep += new Array<number>(1000).fill(i).length;
        return { state: { left: (s as { left: number }).left - 1 + keep * 0 } };
      },
    };
    const r = await playPoolBreaks('allocating', pool, 1);
    expect(r.gc.count).toBeGreaterThan(0);
    expect(r.gc.byKind.minor ?? 0).toBeGreaterThan(0);
    expect(r.gc.totalMs).toBeGreaterThan(0);
  });

  it('prints a row per solver with the limits, the load and the slowest steps', async () => {
    const r = await playPoolBreaks('fake', fakePool({ steps: 0 }), 4);
    const text = playedTable([r], [1, 2, 3], [4, 5, 6]);
    expect(text).toContain('load average 1.0, 2.0, 3.0 before, 4.0, 5.0, 6.0 after');
    expect(text).toContain('| fake | 10 |');
    expect(text).toContain('break 3, step 1');
    expect(text).toMatch(/Slowest steps \(fake\): [\d.]+ µs \(break 3, step 1; CPU/);
  });
});
