/**
 * The "Your code" panel's tabs, one per exercise, each with its own editor: a tab opens on the
 * student's saved code (or the starter), or on the code of a shared link (shown, not run, not
 * saved until Run; the student's own code is kept and a button brings it back). What could not
 * be read of the saved code is said, and its text offered.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import { el } from '../dom';
import { type CodeEditor, createEditor } from './editor';
import {
  type KeepingContext,
  type OwnCode,
  linkedTab,
  restoreButtons,
  showSavedText,
} from './keeping';
import { starterFor } from './language';
import { loadCode, readShared } from './store';

export type TabParts = Readonly<{
  scene: string;
  /** The address's hash, where a shared link's code is. */
  hash: string;
  keeping: KeepingContext;
  save(ex: Exercise, text: string): void;
  editors: Map<Exercise, CodeEditor>;
  /** Where the editors go, and the id of the paragraph naming the editor's keys. */
  editorsHost: HTMLElement;
  keysId: string;
  tabs: HTMLElement;
  notice: HTMLElement;
  warn(text: string, actions?: HTMLElement[]): void;
}>;

export type Tab = Readonly<{ box: HTMLElement; button: HTMLButtonElement }>;

/** Opens every tab; returns each one's editor box and tab button. */
export function openTabs(p: TabParts, exercises: readonly Exercise[]): Map<Exercise, Tab> {
  const { keeping, notice } = p;
  const langs = keeping.langs;
  const shared = readShared(p.hash);
  const notes: string[] = [...langs.notices];
  /** Each linked tab's own code, when the link would change it. */
  const own = new Map<Exercise, OwnCode>();
  const out = new Map<Exercise, Tab>();
  for (const ex of exercises) {
    const saved = loadCode(keeping.storage, ex, langs.of(ex));
    let doc = saved.source ?? starterFor(ex, langs.of(ex));
    if (saved.notice) notes.push(`${EXERCISE_INFO[ex].title}: ${saved.notice}`);
    if (shared.kind === 'ok' && shared.sources[ex] !== undefined) {
      doc = shared.sources[ex];
      const language = shared.languages?.[ex] ?? 'javascript';
      const mine = linkedTab(keeping, ex, doc, language, saved.source);
      if (mine) own.set(ex, mine);
    }
    const id = `code-tab-${p.scene}-${ex}`;
    const box = el('div', { className: 'code-editor', attrs: { role: 'tabpanel', id } });
    p.editorsHost.append(box);
    const label = `Your code: ${EXERCISE_INFO[ex].fn}`;
    p.editors.set(
      ex,
      createEditor(box, doc, label, (text) => p.save(ex, text), p.keysId),
    );
    langs.attach(ex);
    if (saved.unreadable !== undefined) notice.append(showSavedText(keeping, ex, saved.unreadable));
    const button = el('button', {
      className: 'code-tab',
      text: EXERCISE_INFO[ex].title,
      attrs: { role: 'tab', 'aria-controls': id, type: 'button' },
    }) as HTMLButtonElement;
    button.addEventListener('click', () => keeping.select(ex));
    p.tabs.append(button);
    out.set(ex, { box, button });
  }
  if (notes.length > 0)
    notice.prepend(el('p', { className: 'code-warning', text: notes.join(' ') }));
  if (shared.kind === 'ok') {
    p.warn(
      own.size > 0
        ? 'This code came from a link. Read it first: it runs only when you press Run. Your own code is kept: Restore my code brings it back, before or after Run.'
        : 'This code came from a link. Read it first: it runs only when you press Run.',
      restoreButtons(keeping, own),
    );
  } else if (shared.kind === 'bad') p.warn(shared.message);
  return out;
}
