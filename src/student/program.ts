/**
 * The JavaScript/TypeScript compiler of the student-code seam (language.ts): TypeScript is
 * stripped with sucrase, which keeps every line where it was, so a line of the code that runs is
 * the student's line. And the checks every compiled program passes, whatever its language, before
 * it may run: a size limit, and no `import`, `export` or `import()` (found among the parser's
 * tokens, so the word in a string, a comment or a property name is fine): the sandbox must not
 * load anything, least of all our own modules. Pure string work: no DOM.
 */
// eslint-disable-next-line @typescript-eslint/triple-slash-reference -- sucrase.d.ts types its deep CommonJS paths
/// <reference path="./sucrase.d.ts" />
import { transform } from 'sucrase';
import { parse } from 'sucrase/dist/parser/index.js';
import { TokenType } from 'sucrase/dist/parser/tokenizer/types.js';
import { EXERCISE_INFO, type Exercise } from './exercises';
import type { CompileError, CompileResult, CompiledProgram } from './language';

export { type LineRange, mapLine, locateInStack } from './lines';

/** Longest source accepted (characters). A longer one is refused with a message, not run. */
export const MAX_SOURCE = 100_000;

const kb = (n: number) => `${Math.round(n / 1000)} KB`;

/** "This code is 1000 KB long; the limit is 100 KB per exercise, so it was not run." */
export function sizeMessage(length: number, what = 'This code'): string {
  return `${what} is ${kb(length)} long; the limit is ${kb(MAX_SOURCE)} per exercise, so it was not run.`;
}

const error = (
  message: string,
  line: number | null = null,
  column: number | null = null,
  kind: CompileError['kind'] = 'syntax',
): CompileError => ({ ok: false, message, line, column, kind });

/** Line and column (1-based) of offset `i` in `text`. */
function position(text: string, i: number): { line: number; column: number } {
  const before = text.slice(0, i).split('\n');
  return { line: before.length, column: before.at(-1)!.length + 1 };
}

type Tokens = readonly { type: number; start: number; end: number }[];

function tokensOf(code: string): Tokens | CompileError {
  try {
    return parse(code, false, true, false).tokens;
  } catch (err) {
    return syntaxError(err);
  }
}

function syntaxError(err: unknown): CompileError {
  const msg = err instanceof Error ? err.message : String(err);
  const m = /\((\d+):(\d+)\)\s*$/.exec(msg);
  const line = m ? Number(m[1]) : null;
  const column = m ? Number(m[2]) : null; // sucrase's columns are 1-based
  const what = msg.replace(/\s*\(\d+:\d+\)\s*$/, '');
  return error(
    `Syntax error${line !== null ? ` at line ${line}, column ${column}` : ''}: ${what}.`,
    line,
    column,
  );
}

/**
 * `import`/`export` statements, `import()` and `import.meta` in `code` (any language's output),
 * or null. Checked on the parser's tokens: what the sandbox would run, not what a regex sees.
 */
export function refuseModules(exercise: Exercise, code: string): CompileError | null {
  const tokens = tokensOf(code);
  if (!Array.isArray(tokens)) return tokens as CompileError;
  const text = (i: number) => (tokens[i] ? code.slice(tokens[i]!.start, tokens[i]!.end) : '');
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i]!;
    // sucrase reads `import.meta` as the name `import`; a property `x.import` is a name too.
    const meta = text(i) === 'import' && text(i + 1) === '.' && text(i - 1) !== '.';
    if (t.type !== TokenType._import && t.type !== TokenType._export && !meta) continue;
    const at = position(code, t.start);
    const message =
      text(i + 1) === '(' || text(i + 1) === '.'
        ? `Line ${at.line}: import() and import.meta are not allowed: your code cannot load other code.`
        : `Line ${at.line}: \`${text(i)}\` is not available here; write ${EXERCISE_INFO[exercise].fn} on its own.`;
    return error(message, at.line, at.column);
  }
  return null;
}

/** The names of the functions `code` declares at its top level (for "no function X found"). */
function declaredFunctions(code: string, tokens: Tokens): string[] {
  const out: string[] = [];
  let depth = 0;
  for (let i = 0; i < tokens.length; i++) {
    const t = tokens[i]!;
    const word = code.slice(t.start, t.end);
    if (word === '{') depth++;
    else if (word === '}') depth--;
    else if (depth === 0 && t.type === TokenType._function) {
      const name = tokens[i + 1];
      if (name && name.type === TokenType.name) out.push(code.slice(name.start, name.end));
    }
  }
  return out.slice(0, 6);
}

/**
 * Compiles one exercise's JavaScript or TypeScript. A syntax error comes back with its line and
 * column (1-based) in the student's source; so do `import`/`export`.
 */
export function compileJavaScript(exercise: Exercise, source: string): CompileResult {
  if (typeof source !== 'string') return error('The code must be text.');
  if (source.length > MAX_SOURCE) return error(sizeMessage(source.length), null, null, 'too-big');
  let code: string;
  try {
    code = transform(source, { transforms: ['typescript'], disableESTransforms: true }).code;
  } catch (err) {
    return syntaxError(err);
  }
  // The source (an unused `import` vanishes from the output) and what will run.
  const refused = refuseModules(exercise, source) ?? refuseModules(exercise, code);
  if (refused) return refused;
  const tokens = tokensOf(code);
  if (!Array.isArray(tokens)) return tokens as CompileError;
  const program: CompiledProgram = {
    exercise,
    language: 'javascript',
    code,
    // Only the end-of-file token: nothing but spaces and comments.
    empty: tokens.length <= 1,
    declares: declaredFunctions(code, tokens),
  };
  return { ok: true, program };
}

/** The checks every compiled program passes before it runs, whatever its language. */
export function admit(program: CompiledProgram): CompileError | null {
  if (program.code.length > 4 * MAX_SOURCE) {
    return error(sizeMessage(program.code.length, 'The compiled code'), null, null, 'too-big');
  }
  return refuseModules(program.exercise, program.code);
}
