import { describe, expect, it } from 'vitest';
import { checkExercise, createOrderEnv, orderOf } from '../../src/student/check';
import { casesFor } from '../../src/student/cases';
import { EXERCISES } from '../../src/student/exercises';
import { STARTERS } from '../../src/student/starters';
import { MUTANTS, SOLUTIONS, load } from './solutions';

describe('reference solutions written as a student would', () => {
  for (const exercise of EXERCISES) {
    it(`${exercise}: passes every case`, () => {
      const report = checkExercise(exercise, load(exercise, SOLUTIONS[exercise]));
      const failing = report.cases.filter((c) => !c.ok).map((c) => `${c.name}: ${c.hint}`);
      expect(failing).toEqual([]);
      expect(report.error).toBeNull();
      expect(report.passed).toBe(casesFor(exercise).length);
    });
  }
});

describe('mutants: each fails at least one case, with a hint that names what differs', () => {
  for (const m of MUTANTS) {
    it(`${m.exercise}: ${m.name}`, () => {
      const report = checkExercise(m.exercise, load(m.exercise, m.source));
      const failing = report.cases.filter((c) => !c.ok);
      expect(failing.length).toBeGreaterThan(0);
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
      const fn = load(exercise, STARTERS[exercise]);
      expect(typeof fn).toBe('function');
      const report = checkExercise(exercise, fn);
      expect(report.error).toBeNull();
      if (exercise === 'updateOrder') expect(report.failed).toBe(0);
      else expect(report.failed).toBeGreaterThan(0);
    });
  }
});

describe('case sets', () => {
  it('cover the edge cases the issue names', () => {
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
    const vandal = (vi: { x: number }) => {
      vi.x = 1e9;
      return vi;
    };
    checkExercise('response', vandal);
    expect(JSON.stringify(casesFor('response'))).toBe(before);
  });
});

describe('shape and exceptions name what went wrong', () => {
  it('NaN names the field', () => {
    const r = checkExercise('response', () => ({ x: NaN, y: 1 }));
    expect(r.error).toMatch(/collisionResponse's result\.x is NaN/);
  });
  it('a string, nothing, a boolean for a vector', () => {
    expect(checkExercise('wallVector', () => 'up').error).toMatch(/a string \("up"\)/);
    expect(checkExercise('wallVector', () => undefined).error).toMatch(/nothing \(undefined\)/);
    expect(checkExercise('isColliding', () => 1).error).toMatch(
      /the number 1: return true or false/,
    );
  });
  it('a boundary answer missing its velocity names result.velocity', () => {
    const r = checkExercise('boundary', (b: { position: unknown }) => ({ position: b.position }));
    expect(r.error).toMatch(/handleBoundaryCollision's result\.velocity is nothing/);
  });
  it('an exception names the function and the case', () => {
    const r = checkExercise('response', (vi: { x: number }) => {
      if (vi.x === 0) throw new TypeError('boom');
      return vi;
    });
    expect(r.error).toMatch(
      /collisionResponse\(vi, wall\) threw TypeError: boom, on the case “a zero-speed ball”/,
    );
  });
  it('no function at all says which one to define', () => {
    expect(checkExercise('normalVector', undefined).error).toMatch(
      /No function normalVector found/,
    );
  });
});

describe('update order', () => {
  it('is read from the order of the calls', () => {
    const env = createOrderEnv();
    const good = (b: unknown, bounds: unknown, dt: number) =>
      env.handleBoundaryCollision(env.moveBall(b as never, dt), bounds as never);
    const bad = (b: unknown, bounds: unknown, dt: number) =>
      env.moveBall(env.handleBoundaryCollision(b as never, bounds as never), dt);
    expect(orderOf(good, env)).toEqual({ order: 'move-then-check' });
    expect(orderOf(bad, env)).toEqual({ order: 'check-then-move' });
    expect(orderOf(() => null, env)).toEqual({
      error: expect.stringMatching(/it called: nothing/),
    });
  });
});

describe("IsCollidingWith: the wall is a segment, not the worksheet's infinite line", () => {
  // The worksheet's line test as a student types it from Part 3 Q4: the distance from the wall's
  // centre along normalVec, |n·(p − centre)| ≤ r. It is right beside the wall and wrong past an
  // end (issue 11: the scene's default used it while the reference used the segment).
  const LINE = `function isCollidingWith(ball, wall) {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const normalVec = Vector2.Perpendicular(wallVec).normalized;
  const centre = new Vector2((wall.a.x + wall.b.x) / 2, (wall.a.y + wall.b.y) / 2);
  const distance = Math.abs(Vector2.Dot(Vector2.from(ball.position).minus(centre), normalVec));
  return distance <= ball.radius;
}`;

  it('fails exactly the cases past an end, beside the line but clear of the wall', () => {
    const report = checkExercise('isColliding', load('isColliding', LINE));
    const failing = report.cases.filter((c) => !c.ok);
    const beyond = casesFor('isColliding').filter((c) => c.tags.includes('beyondEnd'));
    expect(beyond.length).toBeGreaterThanOrEqual(2);
    expect(failing.map((c) => c.name).sort()).toEqual(beyond.map((c) => c.name).sort());
  });

  it('says which end, both distances and what to change, with numbers worked by hand', () => {
    const report = checkExercise('isColliding', load('isColliding', LINE));
    const c = report.cases.find((k) => k.name.startsWith("past the worksheet wall's top end"))!;
    // Ball (5.5, 4.5), r 0.5; wall (3, −3) → (5, 3): (p − centre) = (1.5, 4.5) ∥ wallVec (2, 6), so
    // n·(p − centre) = 0; the nearest point is the end b (5, 3), |(0.5, 1.5)| = √2.5 ≈ 1.581.
    expect(c.ok).toBe(false);
    expect(c.hint).toBe(
      "Past the top end b (5, 3): the centre is 0 from the wall's infinite line (n·(p − centre) ≤ r = 0.5), " +
        "but 1.581 from the wall's nearest point, its end, so the ball misses. The wall ends at a and b: " +
        'keep the projection between them (clamp t to 0…1) and measure to that point.',
    );
  });
});
