/**
 * The C# front end as a language of the student-code seam (src/student/language.ts): what the
 * compiler gave (compile.ts, run in the compile worker on the page, or in Node by the tests)
 * turned into the `CompiledProgram` the sealed sandbox runs and the judge reads, or the
 * `CompileError` the panel shows. The program computes in float (`precision: 'single'`), and
 * maps a line of the JavaScript it runs to the student's C# line.
 */
import type { Exercise } from '../exercises';
import type { CompileResult, SourcePosition } from '../language';
import type { CSharpCompiled } from './compile';

/** The column of the first character that is not a space on each line (1-based). */
function indents(source: string): number[] {
  return source.split('\n').map((l) => l.length - l.trimStart().length + 1);
}

export function csharpProgram(
  exercise: Exercise,
  source: string,
  compiled: CSharpCompiled,
): CompileResult {
  if (!compiled.ok) {
    return {
      ok: false,
      message: compiled.message,
      line: compiled.line,
      column: compiled.column,
      kind: compiled.tooBig ? 'too-big' : 'syntax',
    };
  }
  const lines = compiled.lines;
  const columns = indents(source);
  // A generated line knows only its C# line: the position given is that line's statement.
  const toSource = (at: SourcePosition): SourcePosition | null => {
    const line = lines[at.line - 1] ?? null;
    return line === null ? null : { line, column: columns[line - 1] ?? 1 };
  };
  return {
    ok: true,
    program: {
      exercise,
      language: 'csharp',
      code: compiled.code,
      toSource,
      precision: 'single',
      ...(compiled.empty ? { empty: true } : {}),
    },
  };
}
