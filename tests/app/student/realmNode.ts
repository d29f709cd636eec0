/**
 * A sandbox in node, for unit tests: the same script the page starts as a Worker
 * (src/app/student/realm/script.ts) run in a fresh `vm` context, a realm of its own with its
 * own built-ins, with a fake worker global whose postMessage collects replies. The harness
 * answers each message synchronously, so `call` returns at once. Replies are structured-cloned
 * both ways, as between a page and a worker.
 */
import { createContext, runInContext } from 'node:vm';
import { casesFor } from '../../../src/student/cases';
import type { Exercise } from '../../../src/student/exercises';
import {
  type CaseReply,
  type ExerciseReport,
  judgeReplies,
  reportWithout,
} from '../../../src/student/judge';
import type { CompileError, CompiledProgram, SourcePosition } from '../../../src/student/language';
import { compileJavaScript } from '../../../src/student/program';
import { messages, outcome } from '../../../src/student/outcome';
import { type FromSandbox, readSandboxMessage } from '../../../src/student/sandboxProtocol';
import { type RealmProgram, sandboxScript } from '../../../src/app/student/realm/script';

export const HREF = 'blob:http://test.invalid/sandbox';

export type NodeSandbox = {
  messages: FromSandbox[];
  /** Raw posts that the page's reader refused. */
  refused: unknown[];
  call(exercise: Exercise, args: readonly unknown[]): CaseReply;
  send(msg: unknown): FromSandbox | undefined;
  global: Record<string, unknown>;
};

export function startNodeSandbox(programs: readonly RealmProgram[]): NodeSandbox {
  const out: FromSandbox[] = [];
  const refused: unknown[] = [];
  const listeners: ((e: { data: unknown }) => void)[] = [];
  const g: Record<string, unknown> = {};
  const ctx = createContext(g);
  // The worker global: self, postMessage, addEventListener, location; the rest are the realm's.
  runInContext(`var self = globalThis; var location = { href: ${JSON.stringify(HREF)} };`, ctx);
  g.postMessage = (data: unknown) => {
    const m = readSandboxMessage(structuredClone(data));
    if (m) out.push(m);
    else refused.push(data);
  };
  g.addEventListener = (type: string, fn: (e: { data: unknown }) => void) => {
    if (type === 'message') listeners.push(fn);
  };
  runInContext(sandboxScript(programs).source, ctx, { filename: HREF });
  let id = 1;
  const send = (msg: unknown) => {
    const before = out.length;
    const data = structuredClone(msg);
    for (const fn of listeners) fn({ data });
    return out.slice(before).find((m) => m.t !== 'log');
  };
  return {
    messages: out,
    refused,
    global: g,
    send,
    call(exercise, args) {
      const m = send({ t: 'call', id: id++, exercise, args });
      if (!m) return { kind: 'crashed', message: 'no answer' };
      switch (m.t) {
        case 'returned':
          return { kind: 'returned', value: m.value, calls: m.calls };
        case 'threw':
          return { kind: 'threw', error: m.error };
        case 'promise':
          return { kind: 'promise' };
        case 'unreadable':
          return { kind: 'unreadable', message: m.message };
        default:
          return { kind: 'crashed', message: `answered ${m.t}` };
      }
    },
  };
}

/** Compiles and checks `source` as the page does, with the sandbox in a vm realm. */
export function checkInNode(exercise: Exercise, source: string): ExerciseReport {
  const compiled = compileJavaScript(exercise, source);
  return compiled.ok
    ? checkProgramInNode(compiled.program)
    : compileFailedInNode(exercise, compiled);
}

/** The report for code that did not compile (as realm/checker.ts's compileFailed). */
export function compileFailedInNode(exercise: Exercise, e: CompileError): ExerciseReport {
  const at = e.line !== null ? { line: e.line, column: e.column } : null;
  return reportWithout(exercise, outcome(e.kind, e.message, null, at));
}

/** Checks a compiled program (any language) as the page does, with the sandbox in a vm realm. */
export function checkProgramInNode(program: CompiledProgram): ExerciseReport {
  const exercise = program.exercise;
  const lineOf = (at: SourcePosition) => (program.toSource ? program.toSource(at) : at);
  if (program.empty) return reportWithout(exercise, outcome('empty', messages.empty(exercise)));
  const sb = startNodeSandbox([{ exercise, code: program.code }]);
  const ready = sb.messages.find((m) => m.t === 'ready');
  const loaded = ready?.t === 'ready' ? ready.loaded[exercise] : undefined;
  if (!loaded?.ok) {
    const at = loaded?.error.at ? lineOf(loaded.error.at) : null;
    return reportWithout(
      exercise,
      outcome(
        'load-error',
        loaded ? messages.loadError(exercise, loaded.error, at) : 'not loaded',
        null,
        at,
      ),
    );
  }
  if (!loaded.defined)
    return reportWithout(
      exercise,
      outcome('missing', messages.missing(exercise, program.declares ?? [])),
    );
  const cases = casesFor(exercise);
  const forward = cases.map((c) => sb.call(exercise, c.args));
  // What the cases printed, once (the reverse run prints it again), as realm/checker.ts.
  const log = sb.messages.flatMap((m) => (m.t === 'log' ? [m.text] : []));
  const reverse: CaseReply[] = new Array<CaseReply>(cases.length);
  for (let i = cases.length - 1; i >= 0; i--) reverse[i] = sb.call(exercise, cases[i]!.args);
  return judgeReplies(exercise, cases, forward, reverse, {
    log,
    lineOf,
    precision: program.precision,
  });
}
