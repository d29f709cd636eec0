/**
 * The code editor: CodeMirror 6 (@codemirror/view, state and language) with JavaScript/TypeScript
 * highlighting (@codemirror/lang-javascript) or C# (@replit/codemirror-lang-csharp, fetched only
 * when a tab is switched to C#, so the page's first download does not grow), line numbers,
 * bracket matching and a dark theme in the site's colours, and @codemirror/commands for the
 * standard keymap and the history (Ctrl/Cmd+Z, Ctrl+Y, Ctrl/Cmd+Shift+Z, grouped edits, the
 * selection restored). Tab indents (`indentWithTab`); so that Tab does not trap keyboard users,
 * Escape then Tab moves focus out of the editor, as CodeMirror documents (its tab-focus mode).
 */
import { javascript } from '@codemirror/lang-javascript';
import {
  HighlightStyle,
  bracketMatching,
  indentOnInput,
  syntaxHighlighting,
} from '@codemirror/language';
import { defaultKeymap, history, historyKeymap, indentWithTab } from '@codemirror/commands';
import { Compartment, EditorState, type Extension } from '@codemirror/state';
import {
  EditorView,
  drawSelection,
  highlightActiveLine,
  highlightActiveLineGutter,
  keymap,
  lineNumbers,
} from '@codemirror/view';
import { tags as t } from '@lezer/highlight';
import { errorMark } from './errorMark';
import { todoMark } from './todoMark';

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
    '.cm-todo': { backgroundColor: '#4a3b0f', color: '#ffe08a', borderRadius: '3px' },
    '.cm-error-line': { backgroundColor: '#5c1f2a', boxShadow: 'inset 4px 0 #ff6b6b' },
    '.cm-error-mark': { textDecoration: 'underline wavy #ff6b6b', textUnderlineOffset: '3px' },
    '&.cm-focused .cm-selectionBackground, .cm-selectionBackground': { backgroundColor: '#35507d' },
  },
  { dark: true },
);

export type EditorLanguage = 'javascript' | 'csharp';

export type CodeEditor = Readonly<{
  view: EditorView;
  text(): string;
  setText(text: string): void;
  /**
   * Shows another document, `to` (the tab's code in another language), keeping the one shown as
   * `from`: each has its own undo history, so Ctrl+Z never brings one language's text into the
   * other. Coming back to a kept document whose text is still `text` brings back its history;
   * otherwise the history starts fresh. Not an edit: nothing is saved.
   */
  swapDocument(text: string, from: string, to: string): void;
  /** Highlights the text as `language` (C#'s mode is fetched the first time it is asked for). */
  setLanguage(language: EditorLanguage): Promise<void>;
}>;

let csharpMode: Promise<Extension> | null = null;
/** The C# mode, fetched once; a failed fetch is tried again next time. */
function loadCSharp(): Promise<Extension> {
  csharpMode ??= import('@replit/codemirror-lang-csharp').then(
    (m) => m.csharp(),
    (e: unknown) => {
      csharpMode = null;
      throw e;
    },
  );
  return csharpMode;
}

/**
 * An editor in `parent` holding `doc`; `onChange` hears every edit. `describedBy`: the id of
 * the text that tells keyboard users how to leave it (Escape, then Tab).
 */
export function createEditor(
  parent: HTMLElement,
  doc: string,
  label: string,
  onChange: (text: string) => void,
  describedBy?: string,
): CodeEditor {
  const language = new Compartment();
  let wanted: EditorLanguage = 'javascript';
  let mode: Extension = javascript({ typescript: true });
  const stateOf = (text: string) =>
    EditorState.create({
      doc: text,
      extensions: [
        lineNumbers(),
        highlightActiveLineGutter(),
        highlightActiveLine(),
        drawSelection(),
        indentOnInput(),
        bracketMatching(),
        history(),
        keymap.of([...defaultKeymap, ...historyKeymap, indentWithTab]),
        language.of(mode),
        syntaxHighlighting(style),
        errorMark,
        // A Unity script's lines are long for a phone: wrapped, never cut off at the edge.
        EditorView.lineWrapping,
        todoMark,
        theme,
        EditorView.contentAttributes.of({
          'aria-label': label,
          // Already in the Tab order (contenteditable); said outright so a checker that counts
          // only tabindex sees the scrolling editor has something focusable inside (axe-core).
          tabindex: '0',
          ...(describedBy ? { 'aria-describedby': describedBy } : {}),
        }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged) onChange(u.state.doc.toString());
        }),
      ],
    });
  const view = new EditorView({ parent, state: stateOf(doc) });
  const kept = new Map<string, EditorState>();
  return {
    view,
    text: () => view.state.doc.toString(),
    setText(text) {
      view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
    },
    swapDocument(text, from, to) {
      kept.set(from, view.state);
      const back = kept.get(to);
      view.setState(back && back.doc.toString() === text ? back : stateOf(text));
    },
    async setLanguage(lang) {
      wanted = lang;
      const next = lang === 'csharp' ? await loadCSharp() : javascript({ typescript: true });
      // A later choice made while C# was loading wins.
      if (wanted !== lang) return;
      mode = next;
      view.dispatch({ effects: language.reconfigure(next) });
    },
  };
}
