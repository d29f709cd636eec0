/**
 * Keeping the student's code safe in the panel: a link's code never replaces their own without
 * their say (their code is kept aside and a "Restore my code" button brings it back, before or
 * after Run); another browser tab's save of the same exercise is shown here at once (the
 * `storage` event), the text this tab had one Ctrl+Z away; and a save the browser refuses is said
 * at once, with what to do.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import { el } from '../dom';
import type { SafeStorage } from '../storage';
import type { CodeEditor } from './editor';
import { type Language, LANGUAGE_NAMES } from './language';
import { codeKey, keepMine, loadCode, loadMine, saveCode, savedSource } from './store';
import type { TabLanguages } from './tabLanguage';

export type KeepingContext = Readonly<{
  storage: SafeStorage;
  exercises: readonly Exercise[];
  editor(ex: Exercise): CodeEditor;
  /** Each tab's language: code is saved, kept aside and followed per language. */
  langs: TabLanguages;
  /** The tabs showing code from a link that has not run yet. */
  fromLink: Set<Exercise>;
  select(ex: Exercise): void;
  say(text: string): void;
  /** Adds a warning to the panel's notice area (what is there stays). */
  alert(text: string): void;
}>;

/** A tab's own code before a link filled it: its language and text. */
export type OwnCode = Readonly<{ language: Language; source: string }>;

/**
 * A link fills `ex` with `source` in `language` (not saved until Run). Returns the student's own
 * code when the link would change it (another text, or another language), null when there is
 * nothing of theirs to keep. `savedInOwn` is their saved text in their own language. Their saved
 * code in the link's language, which Run overwrites, is kept aside first.
 */
export function linkedTab(
  ctx: KeepingContext,
  ex: Exercise,
  source: string,
  language: Language,
  savedInOwn: string | null,
): OwnCode | null {
  const ownLanguage = ctx.langs.of(ex);
  ctx.fromLink.add(ex);
  ctx.langs.set(ex, language, false);
  const atRisk = ownLanguage === language ? savedInOwn : loadCode(ctx.storage, ex, language).source;
  if (atRisk !== null && atRisk !== source) keepMine(ctx.storage, ex, atRisk, language);
  if (savedInOwn === null || (ownLanguage === language && savedInOwn === source)) return null;
  return { language: ownLanguage, source: savedInOwn };
}

/**
 * A "Restore my code" button for every tab a link changed: it puts back the tab's own language
 * and code, and the code the link's Run overwrote in the link's language.
 */
export function restoreButtons(
  ctx: KeepingContext,
  own: ReadonlyMap<Exercise, OwnCode>,
): HTMLElement[] {
  const out: HTMLElement[] = [];
  for (const [ex, mine] of own) {
    const b = el('button', {
      className: 'button',
      text: `Restore my code (${EXERCISE_INFO[ex].title})`,
      attrs: { type: 'button' },
    });
    b.addEventListener('click', () => {
      const linkLanguage = ctx.langs.of(ex);
      const keptInLink = loadMine(ctx.storage, ex, linkLanguage);
      const wasLinked = ctx.fromLink.delete(ex);
      if (!wasLinked && keptInLink !== null) saveCode(ctx.storage, ex, keptInLink, linkLanguage);
      ctx.langs.set(ex, mine.language);
      const kept =
        mine.language === linkLanguage
          ? (keptInLink ?? mine.source)
          : (loadCode(ctx.storage, ex, mine.language).source ?? mine.source);
      ctx.select(ex);
      ctx.editor(ex).setText(kept);
      saveCode(ctx.storage, ex, kept, mine.language);
      b.remove();
      ctx.say(
        `Your own ${EXERCISE_INFO[ex].fn}${mine.language === linkLanguage ? '' : ` in ${LANGUAGE_NAMES[mine.language]}`} is back (Ctrl+Z shows the link's code again). Press Run to check it.`,
      );
    });
    out.push(b);
  }
  return out;
}

/** "Show saved text": puts an unreadable saved entry's raw text in its tab, to be mended. */
export function showSavedText(ctx: KeepingContext, ex: Exercise, raw: string): HTMLElement {
  const show = el('button', {
    className: 'button',
    text: `Show saved text (${EXERCISE_INFO[ex].title})`,
    attrs: { type: 'button' },
  });
  show.addEventListener('click', () => {
    ctx.select(ex);
    ctx.editor(ex).setText(raw);
  });
  return show;
}

/** Saves a tab's text; the first refusal is said at once. */
export function saver(ctx: KeepingContext): (ex: Exercise, text: string) => void {
  let warned = false;
  return (ex, text) => {
    if (ctx.fromLink.has(ex)) return;
    if (saveCode(ctx.storage, ex, text, ctx.langs.of(ex)) || warned) return;
    warned = true;
    ctx.alert(
      `Your code is not being saved: ${ctx.storage.problem ?? 'the browser refused to store it'} It stays in this page until you close it: use Download ${ctx.langs.of(ex) === 'csharp' ? '.cs' : '.ts'} to keep a copy.`,
    );
  };
}

/**
 * Follows saves made in another tab of the same browser. Returns the listener's remover.
 * A tab showing a link's code is left as it is (the student's own code is what changed).
 */
export function followOtherTabs(ctx: KeepingContext): () => void {
  const on = (e: StorageEvent) => {
    const ex = ctx.exercises.find((x) => e.key === codeKey(x, ctx.langs.of(x)));
    if (!ex || ctx.fromLink.has(ex)) return;
    const source = savedSource(e.newValue);
    if (source === null || source === ctx.editor(ex).text()) return;
    ctx.editor(ex).setText(source);
    ctx.say(
      `${EXERCISE_INFO[ex].title} was changed in another tab: that version is shown here now (Ctrl+Z brings back what this tab had).`,
    );
  };
  globalThis.addEventListener?.('storage', on);
  return () => globalThis.removeEventListener?.('storage', on);
}
