/**
 * The six exercises in C# end to end, as the page runs them: the Unity script compiled, its
 * program run in the sealed sandbox's script (a vm realm), the answers judged by the page's judge
 * with the float tolerance. A correct Unity answer passes every case; each starter fails; the
 * usual mistakes fail on the same cases with the same hints as their JavaScript twins
 * (tests/student/solutions.ts MUTANTS), checked through the same sandbox.
 */
import { describe, expect, it } from 'vitest';
import { EXERCISES, type Exercise } from '../../../src/student/exercises';
import type { Case } from '../../../src/student/cases';
import { type ExerciseReport, expectedFor } from '../../../src/student/judge';
import { CSHARP_STARTERS } from '../../../src/student/csharp/starters';
import { MUTANTS, SOLUTIONS } from '../solutions';
import { checkInNode } from '../../app/student/realmNode';
import { CORRECT, LINE_TEST, TWINS } from './solutions';
import { build, check, compile } from './helpers';

const failing = (r: ExerciseReport) =>
  r.cases.filter((c) => !c.ok && !c.challenge).map((c) => `${c.name}: ${c.hint}`);
/**
 * The same, with the numbers a hint quotes masked: a C# program computes in float, so a wrong
 * answer's value differs from its JavaScript twin's in the round-off (2.4e-7 against 1.1e-16).
 */
const failingShape = (r: ExerciseReport) =>
  failing(r).map((line) => line.replace(/-?\d+(\.\d+)?(e[-+]?\d+)?/g, '#'));

describe('correct Unity answers pass every case', () => {
  it.each(EXERCISES)('%s', async (exercise) => {
    const r = await check(exercise, CORRECT[exercise]);
    expect(failing(r)).toEqual([]);
    expect(r.outcome.kind).toBe('pass');
    expect(r.error).toBeNull();
    expect(r.passed).toBeGreaterThan(0);
  });
  it("the worksheet's line test |n·(p − center)| <= Radius passes IsCollidingWith", async () => {
    const r = await check('isColliding', LINE_TEST);
    expect(failing(r)).toEqual([]);
    expect(r.outcome.kind).toBe('pass');
  });
  it('reports the same counts as the JavaScript answer', async () => {
    for (const exercise of EXERCISES) {
      const cs = await check(exercise, CORRECT[exercise]);
      const js = checkInNode(exercise, SOLUTIONS[exercise]);
      expect([cs.passed, cs.failed, cs.cases.length], exercise).toEqual([
        js.passed,
        js.failed,
        js.cases.length,
      ]);
    }
  });
});

describe('each starter compiles and fails until it is completed', () => {
  it.each(EXERCISES.filter((e) => e !== 'updateOrder'))('%s', async (exercise) => {
    const c = await compile(exercise, CSHARP_STARTERS[exercise]);
    expect(c.ok, c.ok ? '' : c.message).toBe(true);
    const r = await check(exercise, CSHARP_STARTERS[exercise]);
    expect(r.outcome.kind).toBe('fail');
    expect(r.failed).toBeGreaterThan(0);
  });
  it('updateOrder: the starter is the worksheet’s own order, which passes', async () => {
    expect((await check('updateOrder', CSHARP_STARTERS.updateOrder)).outcome.kind).toBe('pass');
  });
});

describe('the update order (Q3c)', () => {
  it('check then move fails, naming the order; FixedUpdate called them in that order', async () => {
    const swapped = CSHARP_STARTERS.updateOrder.replace(
      /MoveBall\(\);([\s\S]*?)HandleBoundaryCollision\(\);/,
      'HandleBoundaryCollision();$1MoveBall();',
    );
    const bad = await check('updateOrder', swapped);
    expect(bad.outcome.kind).toBe('fail');
    expect(failing(bad)[0]).toMatch(/check after moving/i);
    const { fn, calls } = await build('updateOrder', swapped);
    fn(
      { position: { x: 0, y: 0 }, velocity: { x: 1, y: 1 }, radius: 0.25 },
      { min: { x: -8, y: -4.5 }, max: { x: 8, y: 4.5 } },
      0.02,
    );
    expect(calls()).toEqual(['handleBoundaryCollision', 'moveBall']);
  });
});

