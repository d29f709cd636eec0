/**
 * The "Your code" panel's shapes (what a page passes in and gets back, what a check reports)
 * and the printable report's print step; the panel itself is panel.ts.
 */
import type { ExerciseReport } from '../../student/judge';
import type { OutcomeKind } from '../../student/outcome';
import { type Language, isLanguage } from '../../student/language';
import { MAX_SOURCE, sizeMessage } from '../../student/program';
import type { Exercise } from '../../student/exercises';
import type { Fault } from '../../student/protocol';
import { el } from '../dom';
import type { SafeStorage } from '../storage';
import type { CodeRunner } from './runner';

/**
 * What `window.ricochet.studentCode.set` resolves to: the worksheet's cases passed and not,
 * `error` set for every outcome but a pass or wrong answers (a syntax error, a time-out, an
 * exception, a Promise, an unreadable value, an empty tab…), and `outcome` naming it.
 */
export type Report = {
  passed: number;
  failed: number;
  error: string | null;
  outcome: OutcomeKind | null;
  cases: {
    name: string;
    ok: boolean;
    expected: unknown;
    got: unknown;
    challenge?: boolean;
    hint?: string | null;
  }[];
};

/** What the page plays with: the exercises in use and the worker that runs them. */
export type StudentFunctions = Readonly<{ exercises: readonly Exercise[]; runner: CodeRunner }>;

export type StudentHost = Readonly<{
  scene: 'pong' | 'worksheet';
  exercises: readonly Exercise[];
  onUse(fns: StudentFunctions | null): void;
  pause(reason: string): void;
  storage: SafeStorage;
  /** False: the scene cannot be played on the student's code yet (the switch is not shown). */
  canPlay?: boolean;
  /** The address hash to read shared code from (default location.hash). */
  hash?: string;
}>;

/** How `set` reads its source: JavaScript/TypeScript (the default) or another language's. */
export type SetOptions = Readonly<{ language?: Language }>;

export type StudentCodeHandle = Readonly<{
  set(exercise: Exercise, source: string, options?: SetOptions): Promise<Report>;
  use(on: boolean): Promise<void>;
  run(): Promise<void>;
  /** The exercises in use in the scene, or null when the built-in code runs. */
  inUse(): readonly Exercise[] | null;
  /** Called by the page when the student's code failed during play. */
  fault(f: Fault): void;
  /** Called by the page when the watchdog stopped the student's code: back to the built-in code. */
  fallBack(reason: string): Promise<void>;
  readonly runner: CodeRunner;
  dispose(): void;
}>;

export function toReport(r: ExerciseReport | undefined, error: string | null): Report {
  if (!r) return { passed: 0, failed: 0, error, outcome: null, cases: [] };
  return {
    passed: r.passed,
    failed: r.failed,
    error: error ?? r.error,
    outcome: r.outcome.kind,
    cases: r.cases.map((c) => ({
      name: c.name,
      ok: c.ok,
      expected: c.expected,
      got: c.got,
      challenge: c.challenge,
      hint: c.hint,
    })),
  };
}

/**
 * Why `set(exercise, source, options)` is refused before anything reaches the editor (not this
 * scene's exercise, too big, an unknown language), or null.
 */
export function refuseSet(
  exercises: readonly Exercise[],
  exercise: Exercise,
  source: string,
  options: SetOptions,
): Report | null {
  if (!exercises.includes(exercise)) {
    return toReport(
      undefined,
      `${exercise} is not an exercise of this scene (${exercises.join(', ')}).`,
    );
  }
  const text = String(source);
  // A megabyte in the editor stalls the page.
  if (text.length > MAX_SOURCE) return toReport(undefined, sizeMessage(text.length));
  if (options.language !== undefined && !isLanguage(options.language)) {
    return toReport(undefined, `Unknown language ${JSON.stringify(options.language)}.`);
  }
  return null;
}

/** The Report button: shows (and hides) the printable report `render` makes, with Print. */
export function reportButton(
  button: (text: string, onClick: () => void, primary?: boolean) => HTMLElement,
  reportHost: HTMLElement,
  render: () => HTMLElement,
): HTMLElement {
  return button('Report', () => {
    const open = reportHost.hidden;
    reportHost.hidden = !open;
    if (open)
      reportHost.replaceChildren(
        button('Print', () => printReport(reportHost), true),
        render(),
      );
  });
}

/** Prints only the report: a copy of it at the top of the body, removed after printing. */
export function printReport(reportHost: HTMLElement): void {
  const copy = el('div', { className: 'code-print-copy' });
  copy.append(...Array.from(reportHost.querySelectorAll('.code-report'), (n) => n.cloneNode(true)));
  document.body.append(copy);
  document.body.classList.add('code-printing');
  const done = () => {
    document.body.classList.remove('code-printing');
    copy.remove();
  };
  window.addEventListener('afterprint', done, { once: true });
  window.print();
  setTimeout(done, 0);
}
