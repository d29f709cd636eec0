/** A map cell's link must open the exact case in the pool debugger: it parses back unchanged. */
import { describe, expect, it } from 'vitest';
import { encodeWorksheetUrl, parseWorksheetUrl } from '../../src/app/poolUrl';
import { debuggerCase, debuggerMethod } from '../../src/lab/caseLink';
import type { Row } from '../../src/lab/run';
import { buildScene } from '../../src/lab/scenes';

/** The query the lab page links to (as lab.ts builds it). */
function caseQuery(row: Pick<Row, 'scene' | 'method' | 'speed' | 'dt' | 'failureBalls'>): string {
  const c = debuggerCase(row);
  return c.scene === 'pool' ? c.query : encodeWorksheetUrl(c.spec);
}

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

  it('opens the pool break on the full table', () => {
    const url = caseQuery({
      scene: 'pool-break',
      method: 'discrete',
      speed: 600,
      dt: 0.01,
      failureBalls: null,
    });
    const parsed = parseWorksheetUrl(url);
    expect(parsed.scene).toBe('pool');
    expect(parsed.problems).toEqual([]);
    expect(parsed.spec.method).toBe('discrete');
  });

  it('maps lab methods onto the debugger methods', () => {
    expect(debuggerMethod('pushout')).toEqual({ method: 'pushout' });
    expect(debuggerMethod('substep-16')).toEqual({ method: 'substep', substeps: 16 });
    expect(debuggerMethod('auto')).toEqual({ method: 'swept' });
  });
});
