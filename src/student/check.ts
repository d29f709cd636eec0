/**
 * Checking one exercise: call the student's function on every case (each with a fresh copy of
 * its arguments), read what it returns (shape.ts), compare with the reference (reference.ts) and
 * name what differs (hints.ts). Pure: it runs in the code worker and in unit tests alike; an
 * exception is caught per case and reported with the case that caused it.
 */
import { casesFor, freshArgs, type Case, type CaseTag, type Property } from './cases';
import { EXERCISE_INFO, type Exercise, signature } from './exercises';
import { judge } from './hints';
import {
  type UpdateOrder,
  referenceBoundary,
  referenceFixedUpdate,
  referenceIsColliding,
  referenceNormalVector,
  referenceResponse,
  referenceWallVector,
} from './reference';
import { describeValue, readReturned, type Returned } from './shape';
import type { StudentBall, StudentBounds, StudentWall } from './exercises';
import type { Vec2 } from '../physics';

export type CaseResult = Readonly<{
  name: string;
  ok: boolean;
  expected: Returned;
  /** What the student's function returned (read as plain values), or null if it threw or was malformed. */
  got: Returned | null;
  hint: string | null;
  args: readonly unknown[];
  tags: readonly CaseTag[];
  property?: Property;
}>;

export type ExerciseReport = Readonly<{
  exercise: Exercise;
  passed: number;
  failed: number;
  /** The first problem that is not a wrong answer: an exception, a bad shape, a missing function. */
  error: string | null;
  cases: readonly CaseResult[];
}>;

/** Where an exception came from in the student's source, when the runner can tell. */
export type Locate = (err: unknown) => { line: number; column: number } | null;

/** The right answer for a case. */
export function expectedFor(c: Case): Returned {
  const a = c.args;
  switch (c.exercise) {
    case 'boundary':
      return referenceBoundary(a[0] as StudentBall, a[1] as StudentBounds);
    case 'updateOrder':
      return referenceFixedUpdate(a[0] as StudentBall, a[1] as StudentBounds, a[2] as number);
    case 'wallVector':
      return referenceWallVector(a[0] as StudentWall);
    case 'normalVector':
      return referenceNormalVector(a[0] as StudentWall);
    case 'isColliding':
      return referenceIsColliding(a[0] as StudentBall, a[1] as StudentWall);
    case 'response':
      return referenceResponse(a[0] as Vec2, a[1] as StudentWall);
  }
}

/** "TypeError: x is undefined" from anything thrown. */
export function errorText(err: unknown): string {
  if (err instanceof Error) return `${err.name}: ${err.message}`;
  return `${describeValue(err)} was thrown`;
}

/** The message for an exception: the function, the line when known, the case. */
export function thrownMessage(
  exercise: Exercise,
  err: unknown,
  caseName: string,
  locate?: Locate,
): string {
  const at = locate?.(err);
  const where = at ? ` at line ${at.line}` : '';
  return `${signature(exercise)} threw ${errorText(err)}${where}, on the case “${caseName}”.`;
}

/** True when the report says the source defines no function for its exercise (nothing to play). */
export function definesNothing(report: ExerciseReport): boolean {
  return report.error?.startsWith('No function ') ?? false;
}

/**
 * Runs every case of `exercise` through `fn`. `fn` is called with `this` undefined and fresh
 * arguments. `onCase` is told each case's name before it runs (the runner uses it to say which
 * case an endless loop was in).
 */
export function checkExercise(
  exercise: Exercise,
  fn: unknown,
  options: { locate?: Locate; onCase?: (name: string) => void } = {},
): ExerciseReport {
  const info = EXERCISE_INFO[exercise];
  const cases = casesFor(exercise);
  if (typeof fn !== 'function') {
    const error =
      fn === undefined
        ? `No function ${info.fn} found: define \`function ${signature(exercise)} { … }\`.`
        : `${info.fn} is ${describeValue(fn)}, not a function.`;
    return {
      exercise,
      passed: 0,
      failed: cases.length,
      error,
      cases: cases.map((c) => ({
        name: c.name,
        ok: false,
        expected: expectedFor(c),
        got: null,
        hint: error,
        args: c.args,
        tags: c.tags,
        ...(c.property ? { property: c.property } : {}),
      })),
    };
  }
  let error: string | null = null;
  const results: CaseResult[] = [];
  for (const c of cases) {
    options.onCase?.(c.name);
    const expected = expectedFor(c);
    const base = {
      name: c.name,
      expected,
      args: c.args,
      tags: c.tags,
      ...(c.property ? { property: c.property } : {}),
    };
    let raw: unknown;
    try {
      raw = (fn as (...args: unknown[]) => unknown)(...freshArgs(c));
    } catch (err) {
      const message = thrownMessage(exercise, err, c.name, options.locate);
      error ??= message;
      results.push({ ...base, ok: false, got: null, hint: message });
      continue;
    }
    const shaped = readReturned(info.returns, raw, info.fn);
    if (!shaped.ok) {
      const message = `${shaped.message} (on the case “${c.name}”).`;
      error ??= message;
      results.push({ ...base, ok: false, got: null, hint: message });
      continue;
    }
    const verdict = judge(c, shaped.value, expected);
    results.push({ ...base, ok: verdict.ok, got: shaped.value, hint: verdict.hint });
  }
  const passed = results.filter((r) => r.ok).length;
  return { exercise, passed, failed: results.length - passed, error, cases: results };
}

/** The functions the update-order exercise's code is given, recording the order they are called in. */
export type OrderEnv = Readonly<{
  moveBall: (ball: StudentBall, dt: number) => StudentBall;
  handleBoundaryCollision: (ball: StudentBall, bounds: StudentBounds) => StudentBall;
  calls: string[];
}>;

export function createOrderEnv(): OrderEnv {
  const calls: string[] = [];
  return {
    calls,
    moveBall(ball, dt) {
      calls.push('move');
      const p = ball.position;
      const v = ball.velocity;
      return {
        position: { x: p.x + v.x * dt, y: p.y + v.y * dt },
        velocity: { x: v.x, y: v.y },
        radius: ball.radius,
      };
    },
    handleBoundaryCollision(ball, bounds) {
      calls.push('check');
      return { ...referenceBoundary(ball, bounds), radius: ball.radius };
    },
  };
}

/**
 * The order a student's fixedUpdate runs "move" and "check" in, found by calling it once on a
 * ball in the middle of the field; or a message when it does not call each exactly once.
 */
export function orderOf(
  fixedUpdate: unknown,
  env: OrderEnv,
): { order: UpdateOrder } | { error: string } {
  if (typeof fixedUpdate !== 'function') return { error: 'No function fixedUpdate found.' };
  env.calls.length = 0;
  try {
    (fixedUpdate as (...a: unknown[]) => unknown)(
      { position: { x: 0, y: 0 }, velocity: { x: 1, y: 1 }, radius: 0.25 },
      { min: { x: -8, y: -4.5 }, max: { x: 8, y: 4.5 } },
      1 / 120,
    );
  } catch (err) {
    return { error: `fixedUpdate threw ${errorText(err)}` };
  }
  const seq = env.calls.join(',');
  if (seq === 'move,check') return { order: 'move-then-check' };
  if (seq === 'check,move') return { order: 'check-then-move' };
  return {
    error: `fixedUpdate must call moveBall once and handleBoundaryCollision once (it called: ${seq === '' ? 'nothing' : seq.replace(/move/g, 'moveBall').replace(/check/g, 'handleBoundaryCollision')}).`,
  };
}
