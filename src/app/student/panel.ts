/**
 * The "Your code" panel: one tab per exercise with its own editor, Run, Reset to starter,
 * Download/Load .ts, Share link, a printable Report, and "Play with my code". Code is saved per
 * exercise (store.ts); code from a link is shown and only runs when the student presses Run.
 * The checks run in the code worker (runner.ts); this file only wires the page's side.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import type { ExerciseReport } from '../../student/judge';
import { type CompiledProgram, type Language, isLanguage } from '../../student/language';
import type { Fault } from '../../student/protocol';
import { MAX_SOURCE, sizeMessage } from '../../student/program';
import { STARTERS } from '../../student/starters';
import { el } from '../dom';
import { type CodeEditor, createEditor } from './editor';
import { renderCases, renderReport, stateOf, summaryLine } from './results';
import { CodeRunner } from './runner';
import { checkTab } from './checkTab';
import { loadCode, readShared, saveCode } from './store';
import { fileTools } from './fileTools';
import { type StudentCodeHandle, type StudentHost, printReport, toReport } from './panelTypes';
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
    attrs: { type: 'file', accept: '.ts,.js,.txt,text/plain', hidden: '' },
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
  const languages = new Map<Exercise, Language>();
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
  const notes: string[] = [];
  for (const ex of host.exercises) {
    const saved = loadCode(host.storage, ex);
    let doc = saved.source ?? STARTERS[ex];
    if (saved.notice) notes.push(`${EXERCISE_INFO[ex].title}: ${saved.notice}`);
    if (shared.kind === 'ok' && shared.sources[ex] !== undefined) {
      doc = shared.sources[ex];
      fromLink.add(ex);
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
        (text) => {
          if (!fromLink.has(ex)) saveCode(host.storage, ex, text);
        },
        keysId,
      ),
    );
    if (saved.unreadable !== undefined) {
      const raw = saved.unreadable;
      const show = el('button', {
        className: 'button',
        text: `Show saved text (${EXERCISE_INFO[ex].title})`,
      });
      show.addEventListener('click', () => {
        select(ex);
        editors.get(ex)!.setText(raw);
      });
      notice.append(show);
    }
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
      'This code came from a link. Read it first: it runs only when you press Run (your own saved code is kept until then).',
    );
  } else if (shared.kind === 'bad') warn(shared.message);

  function select(ex: Exercise): void {
    current = ex;
    for (const [id, box] of boxes) box.hidden = id !== ex;
    for (const [id, b] of tabButtons) b.setAttribute('aria-selected', String(id === ex));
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
    for (const ex of fromLink) saveCode(host.storage, ex, editors.get(ex)!.text());
    fromLink.clear();
    say('Checking…');
    const t0 = performance.now();
    // Each tab in its own sandbox, two at a time (a shared machine has few cores).
    const queue = [...(only ?? host.exercises)];
    const checked = new Map<Exercise, Awaited<ReturnType<typeof checkTab>> & { text: string }>();
    const worker = async () => {
      for (let ex = queue.shift(); ex !== undefined; ex = queue.shift()) {
        const text = editors.get(ex)!.text();
        const r = await checkTab(ex, text, languages.get(ex) ?? 'javascript');
        checked.set(ex, { ...r, text });
      }
    };
    await Promise.all([worker(), worker()]);
    if (mine !== runs) return;
    for (const [ex, r] of checked) {
      reports.set(ex, r.report);
      programs.set(ex, r.program);
      checkedText.set(ex, r.text);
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
    const where = f.line !== null ? ` (line ${f.line})` : '';
    const text = `${f.call}${where}: ${f.message}${f.input ? ` — called with ${f.input.length > 200 ? `${f.input.slice(0, 200)}…` : f.input}` : ''}`;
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
    editors.get(current)!.setText(STARTERS[current]);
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
  });
  const report = button('Report', () => {
    const open = reportHost.hidden;
    reportHost.hidden = !open;
    if (open) {
      const printBtn = button('Print', () => printReport(reportHost), true);
      reportHost.replaceChildren(
        printBtn,
        renderReport(
          host.scene,
          host.exercises.map((ex) => ({
            exercise: ex,
            source: editors.get(ex)!.text(),
            report: reports.get(ex) ?? null,
          })),
        ),
      );
    }
  });
  const runBtn = button('Run', () => void run(), true);
  // Which code plays the scene: two buttons, the one in force pressed (and said in the status).
  const mineBtn = button('Use my code', () => void use(true));
  const builtInBtn = button('Use built-in', () => void use(false));
  const switchBox = el(
    'div',
    {
      className: 'code-switch',
      attrs: { role: 'group', 'aria-label': 'Which code plays the scene' },
    },
    [mineBtn, builtInBtn],
  );
  function syncSwitch(): void {
    mineBtn.setAttribute('aria-pressed', String(using !== null));
    builtInBtn.setAttribute('aria-pressed', String(using === null));
  }
  syncSwitch();

  container.classList.add('code-panel');
  container.replaceChildren(
    el('h2', { text: 'Your code' }),
    el('p', {
      className: 'code-intro',
      text: 'Write the worksheet’s functions here, check them case by case, then play the scene with them. Plain { x, y } objects work; so does Vector2 (Vector2.Perpendicular, .normalized, Vector2.Dot, .magnitude, Vector2.Project, .plus, .minus, .times).',
    }),
    tabs,
    editorsHost,
    keys,
    el('div', { className: 'toolbar code-toolbar' }, [
      runBtn,
      reset,
      download,
      load,
      share,
      report,
      ...(host.canPlay === false ? [] : [switchBox]),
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
      if (!host.exercises.includes(exercise)) {
        return toReport(
          undefined,
          `${exercise} is not an exercise of this scene (${host.exercises.join(', ')}).`,
        );
      }
      const text = String(source);
      if (text.length > MAX_SOURCE) {
        // Refused before it reaches the editor: a megabyte in the editor stalls the page.
        return toReport(undefined, sizeMessage(text.length));
      }
      if (options.language !== undefined && !isLanguage(options.language)) {
        return toReport(undefined, `Unknown language ${JSON.stringify(options.language)}.`);
      }
      if (options.language) languages.set(exercise, options.language);
      select(exercise);
      editors.get(exercise)!.setText(text);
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
    dispose: () => runner.stop(),
  };
}
