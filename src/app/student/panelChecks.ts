/**
 * Run in the "Your code" panel: each tab's code is checked in its own sandbox in the code
 * worker (./checkTab.ts), two at a time (a shared machine has few cores), and the panel keeps
 * what each check found: its report, the program it loaded (what "Use my code" plays) and the
 * text it ran (a tab edited since is checked again before it plays). A later Run wins.
 */
import type { Exercise } from '../../student/exercises';
import type { ExerciseReport } from '../../student/judge';
import type { CompiledProgram } from '../../student/language';
import { checkTab } from './checkTab';
import type { CodeEditor } from './editor';
import { markReport } from './errorMark';
import type { TabLanguages } from './tabLanguage';

export type ChecksHost = Readonly<{
  exercises: readonly Exercise[];
  editor(ex: Exercise): CodeEditor;
  langs: TabLanguages;
  /** The tabs showing code from a link that has not run yet: Run saves and keeps them. */
  fromLink: Set<Exercise>;
  save(ex: Exercise, text: string): void;
  say(text: string): void;
  /** After a Run's reports are in (the panel shows them, and plays the new code if in use). */
  checked(): Promise<void>;
}>;

export type Checks = Readonly<{
  reports: ReadonlyMap<Exercise, ExerciseReport>;
  /** The code each tab's last check loaded, or null when it did not load. */
  programs: ReadonlyMap<Exercise, CompiledProgram | null>;
  /** True when `ex`'s text is the one its last check ran. */
  upToDate(ex: Exercise): boolean;
  /** Checks `only` (every tab by default). */
  run(only?: readonly Exercise[]): Promise<void>;
}>;

export function createChecks(host: ChecksHost): Checks {
  const reports = new Map<Exercise, ExerciseReport>();
  const programs = new Map<Exercise, CompiledProgram | null>();
  const checkedText = new Map<Exercise, string>();
  let runs = 0;
  async function run(only?: readonly Exercise[]): Promise<void> {
    const mine = ++runs;
    const linked = [...host.fromLink];
    host.fromLink.clear();
    for (const ex of linked) {
      host.save(ex, host.editor(ex).text());
      host.langs.remember(ex);
    }
    host.say('Checking…');
    const t0 = performance.now();
    const queue = [...(only ?? host.exercises)];
    const checked = new Map<Exercise, Awaited<ReturnType<typeof checkTab>> & { text: string }>();
    const worker = async () => {
      for (let ex = queue.shift(); ex !== undefined; ex = queue.shift()) {
        const text = host.editor(ex).text();
        const r = await checkTab(ex, text, host.langs.of(ex));
        checked.set(ex, { ...r, text });
      }
    };
    await Promise.all([worker(), worker()]);
    if (mine !== runs) return;
    for (const [ex, r] of checked) {
      reports.set(ex, r.report);
      programs.set(ex, r.program);
      checkedText.set(ex, r.text);
      // Marked only while the text is the one checked (an edit since clears a mark anyway).
      const editor = host.editor(ex);
      if (editor.text() === r.text) markReport(editor.view, r.report);
    }
    host.say(`Checked in ${Math.round(performance.now() - t0)} ms.`);
    await host.checked();
  }
  return {
    reports,
    programs,
    upToDate: (ex) => checkedText.get(ex) === host.editor(ex).text(),
    run,
  };
}
