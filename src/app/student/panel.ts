/**
 * The "Your code" panel: one tab per exercise with its own editor, Run, Reset to starter,
 * Download/Load .ts, Share link, a printable Report, and "Play with my code". Code is saved per
 * exercise (store.ts); code from a link is shown and only runs when the student presses Run.
 * The checks run in the code worker (runner.ts); this file only wires the page's side.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import type { ExerciseReport } from '../../student/judge';
import type { CompiledProgram, Language } from '../../student/language';
import type { Fault } from '../../student/protocol';
import { el } from '../dom';
import { type CodeEditor, createEditor } from './editor';
import { renderCases, renderReport, stateOf, summaryLine } from './results';
import { CodeRunner } from './runner';
import { checkTab } from './checkTab';
import {
  type KeepingContext,
  followOtherTabs,
  linkedTab,
  restoreButtons,
  saver,
  showSavedText,
} from './keeping';
import { loadCode, readShared } from './store';
import { fileTools } from './fileTools';
import { starterFor } from './language';
import { faultText, playSwitch } from './playSwitch';
import { markReport } from './errorMark';
import { tabLanguages } from './tabLanguage';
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

export function mountPanel(container: HTMLElement, host: StudentHost): StudentCodeHandle {
  const status = el('p', { className: 'code-status', attrs: { 'aria-live': 'polite' } });
  const notice = el('div', { className: 'code-notice', attrs: { 'aria-live': 'polite' } });
  const summary = el('ul', { className: 'code-summary' });
  const resultsHost = el('div', { className: 'code-results-host' });
  const reportHost = el('div', { className: 'code-report-host', attrs: { hidden: '' } });
  const editorsHost = el('div', { className: 'code-editors' });
  const tabs = el('div', {
    className: 'code-tabs',
    attrs: { role: 'tablist', 'aria-label': 'Exercises' },
  });
  const fileInput = el('input', {
    attrs: { type: 'file', accept: '.ts,.js,.cs,.txt,text/plain', hidden: '' },
  }) as HTMLInputElement;

  const keysId = `code-keys-${host.scene}`;
  const keys = el('p', {
    className: 'code-keys',
    text: 'Tab indents. To leave the editor with the keyboard: Esc, then Tab. Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes.',
    attrs: { id: keysId },
  });
  const editors = new Map<Exercise, CodeEditor>();
  const boxes = new Map<Exercise, HTMLElement>();
  const tabButtons = new Map<Exercise, HTMLButtonElement>();
  const reports = new Map<Exercise, ExerciseReport>();
  /** The code each tab's last check loaded (what "Use my code" plays), or null. */
  const programs = new Map<Exercise, CompiledProgram | null>();
  /** The text each tab's last check ran (a tab edited since is checked again before it plays). */
  const checkedText = new Map<Exercise, string>();
  const langs = tabLanguages({
    storage: host.storage,
    exercises: host.exercises,
    editor: (ex) => editors.get(ex),
    say: (text) => say(text),
    save: (ex, text) => save(ex, text),
    switched: (ex) => {
      if (fromLink.delete(ex))
        keeping.alert(
          `${EXERCISE_INFO[ex].title} shows your own code now, not the link's (open the link again to see it).`,
        );
    },
  });
  const fromLink = new Set<Exercise>();
  let current: Exercise = host.exercises[0]!;
  let using: readonly Exercise[] | null = null;
  const runner = new CodeRunner({
    onRestart: (why) => say(`${why} was stopped after 1 s; the code worker was restarted.`),
  });

  const say = (text: string) => (status.textContent = text);
  const warn = (text: string, actions: HTMLElement[] = []) => {
    notice.replaceChildren(
      el('p', { className: 'code-warning', text, attrs: { role: 'alert' } }),
      ...actions,
    );
  };

  // Saved code, then code from a link (shown, not run, not saved until Run).
  const shared = readShared(host.hash ?? globalThis.location?.hash ?? '');
  const notes: string[] = [...langs.notices];
  const keeping: KeepingContext = {
    storage: host.storage,
    exercises: host.exercises,
    editor: (ex) => editors.get(ex)!,
    langs,
    fromLink,
    select: (ex) => select(ex),
    say: (text) => say(text),
    alert: (text) =>
      notice.prepend(el('p', { className: 'code-warning', text, attrs: { role: 'alert' } })),
  };
  const save = saver(keeping);
  /** Each linked tab's own code, when the link would change it. */
  const own = new Map<Exercise, { language: Language; source: string }>();
  for (const ex of host.exercises) {
    const saved = loadCode(host.storage, ex, langs.of(ex));
    let doc = saved.source ?? starterFor(ex, langs.of(ex));
    if (saved.notice) notes.push(`${EXERCISE_INFO[ex].title}: ${saved.notice}`);
    if (shared.kind === 'ok' && shared.sources[ex] !== undefined) {
      doc = shared.sources[ex];
      const mine = linkedTab(
        keeping,
        ex,
        doc,
        shared.languages?.[ex] ?? 'javascript',
        saved.source,
      );
      if (mine) own.set(ex, mine);
    }
    const box = el('div', {
      className: 'code-editor',
      attrs: { role: 'tabpanel', id: `code-tab-${host.scene}-${ex}` },
    });
    editorsHost.append(box);
    boxes.set(ex, box);
    editors.set(
      ex,
      createEditor(
        box,
        doc,
        `Your code: ${EXERCISE_INFO[ex].fn}`,
        (text) => save(ex, text),
        keysId,
      ),
    );
    langs.attach(ex);
    if (saved.unreadable !== undefined) notice.append(showSavedText(keeping, ex, saved.unreadable));
    const b = el('button', {
      className: 'code-tab',
      text: EXERCISE_INFO[ex].title,
      attrs: { role: 'tab', 'aria-controls': `code-tab-${host.scene}-${ex}`, type: 'button' },
    }) as HTMLButtonElement;
    b.addEventListener('click', () => select(ex));
    tabs.append(b);
    tabButtons.set(ex, b);
  }
  if (notes.length > 0)
    notice.prepend(el('p', { className: 'code-warning', text: notes.join(' ') }));
  if (shared.kind === 'ok') {
    warn(
      own.size > 0
        ? 'This code came from a link. Read it first: it runs only when you press Run. Your own code is kept: Restore my code brings it back, before or after Run.'
        : 'This code came from a link. Read it first: it runs only when you press Run.',
      restoreButtons(keeping, own),
    );
  } else if (shared.kind === 'bad') warn(shared.message);
  const unfollow = followOtherTabs(keeping);

  function select(ex: Exercise): void {
    current = ex;
    for (const [id, box] of boxes) box.hidden = id !== ex;
    for (const [id, b] of tabButtons) b.setAttribute('aria-selected', String(id === ex));
    langs.show(ex);
    showResults();
  }

  function showResults(): void {
    const r = reports.get(current);
    resultsHost.replaceChildren(
      r
        ? renderCases(r)
        : el('p', {
            className: 'code-hint',
            text: `${EXERCISE_INFO[current].question}. Press Run to check your ${EXERCISE_INFO[current].fn}.`,
          }),
    );
    summary.replaceChildren(
      ...host.exercises.map((ex) => {
        const rep = reports.get(ex);
        const b = tabButtons.get(ex)!;
        const state = rep ? stateOf(rep) : 'none';
        b.dataset.state = state;
        return el('li', {
          className: state === 'none' ? '' : state,
          text: rep ? summaryLine(rep) : `${EXERCISE_INFO[ex].title}: not run`,
        });
      }),
    );
  }

  function sources(): Partial<Record<Exercise, string>> {
    const out: Partial<Record<Exercise, string>> = {};
    for (const [ex, ed] of editors) out[ex] = ed.text();
    return out;
  }

  let runs = 0;
  async function run(only?: readonly Exercise[]): Promise<void> {
    const mine = ++runs;
    const linked = [...fromLink];
    fromLink.clear();
    for (const ex of linked) {
      save(ex, editors.get(ex)!.text());
      langs.remember(ex);
    }
    say('Checking…');
    const t0 = performance.now();
    // Each tab in its own sandbox, two at a time (a shared machine has few cores).
    const queue = [...(only ?? host.exercises)];
    const checked = new Map<Exercise, Awaited<ReturnType<typeof checkTab>> & { text: string }>();
    const worker = async () => {
      for (let ex = queue.shift(); ex !== undefined; ex = queue.shift()) {
        const text = editors.get(ex)!.text();
        const r = await checkTab(ex, text, langs.of(ex));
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
      if (editors.get(ex)!.text() === r.text) markReport(editors.get(ex)!.view, r.report);
    }
    say(`Checked in ${Math.round(performance.now() - t0)} ms.`);
    showResults();
    if (using) await use(true);
  }

  async function use(on: boolean): Promise<void> {
    if (on && host.canPlay === false) {
      say('This scene cannot be played on your code yet: the checks run, the built-in code plays.');
      return;
    }
    if (!on) {
      using = null;
      syncSwitch();
      host.onUse(null);
      say('The built-in code runs the scene.');
      return;
    }
    if (fromLink.size > 0) {
      say('The code from the link has not run yet: press Run first, then Use my code.');
      return;
    }
    // Tabs not checked yet, or edited since: checked first, so the scene plays what was judged.
    const stale = host.exercises.filter((ex) => checkedText.get(ex) !== editors.get(ex)!.text());
    if (stale.length > 0) {
      const wasUsing = using !== null;
      await run(stale);
      if (wasUsing) return; // run() played the new code already
    }
    // A tab whose code did not load (empty, a syntax error…) is not played: the built-in answer
    // stands in for it.
    const ready = host.exercises.filter((ex) => programs.get(ex));
    const problems =
      ready.length > 0 ? await runner.load(ready.map((ex) => programs.get(ex)!)) : {};
    const inUse = ready.filter((ex) => problems[ex] === undefined);
    if (inUse.length === 0) {
      using = null;
      syncSwitch();
      host.onUse(null);
      say('None of your functions could be loaded, so the built-in code runs the scene.');
      return;
    }
    using = inUse;
    syncSwitch();
    host.onUse({ exercises: inUse, runner });
    say(`Playing with your ${inUse.map((ex) => EXERCISE_INFO[ex].fn).join(', ')}.`);
  }

  /** The watchdog stopped the student's code mid-play: the built-in code plays, and why. */
  async function fallBack(reason: string): Promise<void> {
    await use(false);
    warn(
      `${reason} The built-in code plays the scene now. Fix your code, press Run, then Use my code.`,
    );
  }

  function fault(f: Fault): void {
    const text = faultText(f, programs.get(f.exercise));
    host.pause(text);
    const builtIn = el('button', { className: 'button primary', text: 'Use the built-in code' });
    builtIn.addEventListener('click', () => void use(false));
    warn(`Your code stopped the game. ${text}`, [builtIn]);
    select(f.exercise);
  }

  const button = (text: string, onClick: () => void, primary = false) => {
    const b = el('button', {
      className: primary ? 'button primary' : 'button',
      text,
      attrs: { type: 'button' },
    });
    b.addEventListener('click', onClick);
    return b;
  };

  const reset = button('Reset to starter', () => {
    editors.get(current)!.setText(starterFor(current, langs.of(current)));
    say(`${EXERCISE_INFO[current].title}: back to the starter (Ctrl+Z brings your code back).`);
  });
  const { download, load, share } = fileTools({
    button,
    fileInput,
    notice,
    say,
    current: () => current,
    editor: () => editors.get(current)!,
    sources,
    langs,
  });
  const unity = unityDownload({ button, notice, say, storage: host.storage, langs, editors });
  const report = reportButton(button, reportHost, () =>
    renderReport(
      host.scene,
      host.exercises.map((ex) => ({
        exercise: ex,
        source: editors.get(ex)!.text(),
        language: langs.of(ex),
        report: reports.get(ex) ?? null,
      })),
    ),
  );
  const runBtn = button('Run', () => void run(), true);
  const playing = playSwitch(button, (on) => void use(on));
  const syncSwitch = () => playing.sync(using !== null);

  container.classList.add('code-panel');
  container.replaceChildren(
    el('h2', { text: 'Your code' }),
    el('p', {
      className: 'code-intro',
      text: 'Write the worksheet’s functions here, check them case by case, then play the scene with them. In JavaScript, plain { x, y } objects work; so does Vector2 (Vector2.Perpendicular, .normalized, Vector2.Dot, .magnitude, Vector2.Project, .plus, .minus, .times). In C#, write the worksheet’s Unity script, as in Unity.',
    }),
    tabs,
    langs.element,
    editorsHost,
    keys,
    el('div', { className: 'toolbar code-toolbar' }, [
      runBtn,
      reset,
      download,
      load,
      share,
      unity,
      report,
      ...(host.canPlay === false ? [] : [playing.element]),
      fileInput,
    ]),
    status,
    notice,
    summary,
    resultsHost,
    reportHost,
  );
  select(current);

  return {
    async set(exercise, source, options = {}) {
      const refused = refuseSet(host.exercises, exercise, source, options);
      if (refused) return refused;
      select(exercise);
      langs.put(exercise, options.language ?? 'javascript', String(source));
      await run([exercise]);
      const r = reports.get(exercise);
      return toReport(r, r?.error ?? null);
    },
    use,
    run,
    inUse: () => using,
    fault,
    fallBack,
    runner,
    dispose: () => {
      unfollow();
      runner.stop();
    },
  };
}
