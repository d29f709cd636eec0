/**
 * Where each exercise's code sits in the code worker's script, and how a line of that script (from
 * a syntax error or an exception's stack) maps back to the student's own line. No sucrase here,
 * so the worker's runtime stays small.
 */
import type { Exercise } from './exercises';

/** Where one exercise's code sits in the worker script: student line 1 is script line `start`. */
export type LineRange = Readonly<{ exercise: Exercise; start: number; lines: number }>;

/** The global names the boot code hands over by (then deletes). */
export const RUNTIME_GLOBAL = '__ricochetStudentRuntime';
export const BOOT_GLOBAL = '__ricochetStudentBoot';

/** The exercise and student line of a line of the worker script, or null outside student code. */
export function mapLine(
  ranges: readonly LineRange[],
  scriptLine: number,
): { exercise: Exercise; line: number } | null {
  for (const r of ranges) {
    if (scriptLine >= r.start && scriptLine < r.start + r.lines) {
      return { exercise: r.exercise, line: scriptLine - r.start + 1 };
    }
  }
  return null;
}

/**
 * The student line an exception was thrown at, from its stack (V8: `at f (blob:…:12:9)`,
 * Firefox: `f@blob:…:12:9`): the first frame in `scriptUrl` that lies in student code.
 */
export function locateInStack(
  stack: string,
  scriptUrl: string,
  ranges: readonly LineRange[],
): { exercise: Exercise; line: number; column: number } | null {
  for (const text of stack.split('\n')) {
    const i = text.indexOf(scriptUrl);
    if (i < 0) continue;
    const m = /:(\d+):(\d+)\)?\s*$/.exec(text.slice(i + scriptUrl.length));
    if (!m) continue;
    const hit = mapLine(ranges, Number(m[1]));
    if (hit) return { ...hit, column: Number(m[2]) };
  }
  return null;
}
