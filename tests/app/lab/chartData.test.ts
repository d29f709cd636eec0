/**
 * The cost-against-error chart's data (src/app/lab/chartData.ts) with the student's method on it
 * (issue 11, item 4): "your code" rows become their own series beside the lab's methods, are
 * filtered like them, can sit on the Pareto front, and say their failure in the tooltip.
 */
import { describe, expect, it } from 'vitest';
import {
  chartPoints,
  costTick,
  describePoint,
  ERROR_FLOOR,
  errorTick,
  failureOf,
  paretoFront,
  type PointRow,
  yourCodePointRow,
} from '../../../src/app/lab/chartData';
import { powerText, timeLabel, YOUR_CODE } from '../../../src/app/lab/format';
import type { YourCodeRow } from '../../../src/student/protocol';

const mine = (over: Partial<YourCodeRow>): YourCodeRow => ({
  scene: 'paper-wall',
  speed: 3000,
  dt: 1 / 60,
  positionError: 48.5,
  failure: 'tunnel',
  tunnels: 1,
  contacts: 0,
  nsPerSimSecond: 2.5e4,
  failureBall: null,
  failureStep: null,
  ...over,
});

const lab = (over: Partial<PointRow>): PointRow => ({
  method: 'swept',
  speed: 3000,
  dt: 1 / 60,
  nsPerSimSecond: 9e4,
  positionError: 1e-13,
  failure: 'fine',
  ...over,
});

describe('your code on the cost-against-error chart', () => {
  it('a "your code" row keeps its measured numbers under the series "your code"', () => {
    const r = yourCodePointRow(mine({ speed: 30, positionError: 0.25, nsPerSimSecond: 7e3 }));
    expect(r).toEqual({
      method: YOUR_CODE,
      speed: 30,
      dt: 1 / 60,
      nsPerSimSecond: 7e3,
      positionError: 0.25,
      failure: 'tunnel',
    });
  });

  it('is its own series beside the methods, filtered as they are (no cost, or no finite error, no point)', () => {
    const byName = chartPoints([
      lab({}),
      lab({ method: 'discrete', positionError: 50, failure: 'tunnel' }),
      yourCodePointRow(mine({})),
      yourCodePointRow(mine({ speed: 30, positionError: 0, failure: 'fine' })),
      yourCodePointRow(mine({ speed: 300, nsPerSimSecond: 0 })),
      yourCodePointRow(mine({ speed: 600, positionError: Number.NaN })),
      yourCodePointRow(mine({ speed: 900, positionError: Number.POSITIVE_INFINITY })),
    ]);
    expect([...byName.keys()].sort()).toEqual(['discrete', 'swept', YOUR_CODE]);
    const yours = byName.get(YOUR_CODE)!;
    expect(yours.map((p) => p.row.speed)).toEqual([3000, 30]);
    // An exact answer (error 0) sits on the log axis's floor, not off the chart.
    expect(yours[1]!.x).toBe(ERROR_FLOOR);
    expect(yours[0]).toMatchObject({ x: 48.5, y: 2.5e4 });
  });

  it('can be on the Pareto front: cheaper than every method at the same error', () => {
    const pts = [
      ...chartPoints([
        lab({ positionError: 1e-3, nsPerSimSecond: 5e4 }),
        lab({ method: 'discrete', positionError: 1e-3, nsPerSimSecond: 3e4 }),
        yourCodePointRow(mine({ positionError: 1e-3, nsPerSimSecond: 1e4, failure: 'fine' })),
      ]).values(),
    ].flat();
    const front = paretoFront(pts);
    expect(front.map((p) => p.row.method)).toEqual([YOUR_CODE]);
  });

  it('a failed case says so in its tooltip (the chart draws it hollow from failureOf)', () => {
    const r = yourCodePointRow(mine({}));
    expect(failureOf(r)).toBe('tunnel');
    const d = describePoint(r);
    expect(d.title).toBe('your code');
    expect(d.lines).toContain('failure: went through a wall');
    expect(d.lines).toContain('step 1/60 s (50 radii per step)');
    // A lab row's capped outcome wins over its geometric failure, as before.
    expect(failureOf(lab({ failure: 'fine', outcome: 'capped' }))).toBe('capped');
    expect(describePoint(yourCodePointRow(mine({ failure: 'fine' }))).lines).toContain(
      'failure: none',
    );
  });
});

describe('the chart in units a student knows', () => {
  it('says computer time in ns, µs, ms or s', () => {
    expect(timeLabel(0)).toBe('0 ns');
    expect(timeLabel(250)).toBe('250 ns');
    expect(timeLabel(2.5e4)).toBe('25 µs');
    expect(timeLabel(1.52e6)).toBe('1.52 ms');
    expect(timeLabel(3e9)).toBe('3 s');
    expect(timeLabel(0.5)).toBe('0.5 ns');
  });

  it('labels only the decades of the log axes, and the exact floor as "exact"', () => {
    expect(costTick(1e3)).toBe('1 µs');
    expect(costTick(1e7)).toBe('10 ms');
    expect(costTick(2e7)).toBe('');
    expect(errorTick(1)).toBe('1');
    expect(errorTick(1e-2)).toBe('0.01');
    expect(errorTick(1e-6)).toBe('10⁻⁶');
    expect(errorTick(1e4)).toBe('10000');
    expect(errorTick(1e5)).toBe('10⁵');
    expect(errorTick(ERROR_FLOOR)).toBe('exact');
    expect(errorTick(3e-6)).toBe('');
    expect(powerText(-12)).toBe('10⁻¹²');
  });

  it("a point's lines say the cost per second of play and how far off it is", () => {
    const d = describePoint(lab({ nsPerSimSecond: 2.5e4, positionError: 0.5 }));
    expect(d.lines).toContain('computer time: 25 µs per second of play');
    expect(d.lines).toContain('off by up to 0.5 radii');
  });
});
