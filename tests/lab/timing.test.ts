/**
 * The grid's timer against a coarse clock (issue 10, item 8). In the browser, performance.now()
 * moves in 0.1 ms steps (Chromium without cross-origin isolation). The old timer timed each run
 * alone: a 30 µs run read 0 or 0.1 ms, so a case that read 0 in its warm-up was repeated 1000
 * times per sample (3000 runs for 3 samples) and one that read 0.1 ms got 10 runs per sample and
 * a figure off by up to ±50 %. These tests drive timeRuns with a fake simulation whose every step
 * costs a known time on a virtual clock that is read through a 0.1 ms (or 1 ms) floor.
 */
import { describe, expect, it } from 'vitest';
import { timeCase } from '../../src/lab/run';
import { clockResolution, MAX_BATCH, minSpanFor, MIN_TICKS, timeRuns } from '../../src/lab/timing';
import { buildScene } from '../../src/lab/scenes';

/** A virtual clock (ms) read through a floor of `tick` ms, and simulations that cost `stepMs`. */
function rig(stepMs: number, tick: number, phase = 0) {
  let t = phase;
  let steps = 0;
  let created = 0;
  let alive = 0;
  let maxAlive = 0;
  return {
    now: () => Math.floor(t / tick) * tick,
    create: () => {
      created++;
      alive++;
      maxAlive = Math.max(maxAlive, alive);
      return {
        step: () => {
          t += stepMs;
          steps++;
        },
        dispose: () => {
          alive--;
        },
      };
    },
    counts: () => ({ steps, created, alive, maxAlive }),
  };
}

describe('clockResolution', () => {
  it('finds the tick of a coarse clock, and calls a frozen one 1 ms', () => {
    let t = 0;
    const ticking = () => Math.floor((t += 0.0003) / 0.1) * 0.1;
    expect(clockResolution(ticking)).toBeCloseTo(0.1, 9);
    expect(clockResolution(() => 42, 1000)).toBe(1);
  });
});

describe('timeRuns with a 0.1 ms clock', () => {
  const TICK = 0.1;
  const STEPS = 30; // a Pong case of the Quick grid: 30 steps
  const STEP_MS = 0.001; // 1 µs per step: 30 µs per run, under a third of a tick

  it.each([0, 0.03, 0.0999])(
    'measures a 30 µs run to within 5 %% with a bounded number of runs (clock phase %s)',
    (phase) => {
      const r = rig(STEP_MS, TICK, phase);
      const minSpan = minSpanFor({ minRepeatMs: 1 }, TICK); // 20 ticks: 2 ms
      expect(minSpan).toBeCloseTo(MIN_TICKS * TICK, 12);
      const { msPerRun, runsPerSample } = timeRuns(r.create, STEPS, 1 / 60, 3, minSpan, r.now);
      const truth = STEPS * STEP_MS;
      expect(Math.abs(msPerRun - truth) / truth).toBeLessThan(0.05);
      // Each sample spans ≥ 2 ms: ≥ 67 runs; the whole measurement is a few samples' worth.
      expect(runsPerSample * truth).toBeGreaterThanOrEqual(minSpan);
      const { created, alive, maxAlive } = r.counts();
      expect(created * truth).toBeLessThan(6 * 1.5 * minSpan + 1); // not 3000 runs (90 ms)
      expect(created).toBeLessThan(600);
      expect(alive).toBe(0); // every simulation disposed
      expect(maxAlive).toBeLessThanOrEqual(MAX_BATCH);
    },
  );

  it('a run slower than the target span is timed alone, once per sample after the warm-up', () => {
    const r = rig(0.5, TICK); // 15 ms per run
    const { msPerRun, runsPerSample } = timeRuns(r.create, STEPS, 1 / 60, 3, 2, r.now);
    expect(runsPerSample).toBe(1);
    expect(msPerRun).toBeCloseTo(15, 6);
    expect(r.counts().created).toBe(4);
  });

  it('a clock that never moves stops at MAX_BATCH runs per sample (no endless growth)', () => {
    const r = rig(0, TICK);
    const { runsPerSample, msPerRun } = timeRuns(r.create, 5, 1 / 60, 1, 2, r.now);
    expect(runsPerSample).toBe(MAX_BATCH);
    expect(msPerRun).toBe(0);
  });

  it('a 1 ms clock asks for 20 ms spans, and still measures to 5 %', () => {
    const r = rig(STEP_MS, 1, 0.37);
    const minSpan = minSpanFor({ minRepeatMs: 1 }, 1);
    expect(minSpan).toBe(20);
    const { msPerRun } = timeRuns(r.create, STEPS, 1 / 60, 3, minSpan, r.now);
    expect(Math.abs(msPerRun - STEPS * STEP_MS) / (STEPS * STEP_MS)).toBeLessThan(0.05);
  });

  it('minRepeatMs 0 times single runs whatever the clock (the fake-clock tests rely on it)', () => {
    expect(minSpanFor({ minRepeatMs: 0 }, 0.1)).toBe(0);
    const r = rig(STEP_MS, TICK);
    expect(timeRuns(r.create, STEPS, 1 / 60, 3, 0, r.now).runsPerSample).toBe(1);
  });
});

describe('timeCase on a real method with a coarse clock', () => {
  it('ends and gives a positive cost for the fastest case of the Quick grid', () => {
    const scene = { ...buildScene('pong', 30), duration: 0.5 };
    const coarse = () => Math.floor(performance.now() / 0.1) * 0.1;
    const ns = timeCase('swept', scene, 1 / 60, { repeats: 3, minRepeatMs: 1 }, coarse, 0.1);
    expect(ns).toBeGreaterThan(0);
    expect(Number.isFinite(ns)).toBe(true);
  });
});
