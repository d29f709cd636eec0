/** The grid runner: cases in order, one row each, and cancellation that stops between cases. */
import { describe, expect, it } from 'vitest';
import { planCases, runGrid, type GridPlan } from '../../src/lab/run';

const plan: GridPlan = {
  scenes: ['pong', 'paper-wall'],
  methods: ['discrete', 'swept', 'planck'],
  speeds: [30, 3000],
  dts: [1 / 60],
  repeats: 1,
  minRepeatMs: 0,
  durationScale: 0.1,
};

// A fake clock: timings are not what these tests check.
let tick = 0;
const now = () => (tick += 0.01);

describe('runGrid', () => {
  it('runs every case once, in plan order, with progress for each', async () => {
    const seen: number[] = [];
    const result = await runGrid(plan, { now, onProgress: (p) => seen.push(p.done) });
    expect(result.cancelled).toBe(false);
    expect(result.rows.map((r) => [r.scene, r.speed, r.method])).toEqual(
      planCases(plan).map((c) => [c.scene, c.speed, c.method]),
    );
    expect(seen).toEqual([...Array(12).keys()].map((i) => i + 1));
    const fast = result.rows.find(
      (r) => r.scene === 'paper-wall' && r.speed === 3000 && r.method === 'discrete',
    );
    expect(fast?.failure).toBe('tunnel');
    const swept = result.rows.find(
      (r) => r.scene === 'paper-wall' && r.speed === 3000 && r.method === 'swept',
    );
    expect(swept?.failure).toBe('fine');
  });

  it('stops at the next case once the signal aborts, and says so', async () => {
    const controller = new AbortController();
    const result = await runGrid(plan, {
      now,
      signal: controller.signal,
      onProgress: (p) => {
        if (p.done === 4) controller.abort();
      },
    });
    expect(result.cancelled).toBe(true);
    expect(result.rows).toHaveLength(4);
  });

  it('runs nothing when aborted before it starts', async () => {
    const controller = new AbortController();
    controller.abort();
    const result = await runGrid(plan, { now, signal: controller.signal });
    expect(result).toEqual({ rows: [], cancelled: true });
  });

  it('lets a pending cancel in through yieldToEvents', async () => {
    const controller = new AbortController();
    let yields = 0;
    const result = await runGrid(plan, {
      now: () => (tick += 100), // every case looks slow, so it yields after each
      signal: controller.signal,
      yieldToEvents: async () => {
        yields++;
        if (yields === 2) controller.abort(); // the "cancel message" arrives while yielded
      },
    });
    expect(result.cancelled).toBe(true);
    expect(result.rows).toHaveLength(2);
  });
});

describe('plans', () => {
  it('list every registered method, in the registry order', async () => {
    const { ALL_METHODS } = await import('../../src/lab/plans');
    const { METHOD_NAMES } = await import('../../src/lab/methods');
    expect(ALL_METHODS).toEqual(METHOD_NAMES);
  });
});
