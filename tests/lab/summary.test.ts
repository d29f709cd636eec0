/** The summary pairs cells side by side and says why a position-error target was missed. */
import { describe, expect, it } from 'vitest';
import type { Row } from '../../src/lab/run';
import { cellRatios, summarise } from '../../src/lab/summary';

function row(over: Partial<Row>): Row {
  return {
    scene: 'pong',
    method: 'swept',
    speed: 30,
    dt: 1 / 60,
    nsPerSimSecond: 100,
    positionError: 1e-12,
    tunnels: 0,
    escapes: 0,
    maxPenetration: 0,
    energyDrift: 0,
    sticks: 0,
    angleError: 0,
    contacts: 3,
    bounces: 3,
    pathLength: 60,
    steps: 120,
    failure: 'fine',
    outcome: 'fine',
    stats: {},
    failureBalls: null,
    failureStep: null,
    sensitivity: 1,
    maxContactsPerStep: 1,
    ...over,
  };
}

describe('summarise', () => {
  it('divides the costs of the same cell only', () => {
    const rows = [
      row({ method: 'swept', speed: 30, nsPerSimSecond: 300 }),
      row({ method: 'discrete', speed: 30, nsPerSimSecond: 100 }),
      row({ method: 'swept', speed: 600, nsPerSimSecond: 100 }),
      row({ method: 'discrete', speed: 600, nsPerSimSecond: 400 }),
      row({ method: 'discrete', speed: 3000, nsPerSimSecond: 1 }), // no swept partner: ignored
    ];
    expect(cellRatios(rows, 'pong', 'swept', 'discrete').sort()).toEqual([0.25, 3]);
    const q = summarise(rows).ratios.find((r) => r.a === 'swept' && r.b === 'discrete')!;
    expect(q.mean).toBeCloseTo(Math.sqrt(0.75), 12); // geometric mean of 3 and 0.25
    expect(q.worst).toBe(3);
    const t = summarise(rows).targets.find((x) => x.name.includes('2× discrete on pong'))!;
    expect(t.holds).toBe(true);
  });

  it('tells chaotic and bounce-capped misses apart from real ones', () => {
    const rows = [
      row({ positionError: 50, pathLength: 1e4, sensitivity: 1e13 }), // chaotic
      row({ method: 'auto', positionError: 20, pathLength: 3e4, maxContactsPerStep: 256 }), // capped
      row({ speed: 600, positionError: 1, pathLength: 100 }), // a real miss
      row({ speed: 3000, tunnels: 1, failure: 'tunnel' }),
    ];
    const targets = summarise(rows).targets;
    const pos = targets.find((t) => t.name.includes('position error'))!;
    expect(pos.holds).toBe(false);
    expect(pos.detail).toMatch(/of the 3 misses, 1 are chaotic/);
    expect(pos.detail).toMatch(/1 have 256 or more exact bounces/);
    expect(pos.detail).toMatch(/1 other \(swept pong 600 r\/s/);
    expect(targets.find((t) => t.name.includes('tunnels'))!.holds).toBe(false);
  });

  it('says every target in plain words, and explains each miss', () => {
    const rows = [
      row({ speed: 600, positionError: 50, pathLength: 1e4, sensitivity: 1e13 }), // chaotic: a miss
      row({ method: 'discrete', nsPerSimSecond: 10, failure: 'tunnel', tunnels: 3 }),
      row({ method: 'swept', speed: 30, nsPerSimSecond: 300 }),
    ];
    const targets = summarise(rows).targets;
    expect(targets.length).toBeGreaterThan(3);
    for (const t of targets) {
      expect(t.goal.length).toBeGreaterThan(20);
      expect(t.finding).toMatch(/^(Met|Not met)/);
      // No developer shorthand on the page: no "✗", no "fails", no "1e-6", no "geometric mean".
      for (const text of [t.goal, t.finding, t.why ?? '']) {
        expect(text).not.toMatch(/✗|\bfails?\b|1e-\d|geometric/);
      }
      if (!t.holds) expect(t.why, t.name).toBeTruthy();
    }
    const pos = targets.find((t) => t.name.includes('position error'))!;
    expect(pos.why).toMatch(/chaotic/);
    // swept 300 against discrete 10 on pong: 30 times as long, over the goal of 2.
    const cost = targets.find((t) => t.name.includes('2× discrete on pong'))!;
    expect(cost.holds).toBe(false);
    expect(cost.finding).toMatch(/30 times as long as discrete/);
    expect(cost.why).toMatch(/less work/);
  });
});
