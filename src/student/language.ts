/**
 * The seam between a language the student writes in and the sealed worker that runs it. A
 * language is a compiler from the student's source to JavaScript (a `CompiledProgram`): the
 * runner never sees anything else, so a C# front end (src/student/csharp/) plugs in by
 * registering a `Compiler` and every check, picture, hint, scene and lab measure works the same
 * for it (docs/student.md).
 */
import type { Exercise } from './exercises';

export type Language = 'javascript' | 'csharp';
export const LANGUAGES: readonly Language[] = ['javascript', 'csharp'];

export const isLanguage = (x: unknown): x is Language =>
  typeof x === 'string' && (LANGUAGES as readonly string[]).includes(x);

/** A position in a text, 1-based. */
export type SourcePosition = Readonly<{ line: number; column: number }>;

export type CompiledProgram = Readonly<{
  exercise: Exercise;
  language: Language;
  /**
   * Strict-mode JavaScript (ES2022, no `import`/`export`, no `import()`: refused by
   * `refuseModules`) that declares the exercise's function, `EXERCISE_INFO[exercise].fn`, at
   * its top level. It may declare anything else it needs first (a runtime for Unity's Vector2,
   * Mathf, float rounding…). It runs inside a function in the sandbox, with `Vector2` (the
   * JavaScript helper) and `console` as globals; the update order's code is also given
   * `moveBall` and `handleBoundaryCollision`. `console.log` output is shown under the results
   * (a C# `Debug.Log` can call it).
   */
  code: string;
  /**
   * The student's position for a position in `code`, or null for code that is not theirs (a
   * runtime prelude). Absent: positions are the same (JavaScript keeps every line in place).
   */
  toSource?: (at: SourcePosition) => SourcePosition | null;
  /** 'single': the language computes in float (C# as in Unity); the checks allow for it. */
  precision?: 'double' | 'single';
  /** The tab holds no code at all (allowed: the built-in answer plays in its place). */
  empty?: boolean;
  /** The top-level functions the code declares, for "no function X found (it defines …)". */
  declares?: readonly string[];
}>;

export type CompileError = Readonly<{
  ok: false;
  message: string;
  line: number | null;
  column: number | null;
  /** Why: 'syntax' (also "not supported here"), or 'too-big'. */
  kind: 'syntax' | 'too-big';
}>;

export type CompileResult = Readonly<{ ok: true; program: CompiledProgram }> | CompileError;

export type Compiler = (
  exercise: Exercise,
  source: string,
) => CompileResult | Promise<CompileResult>;

const compilers = new Map<Language, () => Promise<Compiler>>();

/**
 * Registers how to get a language's compiler (loaded on first use, so a page never downloads a
 * parser it does not need). JavaScript is registered by src/student/program.ts's users; C# by the
 * C# front end.
 */
export function registerLanguage(language: Language, load: () => Promise<Compiler>): void {
  compilers.set(language, load);
}

/** The compiler for `language`, or null when none is registered. */
export async function compilerFor(language: Language): Promise<Compiler | null> {
  const load = compilers.get(language);
  return load ? load() : null;
}
