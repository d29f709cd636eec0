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
  if (!compiled.ok) {
    return reportWithout(
      exercise,
      outcome(
        compiled.kind,
        compiled.message,
        null,
        compiled.line !== null ? { line: compiled.line, column: compiled.column } : null,
      ),
    );
  }
  const program = compiled.program;
  if (program.empty) return reportWithout(exercise, outcome('empty', messages.empty(exercise)));
  const sb = startNodeSandbox([{ exercise, code: program.code }]);
  const ready = sb.messages.find((m) => m.t === 'ready');
  const loaded = ready?.t === 'ready' ? ready.loaded[exercise] : undefined;
  if (!loaded?.ok) {
    return reportWithout(
      exercise,
      outcome(
        'load-error',
        loaded ? messages.loadError(exercise, loaded.error, loaded.error.at) : 'not loaded',
        null,
        loaded?.error.at ?? null,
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
  const reverse: CaseReply[] = new Array<CaseReply>(cases.length);
  for (let i = cases.length - 1; i >= 0; i--) reverse[i] = sb.call(exercise, cases[i]!.args);
  const log = sb.messages.flatMap((m) => (m.t === 'log' ? [m.text] : []));
  return judgeReplies(exercise, cases, forward, reverse, { log });
}