describe('the usual mistakes fail on the same cases with the same hints as in JavaScript', () => {
  for (const twin of TWINS) {
    const js = MUTANTS.find((m) => m.exercise === twin.exercise && m.name === twin.name);
    it(`${twin.exercise}: ${twin.name}`, async () => {
      expect(js, 'its JavaScript twin in tests/student/solutions.ts').toBeDefined();
      const want = checkInNode(twin.exercise, js!.source);
      const got = await check(twin.exercise, twin.source);
      expect(got.outcome.kind).toBe('fail');
      expect(failingShape(got)).toEqual(failingShape(want));
      expect(failing(got)[0]).toMatch(js!.hint);
    });
  }
});

describe('other outcomes are named as in JavaScript', () => {
  it('a script of comments only is an empty tab: never a pass', async () => {
    const r = await check('wallVector', '// nothing yet\n/* still nothing */\n');
    expect(r.outcome.kind).toBe('empty');
    expect(r.error).toMatch(/empty/);
  });
  it('a syntax error has its line and column, and no case runs', async () => {
    const r = await check(
      'wallVector',
      CORRECT.wallVector.replace('bottom.position;', 'bottom.position'),
    );
    expect(r.outcome).toMatchObject({ kind: 'syntax' });
    expect(r.outcome.line).toBeGreaterThan(0);
    expect(r.error).toMatch(/Wall2D\.cs\(\d+,\d+\): error CS1002: ; expected/);
    expect(r.cases.every((c) => c.status === 'not-run')).toBe(true);
  });
  it('something outside the subset is refused, never run', async () => {
    const src = `using System.Collections.Generic;\n${CORRECT.response.replace(
      'Vector2 vi = white_ball.Velocity;',
      'Vector2 vi = white_ball.Velocity;\n            List<Vector2> seen = new List<Vector2>();',
    )}`;
    const r = await check('response', src);
    expect(r.outcome.kind).toBe('syntax');
    expect(r.error).toMatch(/not supported in these exercises/);
  });
  it('a NullReferenceException names the C# line it happened on', async () => {
    const src = CORRECT.wallVector.replace(
      'wallVec = top.position - bottom.position;',
      'top = null;\n        wallVec = top.position - bottom.position;',
    );
    const line = src.split('\n').findIndex((l) => l.includes('wallVec = top.position')) + 1;
    const r = await check('wallVector', src);
    expect(r.outcome).toMatchObject({ kind: 'exception', line });
    expect(r.error).toMatch(
      new RegExp(
        `threw NullReferenceException: Object reference not set .* at line ${line}, on the case`,
      ),
    );
  });
  it('Debug.Log lines reach the console once per case, with the script and line', async () => {
    const r = await check('response', CORRECT.response);
    const hits = r.cases.length; // the ball is put on the wall: every case logs once
    expect(r.log.length).toBe(hits);
    expect(r.log[0]).toMatch(/^\[Table2D\.cs:\d+\] Collision detected$/);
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
    const r = await check('response', src);
    expect(failing(r)).toEqual([]);
  });
});

describe('a wall of zero length (its top dragged onto its bottom)', () => {
  const POINT = { a: { x: 1, y: 1 }, b: { x: 1, y: 1 } };
  const zeroCase = (exercise: Exercise, args: unknown[]): Case => ({
    exercise,
    name: 'zero length',
    args,
    tags: [],
  });
  it("normalVec is Unity's (0, 0), which is what the judge expects", async () => {
    const { fn } = await build('normalVector', CORRECT.normalVector);
    expect(fn(POINT)).toEqual({ x: 0, y: 0 });
    expect(expectedFor(zeroCase('normalVector', [POINT]))).toEqual({ x: 0, y: 0 });
  });
  it('the response leaves vi as it is, as the judge expects', async () => {
    const { fn } = await build('response', CORRECT.response);
    const vi = { x: 3, y: -2 };
    expect(fn(vi, POINT)).toEqual(vi);
    expect(expectedFor(zeroCase('response', [vi, POINT]))).toEqual(vi);
  });
});
