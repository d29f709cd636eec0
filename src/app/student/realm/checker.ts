/**
 * Checking one exercise: a fresh sandbox holding only that exercise's compiled code (so another
 * tab's code, and whatever it changes, is in another worker), every case called in order and then
 * again in reverse order, and the replies judged on the page (src/student/judge.ts). The sandbox
 * is stopped afterwards. Whatever goes wrong (the code does not compile, loops, closes its worker,
 * breaks the harness) the report says what, and it is never a pass.
 */
import { type Case, casesFor } from '../../../student/cases';
import type { Exercise } from '../../../student/exercises';
import {
  type CaseReply,
  type ExerciseReport,
  judgeReplies,
  reportWithout,
} from '../../../student/judge';
import type { CompileError, CompiledProgram, SourcePosition } from '../../../student/language';
import { type Outcome, messages, outcome } from '../../../student/outcome';
import { admit } from '../../../student/program';
import { Sandbox, type SandboxOptions } from './sandbox';

export type CheckOptions = SandboxOptions & Readonly<{ cases?: readonly Case[] }>;

/** The student's position for a position in the program's code (identity without a map). */
export function sourceAt(program: CompiledProgram, at: SourcePosition): SourcePosition | null {
  return program.toSource ? program.toSource(at) : at;
}

/** The report for code that could not be compiled. */
export function compileFailed(exercise: Exercise, e: CompileError): ExerciseReport {
  const o = outcome(
    e.kind,
    e.message,
    null,
    e.line !== null ? { line: e.line, column: e.column } : null,
  );
  return reportWithout(exercise, o);
}

async function startFor(program: CompiledProgram, options: SandboxOptions) {
  const ex = program.exercise;
  const started = await Sandbox.start([{ exercise: ex, code: program.code }], options);
  if (!started.ok) {
    const at =
      started.line !== null
        ? sourceAt(program, { line: started.line, column: started.column ?? 1 })
        : null;
    const o: Outcome =
      started.kind === 'syntax'
        ? outcome(
            'syntax',
            at
              ? `${started.message} at line ${at.line}${started.column !== null ? `, column ${at.column}` : ''}.`
              : `The browser could not parse this code (it gave no line): ${started.message}. Look for a name declared twice or a misplaced keyword.`,
            null,
            at,
          )
        : started.kind === 'timeout'
          ? outcome('timeout', messages.loadTimeout(ex, options.timeoutMs ?? 1000))
          : outcome('crashed', messages.crashed(ex, null, started.message));
    return { report: reportWithout(ex, o) };
  }
  const loaded = started.loaded[ex];
  const fail = (o: Outcome) => {
    started.sandbox.stop();
    return { report: reportWithout(ex, o, started.sandbox.log) };
  };
  if (!loaded)
    return fail(outcome('crashed', messages.crashed(ex, null, 'it did not load the code')));
  if (!loaded.ok) {
    const raw = loaded.error.at;
    const at = raw ? sourceAt(program, raw) : null;
    return fail(outcome('load-error', messages.loadError(ex, loaded.error, at), null, at));
  }
  if (!loaded.defined)
    return fail(outcome('missing', messages.missing(ex, program.declares ?? [])));
  return { sandbox: started.sandbox };
}

/** Runs every case of `program`'s exercise in its own sandbox and judges the answers. */
export async function checkProgram(
  program: CompiledProgram,
  options: CheckOptions = {},
): Promise<ExerciseReport> {
  const ex = program.exercise;
  const refused = admit(program);
  if (refused) return compileFailed(ex, refused);
  if (program.empty) return reportWithout(ex, outcome('empty', messages.empty(ex)));
  const started = await startFor(program, options);
  if (!started.sandbox) return started.report;
  const sandbox = started.sandbox;
  const cases = options.cases ?? casesFor(ex);
  const stops = (r: CaseReply) => r.kind === 'timeout' || r.kind === 'crashed';
  try {
    const forward: CaseReply[] = [];
    for (const c of cases) {
      const r = await sandbox.call(ex, c.args);
      forward.push(r);
      if (stops(r)) break;
    }
    let reverse: CaseReply[] | null = null;
    if (forward.length === cases.length && !forward.some(stops)) {
      reverse = new Array<CaseReply>(cases.length);
      for (let i = cases.length - 1; i >= 0; i--) {
        reverse[i] = await sandbox.call(ex, cases[i]!.args);
        if (stops(reverse[i]!)) break;
      }
    }
    return judgeReplies(ex, cases, forward, reverse, {
      lineOf: (at) => sourceAt(program, at),
      log: sandbox.log,
    });
  } finally {
    sandbox.stop();
  }
}
