/**
 * The line a compile error or an exception names, marked in the editor: the line tinted, a
 * wavy underline from the column to the line's end, the error as the line's title (a hover
 * tooltip), scrolled into view. The mark goes at the first edit, as Unity's red squiggle does
 * once the script is touched (a stale mark on the wrong line would mislead).
 */
import { type EditorState, type Extension, StateEffect, StateField } from '@codemirror/state';
import { Decoration, type DecorationSet, EditorView } from '@codemirror/view';
import type { ExerciseReport } from '../../student/judge';

export type ErrorAt = Readonly<{ line: number; column: number | null; message: string }>;

const setMark = StateEffect.define<ErrorAt | null>();

/** The decorations for `at` in `state`, none when the line is not in the text. */
function decorate(state: EditorState, at: ErrorAt): DecorationSet {
  if (!Number.isInteger(at.line) || at.line < 1 || at.line > state.doc.lines)
    return Decoration.none;
  const line = state.doc.line(at.line);
  const title = at.message.length > 300 ? `${at.message.slice(0, 300)}…` : at.message;
  const ranges = [
    Decoration.line({ class: 'cm-error-line', attributes: { title } }).range(line.from),
  ];
  const col = at.column !== null && Number.isInteger(at.column) ? at.column : 1;
  const from = Math.min(line.from + Math.max(0, col - 1), line.to);
  if (from < line.to) ranges.push(Decoration.mark({ class: 'cm-error-mark' }).range(from, line.to));
  return Decoration.set(ranges);
}

const field = StateField.define<DecorationSet>({
  create: () => Decoration.none,
  update(marks, tr) {
    for (const e of tr.effects)
      if (e.is(setMark)) return e.value ? decorate(tr.state, e.value) : Decoration.none;
    return tr.docChanged ? Decoration.none : marks;
  },
  provide: (f) => EditorView.decorations.from(f),
});

/** The editor extension that holds the mark. */
export const errorMark: Extension = field;

/** Marks `at` in `view` (null: clears the mark) and scrolls it into view. */
export function markError(view: EditorView, at: ErrorAt | null): void {
  const inText =
    at !== null && Number.isInteger(at.line) && at.line >= 1 && at.line <= view.state.doc.lines;
  view.dispatch({
    effects: [
      setMark.of(inText ? at : null),
      ...(inText
        ? [EditorView.scrollIntoView(view.state.doc.line(at.line).from, { y: 'center' })]
        : []),
    ],
  });
}

/** Marks the line `report` names (a compile error, an exception), or clears the mark. */
export function markReport(view: EditorView, report: ExerciseReport): void {
  const o = report.outcome;
  markError(
    view,
    o.line !== null && o.kind !== 'pass' && o.kind !== 'fail'
      ? { line: o.line, column: o.column, message: report.error ?? '' }
      : null,
  );
}
