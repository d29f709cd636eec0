/**
 * The C# compile worker: parses and compiles a Unity script (src/student/csharp) off the page's
 * thread. It is a same-origin module worker, so WebAssembly may be compiled here (the pages' CSP,
 * `script-src 'self'` with no 'wasm-unsafe-eval', forbids it on the page and in the Blob-URL realm
 * that runs student code). The student's source is data here: it is parsed and turned into
 * JavaScript text, never run; only that text, sent back to the page, runs in the sealed realm.
 * The parser (web-tree-sitter and the C# grammar, 5.5 MB of wasm, ~390 KB gzipped) loads on the
 * first request; a load that fails is said in the reply and tried again on the next.
 */
import runtimeWasm from 'web-tree-sitter/web-tree-sitter.wasm?url';
import grammarWasm from 'tree-sitter-c-sharp/tree-sitter-c_sharp.wasm?url';
import type { Exercise } from '../../student/exercises';
import { type CSharpCompiled, compileCSharp } from '../../student/csharp/compile';
import { loadCSharpParser } from '../../student/csharp/parser';
import { UNITY_RUNTIME } from '../../student/csharp/runtimeSource';
import type { CsParse } from '../../student/csharp/tree';

export type CompileRequest = Readonly<{ id: number; exercise: Exercise; source: string }>;
export type CompileReply = Readonly<{ id: number; result: CSharpCompiled }>;

let parser: Promise<CsParse> | null = null;

const scope = self as unknown as {
  location: { href: string };
  postMessage(m: CompileReply): void;
  addEventListener(type: 'message', fn: (e: MessageEvent<CompileRequest>) => void): void;
};

scope.addEventListener('message', (e) => {
  const { id, exercise, source } = e.data;
  parser ??= loadCSharpParser({
    runtime: new URL(runtimeWasm, scope.location.href).href,
    grammar: new URL(grammarWasm, scope.location.href).href,
  });
  parser.then(
    (parse) =>
      scope.postMessage({ id, result: compileCSharp(exercise, source, parse, UNITY_RUNTIME) }),
    (err: unknown) => {
      parser = null;
      const why = err instanceof Error ? err.message : String(err);
      scope.postMessage({
        id,
        result: {
          ok: false,
          message: `The C# compiler could not be loaded (${why}), so the code was not run. Check the connection and press Run again.`,
          line: null,
          column: null,
          diagnostics: [],
          file: '',
        },
      });
    },
  );
});
