/**
 * The results of a check: a passed/failed line per exercise, and each failing case as a small
 * picture (the student's arrow beside the right one, their numbers) with its one-line hint. The
 * printable report uses the same pieces with the student's code above them.
 */
import type { CaseResult, ExerciseReport } from '../../student/check';
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import { el } from '../dom';
import { drawCase, PRINT_COLORS } from './pictures';
import { reflectionReport } from '../guide/reflectionReport';
import { pageStorage } from '../storage';

/** "Boundary: 12 of 15 passed" (or the error). */
export function summaryLine(r: ExerciseReport): string {
  const total = r.passed + r.failed;
  const head = `${EXERCISE_INFO[r.exercise].title}: ${r.passed} of ${total} passed`;
  return r.failed === 0 ? `${head} ✓` : head;
}

function caseItem(exercise: Exercise, c: CaseResult, asImage: boolean): HTMLElement {
  const label = `${c.name}: ${c.hint ?? 'passed'}`;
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
  return el('li', { className: `code-case ${c.ok ? 'ok' : 'failed'}` }, [
    el('div', { className: 'code-case-name', text: `${c.ok ? '✓' : '✗'} ${c.name}` }),
    picture,
    el('div', { className: 'code-case-hint', text: c.hint ?? '' }),
  ]);
}

/** The failing cases of one report, drawn; `all` draws the passing ones too (the report view). */
export function renderCases(r: ExerciseReport, all = false): HTMLElement {
  const shown = all ? r.cases : r.cases.filter((c) => !c.ok);
  const list = el(
    'ul',
    { className: 'code-cases' },
    shown.map((c) => caseItem(r.exercise, c, all)),
  );
  const box = el('div', { className: 'code-results' }, []);
  if (r.error)
    box.append(el('p', { className: 'code-error', text: r.error, attrs: { role: 'alert' } }));
  if (!all && r.failed === 0) {
    box.append(el('p', { className: 'code-pass', text: `All ${r.passed} cases pass.` }));
  }
  if (!all && r.failed > 0) {
    box.append(
      el('p', {
        text: `${r.failed} failing case${r.failed === 1 ? '' : 's'}: the right answer is green, yours orange.`,
      }),
    );
  }
  box.append(list);
  return box;
}

/** The printable report: for each exercise, the code and every case's result and picture. */
export function renderReport(
  scene: string,
  entries: readonly { exercise: Exercise; source: string; report: ExerciseReport | null }[],
): HTMLElement {
  const when = new Date().toISOString().slice(0, 16).replace('T', ' ');
  const root = el('section', { className: 'code-report', attrs: { 'aria-label': 'Report' } }, [
    el('h2', { text: `Ricochet — my code (${scene}), ${when} UTC` }),
  ]);
  for (const e of entries) {
    const info = EXERCISE_INFO[e.exercise];
    root.append(
      el('h3', { text: `${info.title} — ${info.question}` }),
      el('pre', { className: 'code-report-source', text: e.source }),
      e.report
        ? el('div', {}, [el('p', { text: summaryLine(e.report) }), renderCases(e.report, true)])
        : el('p', { text: 'Not run yet.' }),
    );
  }
  root.append(...reflectionReport(pageStorage()));
  return root;
}
