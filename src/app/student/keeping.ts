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
import { codeKey, keepMine, loadMine, saveCode, savedSource } from './store';

export type KeepingContext = Readonly<{
  storage: SafeStorage;
  exercises: readonly Exercise[];
  editor(ex: Exercise): CodeEditor;
  /** The tabs showing code from a link that has not run yet. */
  fromLink: Set<Exercise>;
  select(ex: Exercise): void;
  say(text: string): void;
  /** Adds a warning to the panel's notice area (what is there stays). */
  alert(text: string): void;
}>;

/**
 * For every tab a link fills: keeps the student's own saved code aside (when it differs) and
 * returns a "Restore my code" button for it.
 */
export function restoreButtons(
  ctx: KeepingContext,
  own: ReadonlyMap<Exercise, string>,
): HTMLElement[] {
  const out: HTMLElement[] = [];
  for (const [ex, mine] of own) {
    keepMine(ctx.storage, ex, mine);
    const b = el('button', {
      className: 'button',
      text: `Restore my code (${EXERCISE_INFO[ex].title})`,
      attrs: { type: 'button' },
    });
    b.addEventListener('click', () => {
      const kept = loadMine(ctx.storage, ex) ?? mine;
      ctx.fromLink.delete(ex);
      ctx.select(ex);
      ctx.editor(ex).setText(kept);
      saveCode(ctx.storage, ex, kept);
      b.remove();
      ctx.say(
        `Your own ${EXERCISE_INFO[ex].fn} is back (Ctrl+Z shows the link's code again). Press Run to check it.`,
      );
    });
    out.push(b);
  }
  return out;
}

/** Saves a tab's text; the first refusal is said at once. */
export function saver(ctx: KeepingContext): (ex: Exercise, text: string) => void {
  let warned = false;
  return (ex, text) => {
    if (ctx.fromLink.has(ex)) return;
    if (saveCode(ctx.storage, ex, text) || warned) return;
    warned = true;
    ctx.alert(
      `Your code is not being saved: ${ctx.storage.problem ?? 'the browser refused to store it'} It stays in this page until you close it: use Download .ts to keep a copy.`,
    );
  };
}

/**
 * Follows saves made in another tab of the same browser. Returns the listener's remover.
 * A tab showing a link's code is left as it is (the student's own code is what changed).
 */
export function followOtherTabs(ctx: KeepingContext): () => void {
  const on = (e: StorageEvent) => {
    const ex = ctx.exercises.find((x) => e.key === codeKey(x));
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
