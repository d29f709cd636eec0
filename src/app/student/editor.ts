/**
 * The code editor: CodeMirror 6 (@codemirror/view, state and language, which
 * @codemirror/lang-javascript brings) with JavaScript/TypeScript highlighting, line numbers,
 * bracket matching, a dark theme in the site's colours, Tab to indent, and a small undo/redo
 * history (the installed `codemirror` package is the old version 5 line, and
 * @codemirror/commands is not installed, so the history is written here: each edit stores its
 * inverse change set).
 */
import { javascript } from '@codemirror/lang-javascript';
import {
  HighlightStyle,
  bracketMatching,
  indentOnInput,
  syntaxHighlighting,
} from '@codemirror/language';
import { type ChangeSet, EditorState, type Extension, Transaction } from '@codemirror/state';
import {
  EditorView,
  drawSelection,
  highlightActiveLine,
  highlightActiveLineGutter,
  keymap,
  lineNumbers,
} from '@codemirror/view';
import { tags as t } from '@lezer/highlight';

const style = HighlightStyle.define([
  { tag: t.keyword, color: '#ff9fd1' },
  { tag: [t.function(t.variableName), t.function(t.propertyName)], color: '#ffd166' },
  { tag: [t.typeName, t.className], color: '#4cc9f0' },
  { tag: [t.number, t.bool, t.null], color: '#ffb86b' },
  { tag: t.string, color: '#9be89b' },
  { tag: t.comment, color: '#8fa3bf', fontStyle: 'italic' },
  { tag: t.propertyName, color: '#cfe3ff' },
  { tag: t.operator, color: '#e8eef7' },
]);

const theme = EditorView.theme(
  {
    '&': {
      color: '#e8eef7',
      backgroundColor: '#0f1724',
      fontSize: '15px',
      border: '1px solid #2c3d5e',
      borderRadius: '8px',
    },
    '&.cm-focused': { outline: '3px solid #ffd166', outlineOffset: '1px' },
    '.cm-scroller': {
      fontFamily: 'ui-monospace, Menlo, Consolas, "DejaVu Sans Mono", monospace',
      lineHeight: '1.5',
      overflow: 'auto',
    },
    '.cm-gutterElement': { lineHeight: '1.5' },
    '.cm-content': {
      fontFamily: 'ui-monospace, Menlo, Consolas, "DejaVu Sans Mono", monospace',
      caretColor: '#ffd166',
    },
    '.cm-gutters': { backgroundColor: '#17233a', color: '#8fa3bf', border: 'none' },
    '.cm-activeLine': { backgroundColor: '#1e2d4a80' },
    '.cm-activeLineGutter': { backgroundColor: '#1e2d4a' },
    '.cm-cursor': { borderLeftColor: '#ffd166' },
    '&.cm-focused .cm-selectionBackground, .cm-selectionBackground': { backgroundColor: '#35507d' },
  },
  { dark: true },
);

/** Undo and redo: each edit's inverse, kept per editor. */
function history(): Extension {
  const undo: ChangeSet[] = [];
  const redo: ChangeSet[] = [];
  const listener = EditorView.updateListener.of((u) => {
    for (const tr of u.transactions) {
      if (!tr.docChanged) continue;
      const kind = tr.annotation(Transaction.userEvent);
      const inverse = tr.changes.invert(tr.startState.doc);
      if (kind === 'undo') redo.push(inverse);
      else if (kind === 'redo') undo.push(inverse);
      else {
        undo.push(inverse);
        redo.length = 0;
        if (undo.length > 500) undo.shift();
      }
    }
  });
  const apply = (stack: ChangeSet[], event: 'undo' | 'redo') => (view: EditorView) => {
    const changes = stack.pop();
    if (!changes) return false;
    view.dispatch({ changes, userEvent: event, scrollIntoView: true });
    return true;
  };
  return [
    listener,
    keymap.of([
      { key: 'Mod-z', run: apply(undo, 'undo'), preventDefault: true },
      { key: 'Mod-y', run: apply(redo, 'redo'), preventDefault: true },
      { key: 'Mod-Shift-z', run: apply(redo, 'redo'), preventDefault: true },
    ]),
  ];
}

const indentKeys = keymap.of([
  {
    key: 'Tab',
    run: (view) => {
      view.dispatch(view.state.replaceSelection('  '));
      return true;
    },
  },
]);

export type CodeEditor = Readonly<{
  view: EditorView;
  text(): string;
  setText(text: string): void;
}>;

/** An editor in `parent` holding `doc`; `onChange` hears every edit. */
export function createEditor(
  parent: HTMLElement,
  doc: string,
  label: string,
  onChange: (text: string) => void,
): CodeEditor {
  const view = new EditorView({
    parent,
    state: EditorState.create({
      doc,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        highlightActiveLine(),
        drawSelection(),
        indentOnInput(),
        bracketMatching(),
        history(),
        indentKeys,
        javascript({ typescript: true }),
        syntaxHighlighting(style),
        theme,
        EditorView.contentAttributes.of({ 'aria-label': label }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged) onChange(u.state.doc.toString());
        }),
      ],
    }),
  });
  return {
    view,
    text: () => view.state.doc.toString(),
    setText(text) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
  };
}
