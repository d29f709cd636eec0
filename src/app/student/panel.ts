/**
 * The "Your code" panel: one tab per exercise with its own editor, Run, Reset to starter,
 * Download/Load .ts, Share link, a printable Report, and "Play with my code". Code is saved per
 * exercise (store.ts); code from a link is shown and only runs when the student presses Run.
 * The checks run in the code worker (runner.ts); this file only wires the page's side: the
 * tabs are ./panelTabs.ts, Run is ./panelChecks.ts, "Use my code" is ./panelPlay.ts.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import { el } from '../dom';
import type { CodeEditor } from './editor';
import { renderCases, renderReport, stateOf, summaryLine } from './results';
import { CodeRunner } from './runner';
import { type KeepingContext, followOtherTabs, saver } from './keeping';
import { fileTools } from './fileTools';
import { starterFor } from './language';
import { playSwitch } from './playSwitch';
import { type TabLanguages, tabLanguages } from './tabLanguage';
import { type Checks, createChecks } from './panelChecks';
import { createPlay } from './panelPlay';
import { openTabs } from './panelTabs';
import { unityDownload } from './unityDownload';
import {
  type StudentCodeHandle,
  type StudentHost,
  refuseSet,
  reportButton,
  toReport,
} from './panelTypes';
import './student.css';

export type { Report, StudentCodeHandle, StudentFunctions, StudentHost } from './panelTypes';

/** The panel's parts that hold no state: status line, notices, hosts for the results. */
function panelElements(scene: string) {
  return {
    status: el('p', { className: 'code-status', attrs: { 'aria-live': 'polite' } }),
    notice: el('div', { className: 'code-notice', attrs: { 'aria-live': 'polite' } }),
    summary: el('ul', { className: 'code-summary' }),
    resultsHost: el('div', { className: 'code-results-host' }),
    reportHost: el('div', { className: 'code-report-host', attrs: { hidden: '' } }),
    editorsHost: el('div', { className: 'code-editors' }),
    tabs: el('div', {
      className: 'code-tabs',
      attrs: { role: 'tablist', 'aria-label': 'Exercises' },
    }),
    fileInput: el('input', {
      attrs: { type: 'file', accept: '.ts,.js,.cs,.txt,text/plain', hidden: '' },
    }) as HTMLInputElement,
    keys: el('p', {
      className: 'code-keys',
      text: 'Tab indents. To leave the editor with the keyboard: Esc, then Tab. Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes.',
      attrs: { id: `code-keys-${scene}` },
    }),
  };
}

type PanelElements = ReturnType<typeof panelElements>;

const button = (text: string, onClick: () => void, primary = false) => {
  const b = el('button', {
    className: primary ? 'button primary' : 'button',
    text,
    attrs: { type: 'button' },
  });
  b.addEventListener('click', onClick);
  return b;
};

