/**
 * One exercise's Unity script, C# → JavaScript: parse (tree-sitter), read the classes, check
 * names and types of the subset while emitting JavaScript, and add the glue that makes the
 * exercise's plain function (`wallVector(wall)`, …: adapters.ts) out of the script's classes.
 * The result runs in the student's sealed realm like a JavaScript answer: the Unity runtime
 * (unity/*.js, as `$U`), the classes, then the function. `lines[i]` is the C# line that
 * generated line i + 1 came from (null for the runtime and the glue), so an exception's line maps
 * back to the script. Pure: the student's source is only read, never run, here.
 *
 * Methods the exercise cannot reach (a pasted script's OnCollisionEnter2D, a coroutine) are
 * compiled when they can be and otherwise left out with a warning, so a real Unity script keeps
 * working here; an error in what the exercise runs stops the run, with Unity's message.
 */
import type { Exercise } from '../exercises';
import { ADAPTERS, type Bound, SUPPLIED_METHODS, adapterJs, bindFields } from './adapters';
import { BUILTIN_SOURCES } from './builtins';
import { type Diagnostic, CompileError, MSG, at, formatDiagnostic } from './diagnostics';
import { classNodes, fillMembers, shellOf } from './declarations';
import { type CompiledClass, compileClass, emitClass } from './emitClass';
import type { ClassInfo } from './model';
import { Output } from './output';
import { syntaxError } from './syntax';
import type { CsParse, CsTree } from './tree';

/** The same limit as the JavaScript exercises' (src/student/program.ts MAX_SOURCE). */
export const MAX_CSHARP_SOURCE = 100_000;

export type CSharpCompiled =
  | Readonly<{
      ok: true;
      code: string;
      lines: readonly (number | null)[];
      warnings: readonly Diagnostic[];
      file: string;
    }>
  | Readonly<{
      ok: false;
      /** The first error as Unity's Console shows it: `Wall2D.cs(12,23): error CS0103: …`. */
      message: string;
      line: number | null;
      column: number | null;
      diagnostics: readonly Diagnostic[];
      file: string;
    }>;

/** The name of the generated function that returns (and clears) what Debug.Log printed. */
export const LOGS_FUNCTION = 'unityDebugLogs';

function failed(file: string, diagnostics: Diagnostic[]): CSharpCompiled {
  const sorted = [...diagnostics].sort((a, b) => a.line - b.line || a.column - b.column);
  const first = sorted[0]!;
  return {
    ok: false,
    message: formatDiagnostic(file, first),
    line: first.line,
    column: first.column,
    diagnostics: sorted,
    file,
  };
}

const plainError = (message: string, file: string): CSharpCompiled => ({
  ok: false,
  message,
  line: null,
  column: null,
  diagnostics: [],
  file,
});

/** The classes of the script, then the supplied worksheet classes it does not declare. */
function readClasses(
  exercise: Exercise,
  source: string,
  parse: (s: string) => CsTree,
  errors: Diagnostic[],
  warnings: Diagnostic[],
): Map<string, ClassInfo> | null {
  const spec = ADAPTERS[exercise];
  const tree = parse(source);
  const classes = new Map<string, ClassInfo>();
  const syntax = syntaxError(tree.rootNode);
  if (syntax) {
    errors.push(syntax);
    return null;
  }
  const top: Diagnostic[] = [];
  for (const node of classNodes(tree.rootNode, top)) {
    const shell = shellOf(node, false);
    if (classes.has(shell.name))
      errors.push(at(node.childForFieldName('name')!, 'CS0101', MSG.typeTwice(shell.name)));
    else classes.set(shell.name, shell);
  }
  for (const d of top) (d.code ? errors : warnings).push(d);
  if (!classes.has(spec.cls)) {
    const found = [...classes.keys()];
    const message = `This tab checks ${spec.file}: write \`public class ${spec.cls} : MonoBehaviour\`${found.length ? ` (found: ${found.join(', ')})` : ''}`;
    errors.push({ line: 1, column: 1, code: null, message, severity: 'error' });
    return null;
  }
  for (const b of spec.builtins) {
    if (classes.has(b)) continue;
    const root = parse(BUILTIN_SOURCES[b]).rootNode;
    for (const node of classNodes(root, [])) classes.set(b, shellOf(node, true));
  }
  for (const cls of classes.values()) fillMembers(cls, classes, cls.builtin ? [] : errors);
  return classes;
}

/** The methods the exercise runs, and every method of the scripts they call. */
function reachable(exercise: Exercise, compiled: readonly CompiledClass[]): Set<string> {
  const spec = ADAPTERS[exercise];
  const supplied = new Set((SUPPLIED_METHODS[exercise] ?? []).map((m) => `${spec.cls}.${m}`));
  const todo = spec.entries.map((m) => `${spec.cls}.${m}`);
  if (spec.builtins.includes('Wall2D')) todo.push('Wall2D.Awake', 'Wall2D.Start');
  const calls = new Map<string, ReadonlySet<string>>();
  for (const c of compiled)
    for (const m of c.methods) calls.set(`${c.cls.name}.${m.method.name}`, m.calls);
  const seen = new Set<string>();
  while (todo.length > 0) {
    const k = todo.pop()!;
    if (seen.has(k) || supplied.has(k)) continue;
    seen.add(k);
    for (const next of calls.get(k) ?? []) todo.push(next);
  }
  return seen;
}

