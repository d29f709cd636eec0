/**
 * The lines a starter leaves for the student, marked: every `// TODO …` comment (the C# starters'
 * "TODO Question 4: …", the JavaScript starters' own) is tinted, so the lines to complete stand
 * out on a projector. CodeMirror's MatchDecorator keeps the marks in step with the visible text.
 */
import {
  Decoration,
  type DecorationSet,
  type EditorView,
  MatchDecorator,
  ViewPlugin,
  type ViewUpdate,
} from '@codemirror/view';

const todo = new MatchDecorator({
  regexp: /\/\/\s*TODO\b.*/g,
  decoration: Decoration.mark({ class: 'cm-todo' }),
});

export const todoMark = ViewPlugin.fromClass(
  class {
    decorations: DecorationSet;
    constructor(view: EditorView) {
      this.decorations = todo.createDeco(view);
    }
    update(u: ViewUpdate) {
      this.decorations = todo.updateDeco(u, this.decorations);
    }
  },
  { decorations: (v) => v.decorations },
);
