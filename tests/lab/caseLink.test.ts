/**
 * A map cell's link must open the exact case in the pool debugger, at the step before it failed,
 * with the handles and the mark on the wall it failed at: it parses back unchanged.
 */
import { describe, expect, it } from 'vitest';
import { encodeTableUrl, encodeWorksheetUrl, parseWorksheetUrl } from '../../src/app/poolUrl';
import { debuggerCase, debuggerMethod, failingStep } from '../../src/lab/caseLink';
import { buildScene } from '../../src/lab/scenes';
import { LAB_TABLE_RULES, sameRules } from '../../src/sim/pool';

type CaseRow = Parameters<typeof debuggerCase>[0];

/** The worksheet part of the query the lab page links to (as src/app/lab/maps.ts builds it). */
function caseQuery(row: CaseRow): string {
  const c = debuggerCase(row);
  return c.scene === 'pool' ? encodeTableUrl(c.table) : encodeWorksheetUrl(c.spec);
}

const TOP_WALL = { a: { x: 20, y: 12 }, b: { x: -20, y: 12 } }; // pong's top wall (CCW table)

describe('debuggerCase', () => {
  it('opens the ball just before the failure with every wall, the method and dt, paused', () => {
    const ball = { position: { x: 1.5, y: -2.25 }, velocity: { x: 3000, y: -7.5 }, radius: 1 };
    const url = caseQuery({
      scene: 'pong',
      method: 'substep-8',
      speed: 3000,
      dt: 1 / 60,
      failureBalls: [ball],
    });
    expect(url.startsWith('?scene=worksheet&')).toBe(true);
    const parsed = parseWorksheetUrl(url);
    expect(parsed.problems).toEqual([]);
    expect(parsed.fellBack).toBe(false);
    const s = parsed.spec;
    expect(s.ball).toEqual(ball.position);
    expect(s.velocity).toEqual(ball.velocity);
    expect(s.radius).toBe(1);
    expect(s.method).toBe('substep');
    expect(s.substeps).toBe(8);
    expect(s.dt).toBe(1 / 60);
    expect(s.paused).toBe(true);
    expect(1 + s.walls.length).toBe(buildScene('pong', 3000).walls.length);
  });

  it('puts the handles and a tunnel mark where a discrete step crosses the wall', () => {
    // 10.5 radii up, 600 r/s up, dt 1/60: the step moves 10 radii, to y = 20.5, past the top
    // wall at y = 12 without ever overlapping it at a step's end, so discrete tunnels at (0, 12).
    const ball = { position: { x: 0, y: 10.5 }, velocity: { x: 0, y: 600 }, radius: 1 };
    const c = debuggerCase({
      scene: 'pong',
      method: 'discrete',
      speed: 600,
      dt: 1 / 60,
      failureBalls: [ball],
      failure: 'tunnel',
      failureStep: 7,
    });
    if (c.scene !== 'worksheet') throw new Error('expected a worksheet case');
    expect(c.spec.wall).toEqual(TOP_WALL);
    expect(c.mark?.kind).toBe('tunnel');
    expect(c.mark?.at.x).toBeCloseTo(0, 12);
    expect(c.mark?.at.y).toBeCloseTo(12, 12);
    // The view holds the ball after the failing step (so one Step shows it past the wall).
    expect(c.spec.table!.max.y).toBeGreaterThanOrEqual(20.5);
    expect(encodeWorksheetUrl(c.spec, { mark: c.mark! })).toMatch(/&mark=tunnel,/);
  });

  it('marks where the ball should have bounced for the exact methods and the engines', () => {
    // matter-js opens as swept; the exact contact of this step is with the top wall at y = 12 − r.
    const ball = { position: { x: 3, y: 10.5 }, velocity: { x: 0, y: 600 }, radius: 1 };
    const f = failingStep(buildScene('pong', 600), ball, 'matter-js', 1 / 60, 'tunnel');
    expect(f.kind).toBe('tunnel');
    expect(f.at.x).toBeCloseTo(3, 12);
    expect(f.at.y).toBeCloseTo(12, 12); // the contact point on the wall
    expect(buildScene('pong', 600).walls[f.wall]).toEqual(TOP_WALL);
  });

  it('names sticking "stuck" and escapes "escaped", and marks nothing on a fine case', () => {
    const ball = { position: { x: 0, y: 10.9 }, velocity: { x: 0, y: 1 }, radius: 1 };
    const stuck = debuggerCase({
      scene: 'pong',
      method: 'swept',
      speed: 30,
      dt: 1 / 60,
      failureBalls: [ball],
      failure: 'sticking',
      failureStep: 3,
    });
    expect(stuck.mark?.kind).toBe('stuck');
    const fine = debuggerCase({
      scene: 'pong',
      method: 'swept',
      speed: 30,
      dt: 1 / 60,
      failureBalls: null,
      failure: 'fine',
      failureStep: null,
    });
    expect(fine.mark).toBeNull();
    const escapeMark = failingStep(buildScene('pong', 30), ball, 'swept', 1 / 60, 'escape');
    expect(escapeMark.kind).toBe('escaped');
  });

  it('opens a case that never failed at its start, and the engines as swept', () => {
    const url = caseQuery({
      scene: 'paper-wall',
      method: 'planck-bullet',
      speed: 600,
      dt: 0.01,
      failureBalls: null,
    });
    const s = parseWorksheetUrl(url).spec;
    expect(s.ball).toEqual(buildScene('paper-wall', 600).balls[0]!.position);
    expect(s.method).toBe('swept');
  });

  it('opens a break that never failed at its start on the table with the lab rules', () => {
    const c = debuggerCase({
      scene: 'pool-break',
      method: 'substep-4',
      speed: 600,
      dt: 0.01,
      failureBalls: null,
      failure: 'fine',
    });
    if (c.scene !== 'pool') throw new Error('expected the full table');
    expect(c.mark).toBeNull();
    expect(c.table.steps).toBe(0);
    expect(sameRules(c.table.rules, LAB_TABLE_RULES)).toBe(true);
    expect(c.table.method).toBe('substep');
    expect(c.table.substeps).toBe(4);
    expect(c.table.dt).toBe(0.01);
    const r = c.table.table.dimensions.ballRadius;
    const start = buildScene('pool-break', 600).balls;
    expect(c.table.balls.map((b) => b.position.x / r)).toEqual(
      start.map((b) => expect.closeTo(b.position.x, 9)),
    );
  });

  it('maps lab methods onto the debugger methods', () => {
    expect(debuggerMethod('pushout')).toEqual({ method: 'pushout' });
    expect(debuggerMethod('substep-16')).toEqual({ method: 'substep', substeps: 16 });
    expect(debuggerMethod('auto')).toEqual({ method: 'swept' });
  });
});
