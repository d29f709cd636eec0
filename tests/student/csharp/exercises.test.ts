/**
 * The six exercises in C# end to end: the Unity script compiled, run as the sealed realm runs
 * it, and checked by the same checkExercise as JavaScript answers. A correct Unity answer passes
 * every case; each starter fails; the usual mistakes fail with the JavaScript hints.
 */
import { describe, expect, it } from 'vitest';
import { checkExercise, orderOf } from '../../../src/student/check';
import { EXERCISES, type Exercise } from '../../../src/student/exercises';
import { CSHARP_STARTERS } from '../../../src/student/csharp/starters';
import { CORRECT, boundary, normal, response } from './solutions';
import { build, compile } from './helpers';

async function report(exercise: Exercise, source: string) {
  const { fn } = await build(exercise, source);
  return checkExercise(exercise, fn);
}

describe('correct Unity answers pass every case', () => {
  it.each(EXERCISES)('%s', async (exercise) => {
    const r = await report(exercise, CORRECT[exercise]);
    expect(r.error).toBeNull();
    expect(r.cases.filter((c) => !c.ok).map((c) => `${c.name}: ${c.hint}`)).toEqual([]);
    expect(r.passed).toBeGreaterThan(0);
  });
});

describe('each starter compiles and fails until it is completed', () => {
  it.each(EXERCISES.filter((e) => e !== 'updateOrder'))('%s', async (exercise) => {
    const c = await compile(exercise, CSHARP_STARTERS[exercise]);
    expect(c.ok, c.ok ? '' : c.message).toBe(true);
    const r = await report(exercise, CSHARP_STARTERS[exercise]);
    expect(r.failed).toBeGreaterThan(0);
  });
});

describe('the update order (Q3c)', () => {
  it('move then check passes; check then move fails, naming the order', async () => {
    const ok = await report('updateOrder', CSHARP_STARTERS.updateOrder);
    expect(ok.failed).toBe(0);
    const swapped = CSHARP_STARTERS.updateOrder.replace(
      /MoveBall\(\);([\s\S]*?)HandleBoundaryCollision\(\);/,
      'HandleBoundaryCollision();$1MoveBall();',
    );
    const bad = await report('updateOrder', swapped);
    expect(bad.failed).toBeGreaterThan(0);
    expect(bad.cases.find((c) => !c.ok)!.hint).toMatch(/Check after moving \(Q3c\)/);
    const { fn, env } = await build('updateOrder', swapped);
    expect(orderOf(fn, env)).toEqual({ order: 'check-then-move' });
  });
});

describe('the usual mistakes get the JavaScript hints', () => {
  const hintOf = async (exercise: Exercise, source: string) =>
    (await report(exercise, source)).cases.find((c) => !c.ok)?.hint ?? 'passed';

  it('a normal not normalised', async () => {
    expect(
      await hintOf('normalVector', normal('normalVec = Vector2.Perpendicular(wallVec);')),
    ).toMatch(/Not normalised/);
  });
  it('a normal along the wall', async () => {
    expect(await hintOf('normalVector', normal('normalVec = wallVec.normalized;'))).toMatch(
      /Wrong axis/,
    );
  });
  it('vf = vi', async () => {
    expect(await hintOf('response', response('Vector2 vf = vi;'))).toMatch(/vf = vi/);
  });
  it('P added once', async () => {
    const src = response(
      'Vector2 n = Vector2.Perpendicular(wall.wallVec).normalized; Vector2 P = Vector2.Dot(-vi, n) * n; Vector2 vf = P + vi;',
    );
    expect(await hintOf('response', src)).toMatch(/P was added once/);
  });
  it('a flipped velocity left inside the wall', async () => {
    const src = boundary('if (position.y + Radius >= TopBoundary) { Velocity.y = -Velocity.y; }');
    expect(await hintOf('boundary', src)).toMatch(/left inside the wall/);
  });
  it('< for <= in IsCollidingWith', async () => {
    const src = CORRECT.isColliding.replace('d <= Radius', 'd < Radius');
    expect(await hintOf('isColliding', src)).toMatch(/`<` for `<=`/);
  });
});

describe("a Walls array, as the worksheet's Table2D has", () => {
  it('foreach over the walls, with .Length, passes', async () => {
    const src = CORRECT.response
      .replace('public Wall2D wall;', 'public Wall2D[] walls;')
      .replace(
        'if (white_ball.IsCollidingWith(wall))',
        'if (walls.Length < 1) return;\n        foreach (Wall2D wall in walls)\n        if (white_ball.IsCollidingWith(wall))',
      );
    const r = await report('response', src);
    expect(r.cases.filter((c) => !c.ok).map((c) => c.hint)).toEqual([]);
  });
});
