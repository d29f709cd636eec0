/**
 * The judge: what the student's function answered on each case (as the sandbox reported it, plain
 * copies only), compared with the reference (reference.ts) and named (hints.ts, outcome.ts). It
 * runs on the page, never in the student's realm, on values that are only numbers, booleans and
 * short strings by the time they reach it. Pure, so node tests run it on the same replies.
 *
 * Every case runs twice, the second time in reverse order in the same realm: an answer that
 * changes is reported (`stateful`), so state carried from one case to another cannot make a case
 * pass or fail without the student being told.
 */
import { type Case, casesFor } from './cases';
import { EXERCISE_INFO, type Exercise } from './exercises';
import { judge as judgeAnswer } from './hints';
import { collidingModels } from './hintsBall';
import { type Outcome, messages, outcome } from './outcome';
import type { Copied, HelperCall, Thrown } from './sandboxProtocol';
import {
  referenceBoundary,
  referenceFixedUpdate,
  referenceIsColliding,
  referenceNormalVector,
  referenceResponse,
  referenceWallVector,
} from './reference';
import { describeValue, readReturned, type Returned } from './shape';
import type { CaseTag, Property } from './cases';
import type { StudentBall, StudentBounds, StudentWall } from './exercises';
import type { Vec2 } from '../physics';

/** What one call came to, as the page saw it. */
export type CaseReply =
  | Readonly<{ kind: 'returned'; value: Copied; calls: readonly HelperCall[] | null }>
  | Readonly<{ kind: 'threw'; error: Thrown }>
  | Readonly<{ kind: 'promise' }>
  | Readonly<{ kind: 'unreadable'; message: string }>
  | Readonly<{ kind: 'timeout'; ms: number }>
  | Readonly<{ kind: 'crashed'; message: string }>;

export type CaseStatus = 'pass' | 'fail' | 'error' | 'not-run';

export type CaseResult = Readonly<{
  name: string;
  ok: boolean;
  status: CaseStatus;
  expected: Returned;
  /** What the student's function returned (read as plain values), or null if it did not. */
  got: Returned | null;
  hint: string | null;
  args: readonly unknown[];
  tags: readonly CaseTag[];
  property?: Property;
  /** A "beyond the worksheet" case: shown, never counted in passed or failed. */
  challenge: boolean;
}>;

export type ExerciseReport = Readonly<{
  exercise: Exercise;
  outcome: Outcome;
  /** The worksheet's cases that passed and that did not (challenges are not counted). */
  passed: number;
  failed: number;
  /** The outcome's sentence for every kind but pass and fail; null for those. */
  error: string | null;
  cases: readonly CaseResult[];
  /** What the code printed (console.log, C#'s Debug.Log), in order. */
  log: readonly string[];
}>;

export type JudgeOptions = Readonly<{
  /** The student's line for a line of the code that ran (a compiled language maps its own). */
  lineOf?: (at: { line: number; column: number }) => { line: number; column: number } | null;
  log?: readonly string[];
}>;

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
      return referenceIsColliding(a[0] as StudentBall, a[1] as StudentWall, c.challenge === true);
    case 'response':
      return referenceResponse(a[0] as Vec2, a[1] as StudentWall);
  }
}

/** The cloned value as the shape reader reads it: an object is its copied fields only. */
export function plainOf(v: Copied): unknown {
  if (v === null || typeof v !== 'object') return v;
  switch (v.$type) {
    case 'function':
      return () => undefined;
    case 'symbol':
      return Symbol('copied');
    case 'bigint':
      return BigInt(0);
    case 'promise':
      return Promise.resolve();
    case 'array':
      return new Array<undefined>(Math.min(v.length, 1000));
    case 'object': {
      const out: Record<string, unknown> = {};
      if (v.fields) {
        for (const k of ['x', 'y', 'position', 'velocity'] as const) {
          if (v.fields[k] !== undefined) out[k] = plainOf(v.fields[k]);
        }
      }
      return out;
    }
  }
}

/** Two replies to the same case are the same answer (numbers bit for bit, NaN equal to NaN). */
function sameReply(a: CaseReply, b: CaseReply): boolean {
  if (a.kind !== b.kind) return false;
  if (a.kind !== 'returned' || b.kind !== 'returned') return a.kind === b.kind;
  return JSON.stringify(a.value, keep) === JSON.stringify(b.value, keep);
}
const keep = (_k: string, x: unknown) =>
  typeof x === 'number' && !Number.isFinite(x) ? String(x) : Object.is(x, -0) ? '-0' : x;

/** A reply, in a few words, for the "first …, then …" of a stateful answer. */
function replyText(r: CaseReply): string {
  switch (r.kind) {
    case 'returned':
      return describeValue(plainOf(r.value));
    case 'threw':
      return 'an exception';
    case 'promise':
      return 'a Promise';
    case 'unreadable':
      return 'a value that could not be read';
    case 'timeout':
      return 'no answer (it ran too long)';
    case 'crashed':
      return 'no answer';
  }
}

const baseOf = (c: Case) => ({
  name: c.name,
  expected: expectedFor(c),
  args: c.args,
  tags: c.tags,
  challenge: c.challenge === true,
  ...(c.property ? { property: c.property } : {}),
});

/** A report in which no case ran (the code did not load, or the tab is empty). */
export function reportWithout(
  exercise: Exercise,
  o: Outcome,
  log: readonly string[] = [],
  cases: readonly Case[] = casesFor(exercise),
): ExerciseReport {
  const results = cases.map((c): CaseResult => ({
    ...baseOf(c),
    ok: false,
    status: 'not-run',
    got: null,
    hint: null,
  }));
  return {
    exercise,
    outcome: o,
    passed: 0,
    failed: results.filter((r) => !r.challenge).length,
    error: o.message,
    cases: results,
    log,
  };
}