export function mountPanel(container: HTMLElement, host: StudentHost): StudentCodeHandle {
  const els = panelElements(host.scene);
  const { status, notice } = els;
  const editors = new Map<Exercise, CodeEditor>();
  const fromLink = new Set<Exercise>();
  let current: Exercise = host.exercises[0]!;
  const say = (text: string) => (status.textContent = text);
  const warn = (text: string, actions: HTMLElement[] = []) => {
    notice.replaceChildren(
      el('p', { className: 'code-warning', text, attrs: { role: 'alert' } }),
      ...actions,
    );
  };
  const langs: TabLanguages = tabLanguages({
    storage: host.storage,
    exercises: host.exercises,
    editor: (ex) => editors.get(ex),
    say,
    save: (ex, text) => save(ex, text),
    switched: (ex) => {
      if (fromLink.delete(ex))
        keeping.alert(
          `${EXERCISE_INFO[ex].title} shows your own code now, not the link's (open the link again to see it).`,
        );
    },
  });
  const runner = new CodeRunner({
    onRestart: (why) => say(`${why} was stopped after 1 s; the code worker was restarted.`),
  });
  const keeping: KeepingContext = {
    storage: host.storage,
    exercises: host.exercises,
    editor: (ex) => editors.get(ex)!,
    langs,
    fromLink,
    select: (ex) => select(ex),
    say,
    alert: (text) =>
      notice.prepend(el('p', { className: 'code-warning', text, attrs: { role: 'alert' } })),
  };
  const save = saver(keeping);
  const tabs = openTabs(
    {
      ...els,
      scene: host.scene,
      hash: host.hash ?? globalThis.location?.hash ?? '',
      keysId: els.keys.id,
      keeping,
      save,
      editors,
      warn,
    },
    host.exercises,
  );
  const unfollow = followOtherTabs(keeping);

  const checks = createChecks({
    exercises: host.exercises,
    editor: (ex) => editors.get(ex)!,
    langs,
    fromLink,
    save,
    say,
    checked: async () => {
      showResults();
      if (play.inUse()) await play.use(true);
    },
  });
  const playing = playSwitch(button, (on) => void play.use(on));
  const play = createPlay({
    host,
    checks,
    runner,
    fromLink,
    say,
    warn,
    select: (ex) => select(ex),
    synced: (mine) => playing.sync(mine),
  });

  function select(ex: Exercise): void {
    current = ex;
    for (const [id, t] of tabs) {
      t.box.hidden = id !== ex;
      t.button.setAttribute('aria-selected', String(id === ex));
    }
    langs.show(ex);
    showResults();
  }
  const showResults = (): void =>
    renderResults(els, host.exercises, current, checks.reports, (ex) => tabs.get(ex)!.button);

  layOut(container, els, langs, [
    button('Run', () => void checks.run(), true),
    button('Reset to starter', () => {
      editors.get(current)!.setText(starterFor(current, langs.of(current)));
      say(`${EXERCISE_INFO[current].title}: back to the starter (Ctrl+Z brings your code back).`);
    }),
    ...fileButtons(els, say, () => current, editors, langs),
    unityDownload({ button, notice, say, storage: host.storage, langs, editors }),
    reportButton(button, els.reportHost, () =>
      renderReport(
        host.scene,
        host.exercises.map((ex) => ({
          exercise: ex,
          source: editors.get(ex)!.text(),
          language: langs.of(ex),
          report: checks.reports.get(ex) ?? null,
        })),
      ),
    ),
    ...(host.canPlay === false ? [] : [playing.element]),
    els.fileInput,
  ]);
  select(current);

  return {
    async set(exercise, source, options = {}) {
      const refused = refuseSet(host.exercises, exercise, source, options);
      if (refused) return refused;
      select(exercise);
      langs.put(exercise, options.language ?? 'javascript', String(source));
      await checks.run([exercise]);
      const r = checks.reports.get(exercise);
      return toReport(r, r?.error ?? null);
    },
    use: play.use,
    run: checks.run,
    inUse: play.inUse,
    fault: play.fault,
    fallBack: play.fallBack,
    runner,
    dispose: () => {
      unfollow();
      runner.stop();
    },
  };
}

/** Download, Load and Share for the tab shown (./fileTools.ts). */
function fileButtons(
  els: PanelElements,
  say: (text: string) => void,
  current: () => Exercise,
  editors: ReadonlyMap<Exercise, CodeEditor>,
  langs: TabLanguages,
): HTMLElement[] {
  const { download, load, share } = fileTools({
    button,
    fileInput: els.fileInput,
    notice: els.notice,
    say,
    current,
    editor: () => editors.get(current())!,
    sources: () => Object.fromEntries([...editors].map(([ex, ed]) => [ex, ed.text()])),
    langs,
  });
  return [download, load, share];
}

/** The tab shown's cases (or what to do), and one summary line per tab, its state on its tab. */
function renderResults(
  els: PanelElements,
  exercises: readonly Exercise[],
  current: Exercise,
  reports: Checks['reports'],
  tabButton: (ex: Exercise) => HTMLButtonElement,
): void {
  const r = reports.get(current);
  els.resultsHost.replaceChildren(
    r
      ? renderCases(r)
      : el('p', {
          className: 'code-hint',
          text: `${EXERCISE_INFO[current].question}. Press Run to check your ${EXERCISE_INFO[current].fn}.`,
        }),
  );
  els.summary.replaceChildren(
    ...exercises.map((ex) => {
      const rep = reports.get(ex);
      const state = rep ? stateOf(rep) : 'none';
      tabButton(ex).dataset.state = state;
      return el('li', {
        className: state === 'none' ? '' : state,
        text: rep ? summaryLine(rep) : `${EXERCISE_INFO[ex].title}: not run`,
      });
    }),
  );
}

/** The panel in reading order: heading, intro, tabs, language, editors, toolbar, results. */
function layOut(
  container: HTMLElement,
  els: PanelElements,
  langs: TabLanguages,
  toolbar: readonly HTMLElement[],
): void {
  container.classList.add('code-panel');
  container.replaceChildren(
    el('h2', { text: 'Your code' }),
    el('p', {
      className: 'code-intro',
      text: 'Write the worksheet’s functions here, check them case by case, then play the scene with them. In JavaScript, plain { x, y } objects work; so does Vector2 (Vector2.Perpendicular, .normalized, Vector2.Dot, .magnitude, Vector2.Project, .plus, .minus, .times). In C#, write the worksheet’s Unity script, as in Unity.',
    }),
    els.tabs,
    langs.element,
    els.editorsHost,
    els.keys,
    el('div', { className: 'toolbar code-toolbar' }, toolbar),
    els.status,
    els.notice,
    els.summary,
    els.resultsHost,
    els.reportHost,
  );
}
