/**
 * What a check of one exercise came to, named: every way a Run can end has its own kind, and
 * only `pass` is a pass (a time-out, a syntax error, an empty tab or a crash never reads as one,
 * whatever the counts say). The sentence for each kind is built here, once, for the panel, the
 * printable report and `window.ricochet.studentCode.set`'s `error`.
 */
import type { CodeAt, Thrown } from './sandboxProtocol';
import { EXERCISE_INFO, type Exercise, signature } from './exercises';

export type OutcomeKind =
  /** Every case ran and every one is right. */
  | 'pass'
  /** Every case ran; some answers are wrong (the cases say which, with hints). */
  | 'fail'
  /** The tab holds no code at all (allowed: the built-in answer plays in its place). */
  | 'empty'
  /** Code, but no function of the exercise's name. */
  | 'missing'
  | 'syntax'
  /** The code is longer than MAX_SOURCE. */
  | 'too-big'
  /** The code's top level threw before the function could run. */
  | 'load-error'
  | 'timeout'
  | 'exception'
  /** The function returned a Promise (an `async` function). */
  | 'promise'
  /** Reading what it returned threw (a throwing getter, a hostile Proxy). */
  | 'unreadable'
  /** It returned something that is not the exercise's kind of answer (NaN, a string, nothing). */
  | 'value'
  /** The same case gave a different answer when it ran again: it keeps state between calls. */
  | 'stateful'
  /** The sandbox stopped answering or sent something that is not the protocol. */
  | 'crashed';

export type Outcome = Readonly<{
  kind: OutcomeKind;
  /** The sentence to show (null for pass and fail: their cases speak). */
  message: string | null;
  /** The case it happened on, when there is one. */
  caseName: string | null;
  /** The student's line and column, when known. */
  line: number | null;
  column: number | null;
}>;

export const outcome = (
  kind: OutcomeKind,
  message: string | null = null,
  caseName: string | null = null,
  at: Readonly<{ line: number; column: number | null }> | null = null,
): Outcome => ({ kind, message, caseName, line: at?.line ?? null, column: at?.column ?? null });

/** True only for a pass: every other kind is a reason not to show a tick. */
export const isPass = (o: Outcome): boolean => o.kind === 'pass';

/** Kinds where the tab's function exists and loaded, so a scene can play it. */
export const loadedKinds: readonly OutcomeKind[] = [
  'pass',
  'fail',
  'timeout',
  'exception',
  'promise',
  'unreadable',
  'value',
  'stateful',
];

/** "TypeError: x is undefined", or "the value "nope" was thrown", from what the sandbox read. */
export function thrownText(t: Thrown): string {
  if (t.value !== null) return `${t.value} (a value, not an Error)`;
  if (t.name && t.message) return `${t.name}: ${t.message}`;
  return t.name || t.message || 'an error with no message';
}

const where = (at: CodeAt | Readonly<{ line: number }> | null): string =>
  at ? ` at line ${at.line}` : '';

/** The messages of the kinds that happen on a case. */
export const messages = {
  exception: (e: Exercise, t: Thrown, caseName: string, at: { line: number } | null) =>
    `${signature(e)} threw ${thrownText(t)}${where(at)}, on the case “${caseName}”.`,
  timeout: (e: Exercise, caseName: string, ms: number) =>
    `${signature(e)} did not finish within ${ms / 1000} s on the case “${caseName}” (an endless loop?), so it was stopped.`,
  promise: (e: Exercise, caseName: string) =>
    `${EXERCISE_INFO[e].fn} returned a Promise on the case “${caseName}”: it must return its answer at once. Remove \`async\` (and \`await\`): the checks and the scene use the answer straight away.`,
  unreadable: (e: Exercise, caseName: string, why: string) =>
    `${EXERCISE_INFO[e].fn}'s result could not be read on the case “${caseName}” (${why}): return plain numbers, true or false, or { x, y }.`,
  stateful: (e: Exercise, caseName: string, first: string, second: string) =>
    `${EXERCISE_INFO[e].fn} gave a different answer to the same case when it ran again (“${caseName}”: first ${first}, then ${second}). Its answer must depend only on its arguments: is something kept between calls, or a built-in changed?`,
  crashed: (e: Exercise, caseName: string | null, why: string) =>
    `The worker running ${EXERCISE_INFO[e].fn} stopped answering${caseName ? ` on the case “${caseName}”` : ''}: ${why}.`,
  empty: (e: Exercise) =>
    `This tab is empty: write ${signature(e)} here. Meanwhile the built-in answer plays in its place.`,
  missing: (e: Exercise, names: readonly string[]) =>
    `No function ${EXERCISE_INFO[e].fn} found: define \`function ${signature(e)} { … }\`${names.length > 0 ? ` (this code defines ${names.join(', ')})` : ''}.`,
  loadError: (e: Exercise, t: Thrown, at: { line: number } | null) =>
    `Your code threw ${thrownText(t)}${where(at)} before ${EXERCISE_INFO[e].fn} could run.`,
  loadTimeout: (e: Exercise, ms: number) =>
    `Your code for ${EXERCISE_INFO[e].fn} did not finish loading within ${ms / 1000} s (an endless loop at the top of the code?), so it was stopped.`,
};

/** A short label for the summary and the tab: "syntax error (line 3)", "timed out". */
export function shortLabel(o: Outcome): string {
  const line = o.line !== null ? ` (line ${o.line})` : '';
  switch (o.kind) {
    case 'pass':
    case 'fail':
      return '';
    case 'empty':
      return 'empty: the built-in answer plays';
    case 'missing':
      return 'no function found';
    case 'syntax':
      return `syntax error${line}`;
    case 'too-big':
      return 'too long to run';
    case 'load-error':
      return `threw while loading${line}`;
    case 'timeout':
      return o.caseName ? 'timed out (an endless loop?)' : 'timed out while loading';
    case 'exception':
      return `threw an error${line}`;
    case 'promise':
      return 'returned a Promise';
    case 'unreadable':
      return 'returned a value that cannot be read';
    case 'value':
      return 'returned a wrong kind of value';
    case 'stateful':
      return 'answers change between calls';
    case 'crashed':
      return 'the code worker stopped';
  }
}
