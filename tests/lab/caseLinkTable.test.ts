/**
 * A failing pool-break cell opens the pool page's table with the lab's rules at the step before
 * it failed (issue 10 item 4): the link holds the lab's balls after `failureStep` steps, in
 * metres, and one table step from there is the lab's failing step, with the ball through the
 * cushion where the mark says. Before the table had rules, the lab's frictionless break could
 * not be written into a table link, so these cells opened a fresh rack with no step or mark.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { encodeTableUrl, parseWorksheetUrl } from '../../src/app/poolUrl';
import { debuggerCase, failingBall } from '../../src/lab/caseLink';
import { runGrid, type Row } from '../../src/lab/run';
import { buildScene } from '../../src/lab/scenes';
import { chordCrossesWall } from '../../src/lab/metrics';
import { LAB_TABLE_RULES, sameRules, stepTable } from '../../src/sim/pool';

let row: Row;
beforeAll(async () => {
  // discrete at 3000 r/s and dt 1/60: 50 radii per step, so the break's first contacts tunnel.
  const { rows } = await runGrid(
    {
      scenes: ['pool-break'],
      methods: ['discrete'],
      speeds: [3000],
      dts: [1 / 60],
      repeats: 1,
      minRepeatMs: 0,
      durationScale: 0.5,
    },
    { now: () => performance.now() },
  );
  row = rows[0]!;
}, 60_000);

describe('a failing pool-break cell on the table', () => {
  it('the row keeps the balls before and after its first failing step', () => {
    expect(row.failure).toBe('tunnel');
    expect(row.failureStep).toBeGreaterThanOrEqual(0);
    expect(row.failureBalls).toHaveLength(16);
    expect(row.failureAfter).toHaveLength(16);
  });

  it('opens at that step, paused, with the lab rules, and reads back to the bit', () => {
    const c = debuggerCase(row);
    if (c.scene !== 'pool') throw new Error('expected the table');
    const r = c.table.table.dimensions.ballRadius;
    expect(sameRules(c.table.rules, LAB_TABLE_RULES)).toBe(true);
    expect(c.table.steps).toBe(row.failureStep);
    expect(c.table.time).toBe(row.failureStep! * row.dt);
    expect(c.table.method).toBe('discrete');
    c.table.balls.forEach((b, i) => {
      expect(b.position.x).toBe(row.failureBalls![i]!.position.x * r);
      expect(b.velocity.y).toBe(row.failureBalls![i]!.velocity.y * r);
    });
    const url = encodeTableUrl(c.table, { paused: true, mark: c.mark! });
    expect(url).toMatch(/[?&]rules=lab(&|$)/);
    const parsed = parseWorksheetUrl(url);
    expect(parsed.problems).toEqual([]);
    expect(parsed.spec.paused).toBe(true);
    expect(parsed.table!.balls).toEqual(c.table.balls);
    expect(sameRules(parsed.table!.rules, LAB_TABLE_RULES)).toBe(true);
    expect(parsed.mark).toEqual(c.mark);
  });

  it("one table step later is the lab's failing step: the marked ball is through the cushion", () => {
    const c = debuggerCase(row);
    if (c.scene !== 'pool' || !c.mark) throw new Error('expected a marked table');
    const scene = buildScene('pool-break', 3000);
    const f = failingBall(scene, row.failureBalls!, row.failureAfter!, 'tunnel')!;
    expect(f.kind).toBe('tunnel');
    const r = c.table.table.dimensions.ballRadius;
    const next = stepTable(parseWorksheetUrl(encodeTableUrl(c.table)).table!).state;
    expect(next.steps).toBe(row.failureStep! + 1);
    // The failing ball: its chord crossed a cushion, and the closed table counts it escaped at
    // the mark (the crossing point).
    const failed = next.balls[f.ball]!;
    expect(failed.escaped).toBe(true);
    expect(next.escapes).toBe(1);
    expect(
      Math.hypot(failed.position.x - c.mark.at.x, failed.position.y - c.mark.at.y),
    ).toBeLessThan(1e-9);
    const before = row.failureBalls![f.ball]!.position;
    const after = row.failureAfter![f.ball]!.position;
    expect(scene.walls.some((w) => chordCrossesWall(before, after, w))).toBe(true);
    // Every other ball is where the lab put it, to rounding (one code path: advanceBalls).
    next.balls.forEach((b, i) => {
      if (i === f.ball) return;
      const lab = row.failureAfter![i]!.position;
      expect(Math.hypot(b.position.x - lab.x * r, b.position.y - lab.y * r)).toBeLessThan(1e-12);
    });
  });
});
