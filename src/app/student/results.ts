/**
 * The results of a check: a passed/failed line per exercise, and each failing case as a small
 * picture (the student's arrow beside the right one, their numbers) with its one-line hint. The
 * printable report uses the same pieces with the student's code above them.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import type { CaseResult, ExerciseReport } from '../../student/judge';
import { shortLabel } from '../../student/outcome';
import { el } from '../dom';
import { drawCase, PRINT_COLORS } from './pictures';
import { reflectionReport } from '../guide/reflectionReport';
import { pageStorage } from '../storage';
import { consoleText } from './console';
import { type Language, fileFor } from './language';

/** How a tab's last check is marked: only a pass is 'pass' (never a time-out or an empty tab). */
export function stateOf(r: ExerciseReport): 'pass' | 'fail' | 'error' | 'empty' {
  switch (r.outcome.kind) {
    case 'pass':
      return 'pass';
    case 'fail':
      return 'fail';
    case 'empty':
      return 'empty';
    default:
      return 'error';
  }
}

/** "Boundary: 12 of 15 passed", "Boundary: 15 of 15 passed ✓", "Boundary: syntax error (line 3)". */
export function summaryLine(r: ExerciseReport): string {
  const title = EXERCISE_INFO[r.exercise].title;
  const total = r.passed + r.failed;
  const beyond = r.cases.filter((c) => c.challenge);
  const extra =
    beyond.length > 0
      ? ` (beyond the worksheet: ${beyond.filter((c) => c.ok).length} of ${beyond.length})`
      : '';
  if (r.outcome.kind === 'pass') return `${title}: ${r.passed} of ${total} passed ✓${extra}`;
  if (r.outcome.kind === 'fail') return `${title}: ${r.passed} of ${total} passed${extra}`;
  const ran = r.cases.some((c) => c.status !== 'not-run');
  return `${title}: ${shortLabel(r.outcome)}${ran ? ` — ${r.passed} of ${total} passed` : ''} ✗`;
}

function caseItem(
  exercise: Exercise,
  c: CaseResult,
  asImage: boolean,
  beyond = false,
): HTMLElement {
  const label = `${c.name}: ${c.hint ?? (c.ok ? 'passed' : 'not run')}`;
  const canvas = el('canvas', {
    className: 'code-case-picture',
    attrs: { role: 'img', 'aria-label': label },
  });
  // The printable report uses images, which survive being copied for printing, drawn in ink-light
  // colours on white (it is printed to be handed in).
  if (asImage) drawCase(canvas, exercise, c, 280, 170, PRINT_COLORS);
  else drawCase(canvas, exercise, c);
  const picture = asImage
    ? el('img', {
        className: 'code-case-picture',
        attrs: { src: canvas.toDataURL('image/png'), alt: label, width: '280', height: '170' },
      })
    : canvas;
  const mark = c.ok ? '✓' : beyond ? '○' : '✗';
  return el('li', { className: `code-case ${c.ok ? 'ok' : beyond ? 'beyond' : 'failed'}` }, [
    el('div', { className: 'code-case-name', text: `${mark} ${c.name}` }),
    picture,
    el('div', {
      className: 'code-case-hint',
      text: c.ok && beyond ? 'Your test knows the wall ends here.' : (c.hint ?? ''),
    }),
  ]);
}

/** The failing cases of one report, drawn; `all` draws the passing ones too (the report view). */
export function renderCases(r: ExerciseReport, all = false): HTMLElement {
  const core = r.cases.filter((c) => !c.challenge);
  const shown = all ? core : core.filter((c) => !c.ok && c.status !== 'not-run');
  const list = el(
    'ul',
    { className: 'code-cases' },
    shown.map((c) => caseItem(r.exercise, c, all)),
  );
  const box = el('div', { className: 'code-results' }, []);
  if (r.outcome.kind === 'empty') {
    box.append(el('p', { className: 'code-hint', text: r.error ?? '' }));
    return box;
  }
  if (r.error)
    box.append(el('p', { className: 'code-error', text: r.error, attrs: { role: 'alert' } }));
  if (!all && r.outcome.kind === 'pass') {
    box.append(el('p', { className: 'code-pass', text: `All ${r.passed} cases pass.` }));
  }
  const failing = core.filter((c) => c.status === 'fail' || c.status === 'error').length;
  if (!all && failing > 0) {
    box.append(
      el('p', {
        text: `${failing} failing case${failing === 1 ? '' : 's'}: the right answer is green, yours orange.`,
      }),
    );
  }
  const notRun = core.filter((c) => c.status === 'not-run').length;
  if (!all && notRun > 0 && notRun < core.length) {
    box.append(
      el('p', { text: `${notRun} case${notRun === 1 ? '' : 's'} did not run after that.` }),
    );
  }
  box.append(list);
  const beyond = r.cases.filter((c) => c.challenge && c.status !== 'not-run');
  if (beyond.length > 0) {
    box.append(
      el('h4', { className: 'code-beyond-title', text: 'Beyond the worksheet (not counted)' }),
      el('p', {
        className: 'code-beyond-intro',
        text: 'The worksheet treats the wall as a line. A real wall ends: these cases ask whether your test knows where.',
      }),
      el(
        'ul',
        { className: 'code-cases code-beyond' },
        beyond.map((c) => caseItem(r.exercise, c, all, true)),
      ),
    );
  }
  if (r.log.length > 0) {
    box.append(
      el('h4', { className: 'code-console-title', text: 'Console' }),
      el('pre', { className: 'code-console', text: consoleText(r.log) }),
    );
  }
  return box;
}

/** The printable report: for each exercise, the code and every case's result and picture. */
export function renderReport(
  scene: string,
  entries: readonly {
    exercise: Exercise;
    source: string;
    language?: Language;
    report: ExerciseReport | null;
  }[],
): HTMLElement {
  const when = new Date().toISOString().slice(0, 16).replace('T', ' ');
  const root = el('section', { className: 'code-report', attrs: { 'aria-label': 'Report' } }, [
    el('h2', { text: `Ricochet — my code (${scene}), ${when} UTC` }),
  ]);
  for (const e of entries) {
    const info = EXERCISE_INFO[e.exercise];
    root.append(
      el('h3', { text: `${info.title} — ${info.question}` }),
      ...(e.language === 'csharp'
        ? [
            el('p', {
              className: 'code-report-language',
              text: `In C#: ${fileFor(e.exercise, 'csharp')}`,
            }),
          ]
        : []),
      el('pre', { className: 'code-report-source', text: e.source }),
      e.report
        ? el('div', {}, [el('p', { text: summaryLine(e.report) }), renderCases(e.report, true)])
        : el('p', { text: 'Not run yet.' }),
    );
  }
  root.append(...reflectionReport(pageStorage()));
  return root;
}
