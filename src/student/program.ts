/**
 * Turning the student's sources into the code worker's script, without eval: TypeScript is
 * stripped with sucrase (which keeps every line where it was, so line numbers need no source
 * map), each exercise's code is wrapped in its own strict function (its names cannot clash with
 * another tab's), and the whole is one classic script that the page starts as a Worker from a
 * Blob URL (CSP `worker-src 'self' blob:`). Pure string work: no DOM.
 */
import { transform } from 'sucrase';
import { EXERCISE_INFO, type Exercise } from './exercises';
import { BOOT_GLOBAL, type LineRange, RUNTIME_GLOBAL } from './lines';

export { type LineRange, mapLine, locateInStack } from './lines';

/** Longest source accepted (characters). A longer one is refused with a message, not run. */
export const MAX_SOURCE = 100_000;

export type Compiled =
  | { ok: true; code: string }
  | { ok: false; message: string; line: number | null; column: number | null };

/**
 * Strips the TypeScript from one exercise's source. A syntax error comes back with its line and
 * column (1-based) in the student's source; `import`/`export` and `import()` are refused (the
 * code runs on its own, with nothing to import, and cannot load anything).
 */
export function compileSource(exercise: Exercise, source: string): Compiled {
  if (typeof source !== 'string') {
    return { ok: false, message: 'The code must be text.', line: null, column: null };
  }
  if (source.length > MAX_SOURCE) {
    const kb = (n: number) => `${Math.round(n / 1000)} KB`;
    return {
      ok: false,
      message: `This code is ${kb(source.length)} long; the limit is ${kb(MAX_SOURCE)}, so it was not run.`,
      line: null,
      column: null,
    };
  }
  const refused = refuseModules(exercise, source);
  if (refused) return refused;
  let code: string;
  try {
    code = transform(source, { transforms: ['typescript'], disableESTransforms: true }).code;
  } catch (err) {
    const msg = err instanceof Error ? err.message : String(err);
    const m = /\((\d+):(\d+)\)\s*$/.exec(msg);
    const line = m ? Number(m[1]) : null;
    const column = m ? Number(m[2]) : null; // sucrase's columns are 1-based
    const what = msg.replace(/\s*\(\d+:\d+\)\s*$/, '');
    return {
      ok: false,
      message: `Syntax error${line !== null ? ` at line ${line}, column ${column}` : ''}: ${what}.`,
      line,
      column,
    };
  }
  return { ok: true, code };
}

/** `import`/`export` statements and `import()` calls, looked for in the source as written. */
function refuseModules(exercise: Exercise, source: string): Compiled | null {
  const lines = source.split('\n');
  for (let i = 0; i < lines.length; i++) {
    const text = lines[i]!;
    const mod = /^\s*(import|export)\b(?!\s*\()/.exec(text);
    if (mod) {
      return {
        ok: false,
        message: `Line ${i + 1}: \`${mod[1]}\` is not available here; write ${EXERCISE_INFO[exercise].fn} on its own.`,
        line: i + 1,
        column: text.indexOf(mod[1]!) + 1,
      };
    }
    const dyn = /\bimport\s*\(/.exec(text);
    if (dyn) {
      return {
        ok: false,
        message: `Line ${i + 1}: import() is not allowed: your code cannot load other code.`,
        line: i + 1,
        column: dyn.index + 1,
      };
    }
  }
  return null;
}

export type WorkerScript = Readonly<{ source: string; ranges: readonly LineRange[] }>;

/**
 * The worker script: load the runtime (`runtimeUrl`, absolute, same origin), let it guard the
 * worker's network and messaging before any student code exists, then hand it one factory per
 * exercise. A factory's parameters are what the exercise is given (moveBall and
 * handleBoundaryCollision for the update order); it returns the named function or undefined.
 * `module`: a module worker (the dev server serves the runtime as a module) instead of classic.
 */
export function buildWorkerScript(
  runtimeUrl: string,
  programs: readonly { exercise: Exercise; code: string }[],
  module = false,
): WorkerScript {
  const head = module
    ? [
        `import ${JSON.stringify(runtimeUrl)};`,
        '(function () {',
        'var post = self.postMessage.bind(self);',
      ]
    : [
        '(function () {',
        'var post = self.postMessage.bind(self);',
        `importScripts(${JSON.stringify(runtimeUrl)});`,
      ];
  const out: string[] = [
    ...head,
    `var rt = self.${RUNTIME_GLOBAL}; delete self.${RUNTIME_GLOBAL};`,
    'rt.guard(self);',
    `self.${BOOT_GLOBAL} = function (f, r) { delete self.${BOOT_GLOBAL}; rt.start(post, f, r); };`,
    '})();',
    `self.${BOOT_GLOBAL}({`,
  ];
  const ranges: LineRange[] = [];
  for (const p of programs) {
    const fn = EXERCISE_INFO[p.exercise].fn;
    out.push(
      `${JSON.stringify(p.exercise)}: function (moveBall, handleBoundaryCollision) { "use strict";`,
    );
    const lines = p.code.split('\n');
    ranges.push({ exercise: p.exercise, start: out.length + 1, lines: lines.length });
    out.push(...lines);
    out.push(`;return typeof ${fn} === "function" ? ${fn} : undefined;`, '},');
  }
  out.push(`}, ${JSON.stringify(ranges)});`);
  return { source: out.join('\n'), ranges };
}
