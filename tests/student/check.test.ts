/**
 * The checks through the sandbox (tests/app/student/realmNode.ts runs the page's sandbox script
 * in a vm realm): right answers pass, each mutant fails with a hint that names what differs, the
 * starters run and fail until completed, the cases are seeded and immune to a function that
 * changes its arguments, and the worksheet's own line test passes IsCollidingWith (the segment is
 * a "beyond the worksheet" challenge, counted apart).
 */
import { describe, expect, it } from 'vitest';
import { casesFor } from '../../src/student/cases';
import { EXERCISES } from '../../src/student/exercises';
import { STARTERS } from '../../src/student/starters';
import { checkInNode } from '../app/student/realmNode';
import { MUTANTS, SOLUTIONS } from './solutions';

describe('reference solutions written as a student would', () => {
  for (const exercise of EXERCISES) {
    it(`${exercise}: passes every case`, () => {
      const report = checkInNode(exercise, SOLUTIONS[exercise]);
      const failing = report.cases
        .filter((c) => !c.ok && !c.challenge)
        .map((c) => `${c.name}: ${c.hint}`);
      expect(failing).toEqual([]);
      expect(report.error).toBeNull();
      expect(report.outcome.kind).toBe('pass');
      expect(report.passed).toBe(casesFor(exercise).filter((c) => !c.challenge).length);
    });
  }
});

describe('mutants: each fails at least one case, with a hint that names what differs', () => {
  for (const m of MUTANTS) {
    it(`${m.exercise}: ${m.name}`, () => {
      const report = checkInNode(m.exercise, m.source);
      const failing = report.cases.filter((c) => !c.ok && !c.challenge);
      expect(failing.length).toBeGreaterThan(0);
      expect(report.outcome.kind).not.toBe('pass');
      const hints = failing.map((c) => c.hint ?? '');
      expect(
        hints.some((h) => m.hint.test(h)),
        hints.join('\n'),
      ).toBe(true);
    });
  }
});

describe('starters', () => {
  for (const exercise of EXERCISES) {
    it(`${exercise}: compiles, defines its function and (except the update order) fails until completed`, () => {
      const report = checkInNode(exercise, STARTERS[exercise]);
      expect(report.error).toBeNull();
      if (exercise === 'updateOrder') expect(report.outcome.kind).toBe('pass');
      else expect(report.outcome.kind).toBe('fail');
    });
  }
});

describe('case sets', () => {
  it('cover the edge cases the worksheet needs', () => {
    const tags = new Set(EXERCISES.flatMap((e) => casesFor(e).flatMap((c) => c.tags)));
    for (const t of [
      'wallEnd',
      'touching',
      'vertical',
      'zeroSpeed',
      'random',
      'scoring',
    ] as const) {
      expect(tags.has(t), t).toBe(true);
    }
    expect(casesFor('response').some((c) => c.property === 'speedKept')).toBe(true);
    expect(casesFor('response').some((c) => c.property === 'normalReversed')).toBe(true);
  });

  it('are the same on every call (seeded), and a student changing its arguments changes nothing', () => {
    const before = JSON.stringify(casesFor('response'));
    const r = checkInNode(
      'response',
      'function collisionResponse(vi, wall) { vi.x = 1e9; wall.a.x = 7; return vi; }',
    );
    expect(r.outcome.kind).toBe('fail');
    expect(JSON.stringify(casesFor('response'))).toBe(before);
  });
});

describe('shape and exceptions name what went wrong', () => {
  const wall = (body: string) => `function wallVector(wall) { ${body} }`;
  it('NaN names the field', () => {
    expect(
      checkInNode('response', 'function collisionResponse() { return { x: NaN, y: 1 }; }').error,
    ).toMatch(/collisionResponse's result\.x is NaN/);
  });
  it('a string, nothing, a number for a boolean', () => {
    expect(checkInNode('wallVector', wall("return 'up';")).error).toMatch(/a string \("up"\)/);
    expect(checkInNode('wallVector', wall('return;')).error).toMatch(/nothing \(undefined\)/);
    expect(checkInNode('isColliding', 'function isCollidingWith() { return 1; }').error).toMatch(
      /the number 1: return true or false/,
    );
  });
  it('a boundary answer missing its velocity names result.velocity', () => {
    const r = checkInNode(
      'boundary',
      'function handleBoundaryCollision(b) { return { position: b.position }; }',
    );
    expect(r.error).toMatch(/handleBoundaryCollision's result\.velocity is nothing/);
  });
  it('an exception names the function, the line and the case', () => {
    const r = checkInNode(
      'response',
      'function collisionResponse(vi) {\n  if (vi.x === 0 && vi.y === 0) throw new TypeError("boom");\n  return vi;\n}',
    );
    expect(r.error).toMatch(
      /collisionResponse\(vi, wall\) threw TypeError: boom at line 2, on the case “a zero-speed ball”/,
    );
  });
});

describe("IsCollidingWith: the worksheet's line test passes; the segment is beyond the worksheet", () => {
  // The worksheet's test as a student types it from Part 3 Q4: the distance from the wall's
  // centre along normalVec, |n·(p − centre)| ≤ r.
  const LINE = `function isCollidingWith(ball, wall) {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const normalVec = Vector2.Perpendicular(wallVec).normalized;
  const centre = new Vector2((wall.a.x + wall.b.x) / 2, (wall.a.y + wall.b.y) / 2);
  const distance = Math.abs(Vector2.Dot(Vector2.from(ball.position).minus(centre), normalVec));
  return distance <= ball.radius;
}`;

  it('passes every worksheet case; only the challenges past an end differ', () => {
    const report = checkInNode('isColliding', LINE);
    expect(report.outcome.kind).toBe('pass');
    const beyond = report.cases.filter((c) => c.challenge);
    expect(beyond.length).toBeGreaterThanOrEqual(2);
    expect(beyond.filter((c) => !c.ok).length).toBeGreaterThanOrEqual(2);
  });

  it('the segment test passes the worksheet cases and the challenges past an end', () => {
    const report = checkInNode('isColliding', SOLUTIONS.isColliding);
    expect(report.outcome.kind).toBe('pass');
    const ends = report.cases.filter((c) => c.challenge && c.tags.includes('beyondEnd'));
    expect(ends.length).toBeGreaterThanOrEqual(2);
    expect(ends.every((c) => c.ok)).toBe(true);
  });

  it('every worksheet case is one where the line test and the wall agree', () => {
    const line = checkInNode('isColliding', LINE);
    const seg = checkInNode('isColliding', SOLUTIONS.isColliding);
    for (let i = 0; i < line.cases.length; i++) {
      if (line.cases[i]!.challenge) continue;
      expect(line.cases[i]!.got, line.cases[i]!.name).toBe(seg.cases[i]!.got);
    }
  });

  it('the challenge says which end, both distances and what to change, with numbers worked by hand', () => {
    const report = checkInNode('isColliding', LINE);
    const c = report.cases.find((k) => k.name.startsWith("past the worksheet wall's top end"))!;
    // Ball (5.5, 4.5), r 0.5; wall (3, −3) → (5, 3): (p − centre) = (1.5, 4.5) ∥ wallVec (2, 6), so
    // n·(p − centre) = 0; the nearest point is the end b (5, 3), |(0.5, 1.5)| = √2.5 ≈ 1.581.
    expect(c.ok).toBe(false);
    expect(c.hint).toMatch(
      /Past the top end b \(5, 3\): the centre is 0 from the wall's infinite line/,
    );
    expect(c.hint).toMatch(/1\.581 from the wall's nearest point/);
  });
});
