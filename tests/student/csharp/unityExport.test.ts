/**
 * "Download for Unity": four scripts, each with the student's code in place; the tabs that share
 * a script are spliced on the parsed tree; JavaScript tabs are carried as comments and named;
 * and every script the export gives compiles with the same compiler.
 */
import { describe, expect, it } from 'vitest';
import type { Exercise } from '../../../src/student/exercises';
import { CSHARP_STARTERS } from '../../../src/student/csharp/starters';
import { type TabCode, unityExport } from '../../../src/student/csharp/unityExport';
import { CORRECT } from './solutions';
import { build, compile, csharpParser } from './helpers';
import { checkExercise } from '../../../src/student/check';

const cs = (source: string): TabCode => ({ source, language: 'csharp' });

async function exported(tabs: Partial<Record<Exercise, TabCode>>) {
  return unityExport(tabs, await csharpParser());
}

describe('unityExport', () => {
  it('gives the four scripts, named for Assets/', async () => {
    const r = await exported({});
    expect(r.scripts.map((s) => s.name)).toEqual([
      'PongBall.cs',
      'Wall2D.cs',
      'Ball2D.cs',
      'Table2D.cs',
    ]);
    expect(r.needsCSharp).toEqual([]);
  });

  it('carries every C# answer, and each script still passes its exercises', async () => {
    const tabs = Object.fromEntries(Object.entries(CORRECT).map(([e, s]) => [e, cs(s)])) as Record<
      Exercise,
      TabCode
    >;
    const r = await exported(tabs);
    const text = (n: string) => r.scripts.find((s) => s.name === n)!.text;
    expect(text('Ball2D.cs')).toBe(CORRECT.isColliding);
    expect(text('Table2D.cs')).toBe(CORRECT.response);
    expect(text('PongBall.cs')).toContain('position.y = TopBoundary - Radius;');
    expect(text('PongBall.cs')).toContain('MoveBall();');
    expect(text('Wall2D.cs')).toContain('normalVec = Vector2.Perpendicular(wallVec).normalized;');
    for (const [name, exercises] of [
      ['PongBall.cs', ['boundary']],
      ['Wall2D.cs', ['wallVector', 'normalVector']],
      ['Ball2D.cs', ['isColliding']],
      ['Table2D.cs', ['response']],
    ] as const) {
      for (const e of exercises) {
        const r = checkExercise(e, (await build(e, text(name))).fn);
        expect(r.failed, `${name} for ${e}: ${r.error}`).toBe(0);
      }
    }
  });

  it('PongBall: the Update-order tab’s FixedUpdate replaces the Boundary tab’s, with MoveBall', async () => {
    const order = CSHARP_STARTERS.updateOrder.replace(
      '// Move the ball by its velocity',
      '// my order, café',
    );
    const r = await exported({ boundary: cs(CORRECT.boundary), updateOrder: cs(order) });
    const pong = r.scripts[0]!.text;
    expect(pong).toContain('// my order, café');
    expect(pong.match(/void FixedUpdate\(\)/g)).toHaveLength(1);
    expect(pong.match(/void MoveBall\(\)/g)).toHaveLength(1);
    expect(pong).toContain('Velocity.y = -Mathf.Abs(Velocity.y);');
    expect((await compile('boundary', pong)).ok).toBe(true);
  });

  it('Wall2D: the wallVec tab’s own wallVec line goes into the normalVec tab’s Start', async () => {
    const mine = CSHARP_STARTERS.wallVector.replace(
      '// wallVec = ...',
      'wallVec = (Vector2)top.position - (Vector2)bottom.position; // é',
    );
    const r = await exported({ wallVector: cs(mine), normalVector: cs(CORRECT.normalVector) });
    const wall = r.scripts[1]!.text;
    expect(wall).toContain('wallVec = (Vector2)top.position - (Vector2)bottom.position;');
    expect(wall).not.toContain('wallVec = top.position - bottom.position;');
    expect(wall).toContain('normalVec = Vector2.Perpendicular(wallVec).normalized;');
    expect((await compile('normalVector', wall)).ok).toBe(true);
  });

  it('a JavaScript tab: the starter with the JavaScript as a comment, and the tab named', async () => {
    const js = 'function isCollidingWith(ball, wall) {\n  return false;\n}';
    const r = await exported({ isColliding: { source: js, language: 'javascript' } });
    expect(r.needsCSharp).toEqual(['isColliding']);
    const ball = r.scripts[2]!.text;
    expect(ball.startsWith(CSHARP_STARTERS.isColliding)).toBe(true);
    expect(ball).toContain('// function isCollidingWith(ball, wall) {');
    expect((await compile('isColliding', ball)).ok).toBe(true);
  });

  it('a C# tab that does not parse is exported as written (it is the student’s text)', async () => {
    const broken = CORRECT.boundary.replace('TopBoundary - Radius;', 'TopBoundary - Radius');
    const r = await exported({
      boundary: cs(broken),
      updateOrder: cs(CSHARP_STARTERS.updateOrder),
    });
    expect(r.scripts[0]!.text).toBe(broken);
  });
});