function requireMethods(
  exercise: Exercise,
  cls: ClassInfo,
  file: string,
  errors: Diagnostic[],
): void {
  const spec = ADAPTERS[exercise];
  const name = cls.node.childForFieldName('name')!;
  const where = {
    line: name.startPosition.row + 1,
    column: name.startPosition.column + 1,
    code: null,
    severity: 'error' as const,
  };
  if (!spec.entries.some((m) => cls.methods.has(m))) {
    const want =
      exercise === 'isColliding'
        ? 'public bool IsCollidingWith(Wall2D other)'
        : `void ${spec.entries[spec.entries.length - 1]}()`;
    errors.push({
      ...where,
      message: `${cls.name} needs the method \`${want}\` (in ${file}): it is what this exercise checks`,
    });
  }
  for (const m of SUPPLIED_METHODS[exercise] ?? []) {
    if (!cls.methods.has(m)) {
      errors.push({
        ...where,
        message: `${cls.name} needs \`void ${m}()\`: FixedUpdate calls MoveBall() and HandleBoundaryCollision(), and the checks supply both, to see the order`,
      });
    }
  }
}

function assemble(
  exercise: Exercise,
  runtime: string,
  compiled: readonly CompiledClass[],
  bound: Map<string, { cls: ClassInfo; bound: Bound }>,
): { code: string; lines: (number | null)[] } {
  const out = new Output();
  out.emit(`var $U = (function () {\n'use strict';\n${runtime}\nreturn UNITY;\n})();`, null);
  for (const c of compiled) {
    // Every method that compiled is there; one that did not is not reachable (else: an error).
    const body = emitClass(c);
    // The supplied classes' lines are not the student's.
    for (const l of body.lines) out.lines.push(c.cls.builtin ? { text: l.text, line: null } : l);
  }
  for (const text of adapterJs(exercise, bound)) out.emit(text, null);
  out.emit(`function ${LOGS_FUNCTION}() { return $U.drainLogs(); }`, null);
  // Runtime text may span lines: count them so the map stays aligned.
  const texts: string[] = [];
  const lines: (number | null)[] = [];
  for (const l of out.lines) {
    const parts = l.text.split('\n');
    texts.push(...parts);
    lines.push(...parts.map(() => l.line));
  }
  return { code: texts.join('\n'), lines };
}

/**
 * Compiles `source` (the exercise's Unity script) with `parse` (parser.ts) and the Unity
 * runtime's text (runtimeSource.ts UNITY_RUNTIME). Never throws: a fault of the compiler itself is a result
 * that says so, and never a pass.
 */
export function compileCSharp(
  exercise: Exercise,
  source: string,
  parse: CsParse,
  runtime: string,
): CSharpCompiled {
  const spec = ADAPTERS[exercise];
  const file = spec.file;
  if (typeof source !== 'string') return plainError('The code must be text.', file);
  if (source.length > MAX_CSHARP_SOURCE) {
    return plainError(
      `This code is ${Math.round(source.length / 1000)} KB long; the limit is ${MAX_CSHARP_SOURCE / 1000} KB, so it was not run.`,
      file,
    );
  }
  const trees: CsTree[] = [];
  const parseKept = (s: string): CsTree => {
    const t = parse(s);
    trees.push(t);
    return t;
  };
  try {
    const errors: Diagnostic[] = [];
    const warnings: Diagnostic[] = [];
    const classes = readClasses(exercise, source, parseKept, errors, warnings);
    if (!classes || errors.length > 0) return failed(file, errors);
    const bound = new Map<string, { cls: ClassInfo; bound: Bound }>();
    const used = [spec.cls, ...spec.builtins];
    for (const name of used) {
      const cls = classes.get(name)!;
      const b = bindFields(cls, cls.builtin ? `${name}.cs` : file);
      if ('error' in b) errors.push(b.error);
      else bound.set(name, { cls, bound: b.bound });
    }
    requireMethods(exercise, classes.get(spec.cls)!, file, errors);
    if (errors.length > 0) return failed(file, errors);
    const compiled = [...classes.values()].map((c) => compileClass(classes, c));
    const keep = reachable(exercise, compiled);
    for (const c of compiled) {
      errors.push(...c.errors);
      for (const m of c.methods) {
        if (!m.error) continue;
        const needed = keep.has(`${c.cls.name}.${m.method.name}`) || c.cls.builtin;
        if (needed) errors.push(m.error);
        else
          warnings.push({
            ...m.error,
            severity: 'warning',
            message: `${m.method.name}() is left out (this exercise does not run it): ${m.error.message}`,
          });
      }
      for (const [name, d] of c.cls.refused) {
        if (!c.cls.builtin)
          warnings.push({
            ...d,
            severity: 'warning',
            message: `${name} is left out: ${d.message}`,
          });
      }
    }
    if (errors.length > 0) return failed(file, errors);
    const { code, lines } = assemble(exercise, runtime, compiled, bound);
    return { ok: true, code, lines, warnings, file };
  } catch (e) {
    if (e instanceof CompileError) return failed(file, [e.diagnostic]);
    const why = e instanceof Error ? e.message : String(e);
    return plainError(
      `The C# compiler could not read this code (${why}); it was not run. Please show your teacher.`,
      file,
    );
  } finally {
    for (const t of trees) t.delete?.();
  }
}

/** The C# line of a line of the compiled code (1-based both), or null outside the script. */
export function csharpLine(
  lines: readonly (number | null)[],
  generatedLine: number,
): number | null {
  return lines[generatedLine - 1] ?? null;
}
