/**
 * scripts/measureJobWork.ts's reading of a run: which job each worker held and when, from the
 * cases' arrival times alone (the pool deals the next job to the first worker free), and the
 * table it fits from many pages. Hand-made arrivals; nothing is timed.
 */
import { describe, expect, it } from 'vitest';
import { fit, jobSpans, type JobWorkRecord } from '../../scripts/measureJobWork';

describe('jobSpans', () => {
  it('starts the first jobs at 0 and each later job when a worker came free', () => {
    // Two workers: A and B start at once; A ends at 2 s, so C starts then; B ends at 3 s and
    // D starts then; C's and D's first cases come after their starts.
    const arrivals: [number, string][] = [
      [1, 'A'],
      [1.5, 'B'],
      [2, 'A'],
      [2.5, 'C'],
      [3, 'B'],
      [4, 'C'],
      [3.5, 'D'],
      [5, 'D'],
    ];
    expect(jobSpans(arrivals, 2)).toEqual([
      { job: 'A', start: 0, end: 2, first: true },
      { job: 'B', start: 0, end: 3, first: true },
      { job: 'C', start: 2, end: 4, first: false },
      { job: 'D', start: 3, end: 5, first: false },
    ]);
  });

  it('on one worker each job starts where the one before it ended', () => {
    const spans = jobSpans(
      [
        [1, 'A'],
        [2, 'B'],
        [4, 'C'],
      ],
      1,
    );
    expect(spans.map((s) => [s.start, s.end, s.first])).toEqual([
      [0, 1, true],
      [1, 2, false],
      [2, 4, false],
    ]);
  });
});

describe('fit', () => {
  const page = (unit: number, scale: number): JobWorkRecord => ({
    grid: 'scene:pong',
    load: 10,
    workers: 2,
    estimate: 1,
    runSeconds: 4 * scale,
    readyMs: 12 * unit,
    startupMs: [100, 100],
    compileMs: [[2 * unit], [2 * unit]],
    timedMs: [
      [unit, unit],
      [unit, unit],
    ],
    stepsPerSecond: 1e6,
    arrivals: [
      [2 * scale, 'pong@30'],
      [4 * scale, 'pong@3000'],
    ],
  });

  it("gives each job's work in probe units, the median over pages", () => {
    // Each worker's runs: 2u, u, u, a mean of 4u/3. With u = 375 ms, a unit of 0.5 s: the
    // jobs took 2 s and 4 s, 4 and 8 units; on a page twice as slow in both, the same.
    const lines = fit([page(375, 1), page(750, 2), page(375, 1)]);
    expect(lines).toContain('  pong@30: 4.00 (3), -');
    expect(lines).toContain('  pong@3000: 8.00 (3), -');
    expect(lines.at(-1)).toBe(
      'probe wait in units: 9.00 (3); calibration steps per unit: 500000.00 (3)',
    );
  });
});
