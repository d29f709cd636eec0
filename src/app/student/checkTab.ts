/**
 * One tab's Run: its source compiled in its language (the JavaScript compiler, or one a language
 * front end registered, src/student/language.ts), then checked in a sandbox of its own
 * (realm/checker.ts). Resolves with the report and, when the code loaded, the program the scene
 * may play.
 */
import type { Exercise } from '../../student/exercises';
import type { ExerciseReport } from '../../student/judge';
import {
  type CompileResult,
  type CompiledProgram,
  type Language,
  compilerFor,
} from '../../student/language';
import { loadedKinds } from '../../student/outcome';
import { compileJavaScript } from '../../student/program';
import { checkProgram, compileFailed } from './realm/checker';
import './csharpLanguage';

export type TabChecked = Readonly<{ report: ExerciseReport; program: CompiledProgram | null }>;

/** The compiled program for `source` in `language`, or why not. */
export async function compileIn(
  exercise: Exercise,
  source: string,
  language: Language,
): Promise<CompileResult> {
  if (language === 'javascript') return compileJavaScript(exercise, source);
  const compiler = await compilerFor(language);
  if (!compiler) {
    return {
      ok: false,
      kind: 'syntax',
      message: `${language === 'csharp' ? 'C#' : language} is not available on this page yet.`,
      line: null,
      column: null,
    };
  }
  try {
    return await compiler(exercise, source);
  } catch (err) {
    return {
      ok: false,
      kind: 'syntax',
      message: `The ${language} compiler failed: ${err instanceof Error ? err.message : String(err)}.`,
      line: null,
      column: null,
    };
  }
}

export async function checkTab(
  exercise: Exercise,
  source: string,
  language: Language,
): Promise<TabChecked> {
  const compiled = await compileIn(exercise, source, language);
  if (!compiled.ok) return { report: compileFailed(exercise, compiled), program: null };
  const report = await checkProgram(compiled.program);
  const plays = loadedKinds.includes(report.outcome.kind);
  return { report, program: plays ? compiled.program : null };
}
