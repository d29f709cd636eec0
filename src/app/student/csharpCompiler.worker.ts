/**
 * The C# compile worker: parses and compiles a Unity script (src/student/csharp) off the page's
 * thread, and makes the "Download for Unity" scripts (unityExport.ts). It is a same-origin module
 * worker, so WebAssembly may be compiled here (the pages' CSP, `script-src 'self'` with no
 * 'wasm-unsafe-eval', forbids it on the page and in the Blob-URL realm that runs student code).
 * The student's source is data here: it is parsed and turned into JavaScript text, never run;
 * only that text, sent back to the page, runs in the sealed realm. The parser (web-tree-sitter and
 * the C# grammar, 5.5 MB of wasm, ~390 KB gzipped) loads on the first request; a load that fails
 * is said in the reply and tried again on the next.
 */
import runtimeWasm from 'web-tree-sitter/web-tree-sitter.wasm?url';
import grammarWasm from 'tree-sitter-c-sharp/tree-sitter-c_sharp.wasm?url';
import type { Exercise } from '../../student/exercises';
import { type CSharpCompiled, compileCSharp } from '../../student/csharp/compile';
import { loadCSharpParser } from '../../student/csharp/parser';
import { UNITY_RUNTIME } from '../../student/csharp/runtimeSource';
import type { CsParse } from '../../student/csharp/tree';
import { type TabCode, type UnityExport, unityExport } from '../../student/csharp/unityExport';

export type CompileRequest =
  | Readonly<{ kind: 'compile'; id: number; exercise: Exercise; source: string }>
  | Readonly<{ kind: 'export'; id: number; tabs: Partial<Record<Exercise, TabCode>> }>;
export type CompileReply =
  | Readonly<{ kind: 'compile'; id: number; result: CSharpCompiled }>
  | Readonly<{ kind: 'export'; id: number; result: UnityExport | { error: string } }>;

let parser: Promise<CsParse> | null = null;

const scope = self as unknown as {
  location: { href: string };
  postMessage(m: CompileReply): void;
  addEventListener(type: 'message', fn: (e: MessageEvent<CompileRequest>) => void): void;
};

function answer(msg: CompileRequest, parse: CsParse): CompileReply {
  if (msg.kind === 'export')
    return { kind: 'export', id: msg.id, result: unityExport(msg.tabs, parse) };
  return {
    kind: 'compile',
    id: msg.id,
    result: compileCSharp(msg.exercise, msg.source, parse, UNITY_RUNTIME),
  };
}

function unavailable(msg: CompileRequest, why: string): CompileReply {
  if (msg.kind === 'export') {
    return {
      kind: 'export',
      id: msg.id,
      result: { error: `The C# parser could not be loaded (${why}).` },
    };
  }
  const message = `The C# compiler could not be loaded (${why}), so the code was not run. Check the connection and press Run again.`;
  return {
    kind: 'compile',
    id: msg.id,
    result: { ok: false, message, line: null, column: null, diagnostics: [], file: '' },
  };
}

scope.addEventListener('message', (e) => {
  const msg = e.data;
  parser ??= loadCSharpParser({
    runtime: new URL(runtimeWasm, scope.location.href).href,
    grammar: new URL(grammarWasm, scope.location.href).href,
  });
  parser.then(
    (parse) => scope.postMessage(answer(msg, parse)),
    (err: unknown) => {
      parser = null;
      scope.postMessage(unavailable(msg, err instanceof Error ? err.message : String(err)));
    },
  );
});
