/**
 * The language switch of the "Your code" panel: JavaScript | C# for the tab shown, remembered per
 * exercise (language.ts). Choosing the other language shows that language's saved code for the
 * tab, or its starter (C#: the worksheet's Unity script), and keeps the code of the first, so
 * switching back loses nothing; the editor's highlighting follows (C#'s mode is fetched the
 * first time). A link's or a loaded file's language is taken without swapping the text.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import { el } from '../dom';
import type { KeyValueStore } from '../storage';
import type { CodeEditor } from './editor';
import {
  type Language,
  LANGUAGE_NAMES,
  fileFor,
  readLanguage,
  saveLanguage,
  starterFor,
} from './language';
import { loadCode } from './store';
import './tabLanguage.css';

export type TabLanguages = Readonly<{
  /** The switch, for the tab shown. */
  element: HTMLElement;
  /** What could not be read of the saved languages (each fell back to JavaScript). */
  notices: readonly string[];
  of(exercise: Exercise): Language;
  /** Every tab's language. */
  all(): Partial<Record<Exercise, Language>>;
  /**
   * Sets a tab's language, its text left as it is (code from a link or a file, or `set`);
   * `remember` false: not saved (a link's tab, until Run).
   */
  set(exercise: Exercise, language: Language, remember?: boolean): void;
  /** The tab's editor exists: highlight it in the tab's language. */
  attach(exercise: Exercise): void;
  /** Saves the tab's language (a link's tab, when it is run). */
  remember(exercise: Exercise): void;
  /** The student's choice: the tab's text becomes its code in `language` (saved, or the starter). */
  switchTo(exercise: Exercise, language: Language): void;
  /**
   * Puts `text` in the tab as code in `language` (a loaded file, `set`): in the tab's language an
   * edit like any other (Ctrl+Z undoes it); in the other, the tab changes language and the text
   * is saved as that language's code (the first language's code stays saved).
   */
  put(exercise: Exercise, language: Language, text: string): void;
  /** Shows `exercise`'s language in the switch (and tells `onShow`'s listeners). */
  show(exercise: Exercise): void;
  /** Calls `fn` with the language of the tab shown, now and whenever it changes. */
  onShow(fn: (language: Language) => void): void;
}>;

export type TabLanguageHost = Readonly<{
  storage: KeyValueStore;
  exercises: readonly Exercise[];
  editor(exercise: Exercise): CodeEditor | undefined;
  say(text: string): void;
  /** Saves the tab's text as its code in its current language. */
  save(exercise: Exercise, text: string): void;
  /** The tab now shows the student's own code in another language (a link's code is gone). */
  switched(exercise: Exercise): void;
}>;

export function tabLanguages(host: TabLanguageHost): TabLanguages {
  const chosen = new Map<Exercise, Language>();
  const notices: string[] = [];
  for (const ex of host.exercises) {
    const saved = readLanguage(host.storage, ex);
    chosen.set(ex, saved.language);
    if (saved.notice) notices.push(`${EXERCISE_INFO[ex].title}: ${saved.notice}`);
  }
  let shown: Exercise = host.exercises[0]!;
  const listeners: ((language: Language) => void)[] = [];
  const of = (ex: Exercise): Language => chosen.get(ex) ?? 'javascript';

  const buttons = (['javascript', 'csharp'] as const).map((language) => {
    const b = el('button', {
      className: 'button code-lang-choice',
      text: language === 'csharp' ? 'C# (Unity)' : LANGUAGE_NAMES[language],
      attrs: { type: 'button', 'data-language': language },
    });
    b.addEventListener('click', () => api.switchTo(shown, language));
    return { language, b };
  });
  const file = el('span', { className: 'code-lang-file' });
  const element = el('div', { className: 'code-lang', attrs: { role: 'group' } }, [
    el('span', { className: 'code-lang-label', text: 'Language:' }),
    ...buttons.map((x) => x.b),
    file,
  ]);

  const highlight = (ex: Exercise) => {
    host
      .editor(ex)
      ?.setLanguage(of(ex))
      .catch(() =>
        host.say('The C# highlighting could not be loaded (offline?); the code still runs.'),
      );
  };

  const api: TabLanguages = {
    element,
    notices,
    of,
    all: () => Object.fromEntries(chosen) as Partial<Record<Exercise, Language>>,
    set(ex, language, remember = true) {
      const was = of(ex);
      chosen.set(ex, language);
      if (remember) saveLanguage(host.storage, ex, language);
      if (was !== language || language !== 'javascript') highlight(ex);
      if (ex === shown) api.show(ex);
    },
    attach: (ex) => {
      if (of(ex) !== 'javascript') highlight(ex);
    },
    remember: (ex) => saveLanguage(host.storage, ex, of(ex)),
    switchTo(ex, language) {
      if (of(ex) === language) return;
      const editor = host.editor(ex);
      const was = of(ex);
      api.set(ex, language);
      const saved = loadCode(host.storage, ex, language).source;
      editor?.swapDocument(saved ?? starterFor(ex, language), was, language);
      host.switched(ex);
      const other = LANGUAGE_NAMES[language === 'csharp' ? 'javascript' : 'csharp'];
      host.say(
        `${EXERCISE_INFO[ex].title} is now in ${LANGUAGE_NAMES[language]}${language === 'csharp' ? ` (${fileFor(ex, language)}, as in Unity)` : ''}${saved === null ? ': the starter' : ': your saved code'}. Your ${other} code for it is kept: switch back to see it.`,
      );
    },
    put(ex, language, text) {
      if (of(ex) === language) {
        host.editor(ex)?.setText(text);
        return;
      }
      const was = of(ex);
      api.set(ex, language);
      host.editor(ex)?.swapDocument(text, was, language);
      host.save(ex, text);
      host.switched(ex);
    },
    show(ex) {
      shown = ex;
      const language = of(ex);
      element.setAttribute('aria-label', `Language of ${EXERCISE_INFO[ex].title}`);
      for (const { language: l, b } of buttons)
        b.setAttribute('aria-pressed', String(l === language));
      file.textContent = language === 'csharp' ? fileFor(ex, language) : '';
      for (const fn of listeners) fn(language);
    },
    onShow(fn) {
      listeners.push(fn);
      fn(of(shown));
    },
  };
  return api;
}