/**
 * Judges `forward` (one reply per case, in order; it stops early after a time-out or a crash) and
 * `reverse` (the same cases again, last first, or null when they could not all run).
 */
export function judgeReplies(
  exercise: Exercise,
  cases: readonly Case[],
  forward: readonly CaseReply[],
  reverse: readonly CaseReply[] | null,
  options: JudgeOptions = {},
): ExerciseReport {
  const info = EXERCISE_INFO[exercise];
  const lineOf = (t: Thrown) => {
    if (!t.at) return null;
    return options.lineOf ? options.lineOf(t.at) : { line: t.at.line, column: t.at.column };
  };
  const seen: { first: Outcome | null } = { first: null };
  const note = (o: Outcome) => (seen.first ??= o);
  const results: CaseResult[] = cases.map((c, i): CaseResult => {
    const base = baseOf(c);
    const reply = forward[i];
    const fail = (hint: string, o: Outcome): CaseResult => {
      note(o);
      return { ...base, ok: false, status: 'error', got: null, hint };
    };
    if (!reply) return { ...base, ok: false, status: 'not-run', got: null, hint: null };
    switch (reply.kind) {
      case 'timeout': {
        const m = messages.timeout(exercise, c.name, reply.ms);
        return fail(m, outcome('timeout', m, c.name));
      }
      case 'crashed': {
        const m = messages.crashed(exercise, c.name, reply.message);
        return fail(m, outcome('crashed', m, c.name));
      }
      case 'threw': {
        const at = lineOf(reply.error);
        const m = messages.exception(exercise, reply.error, c.name, at);
        return fail(m, outcome('exception', m, c.name, at));
      }
      case 'promise': {
        const m = messages.promise(exercise, c.name);
        return fail(m, outcome('promise', m, c.name));
      }
      case 'unreadable': {
        const m = messages.unreadable(exercise, c.name, reply.message);
        return fail(m, outcome('unreadable', m, c.name));
      }
      case 'returned': {
        const shaped = readReturned(info.returns, plainOf(reply.value), info.fn);
        if (!shaped.ok) {
          const m = `${shaped.message} (on the case “${c.name}”).${c.tags.includes('zeroLength') ? ` ${ZERO_LENGTH}` : ''}`;
          return fail(m, outcome('value', m, c.name));
        }
        const verdict = judgeAnswer(c, shaped.value, base.expected, reply.calls);
        return {
          ...base,
          ok: verdict.ok,
          status: verdict.ok ? 'pass' : 'fail',
          got: shaped.value,
          hint: verdict.hint,
        };
      }
    }
  });
  if (seen.first === null && reverse !== null) {
    for (let i = 0; i < cases.length; i++) {
      const a = forward[i];
      const b = reverse[i];
      if (a && b && !sameReply(a, b)) {
        const m = messages.stateful(exercise, cases[i]!.name, replyText(a), replyText(b));
        note(outcome('stateful', m, cases[i]!.name));
        break;
      }
    }
  }
  const named = nameCollidingMistake(exercise, refineTouching(results));
  const core = named.filter((r) => !r.challenge);
  const passed = core.filter((r) => r.ok).length;
  const failed = core.length - passed;
  const o: Outcome = seen.first ?? outcome(failed === 0 && core.length > 0 ? 'pass' : 'fail');
  return {
    exercise,
    outcome: o,
    passed,
    failed,
    error: o.message,
    cases: named,
    log: options.log ?? [],
  };
}

/**
 * IsCollidingWith's answers are compared with the usual wrong tests (hintsBall.ts): when one of
 * them gives every answer the student gave, each failing case says so after its own numbers.
 */
function nameCollidingMistake(exercise: Exercise, results: CaseResult[]): CaseResult[] {
  if (exercise !== 'isColliding') return results;
  const answered = results.filter(
    (r) => !r.challenge && (r.status === 'pass' || r.status === 'fail'),
  );
  if (!answered.some((r) => r.status === 'fail')) return results;
  const models = collidingModels(answered.map((r) => ({ args: r.args, got: r.got as boolean })));
  if (models.length === 0 || models.length > 2) return results;
  return results.map((r) =>
    !r.challenge && r.status === 'fail' ? { ...r, hint: `${r.hint} ${models.join(' Or: ')}` } : r,
  );
}

const ZERO_LENGTH =
  'This wall has zero length (top on bottom): wallVec = (0, 0), and dividing by its length gives NaN. Unity’s .normalized gives (0, 0) there, and Project onto (0, 0) gives (0, 0), so vf = vi.';

/**
 * "`<` for `<=`?" on a touching case is only the likely mistake when touching is all that fails:
 * when other cases fail too, the cause is elsewhere (the radius left out, a wrong distance), so
 * the touching case says only what it shows.
 */
function refineTouching(results: readonly CaseResult[]): CaseResult[] {
  const elsewhere = results.some(
    (r) => !r.challenge && r.status === 'fail' && !r.tags.includes('touching'),
  );
  return results.map((r) =>
    elsewhere && r.status === 'fail' && r.tags.includes('touching') && r.hint?.startsWith('`')
      ? {
          ...r,
          hint: 'Touching counts (distance = radius exactly), and your answer says no contact here: see the other failing cases for why.',
        }
      : r,
  );
}
