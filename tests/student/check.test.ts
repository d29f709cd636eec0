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
