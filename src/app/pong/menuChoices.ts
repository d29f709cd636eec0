/**
 * The menu's choices: the computer's difficulty (buttons, pressed state shown) and the score to
 * play to (a select; a URL's odd target is added as an option). Choosing saves; opening the page
 * only shows what is in force and writes nothing.
 */
import { DIFFICULTIES, type Difficulty } from '../../sim/pong';
import { byId, el } from '../dom';
import type { PongSettings } from './pageConfig';
import { TARGETS } from './pageConfig';
import type { PongSession } from './session';

export function attachMenuChoices(
  session: PongSession,
  save: (patch: Partial<PongSettings>) => void,
): void {
  const mark = (level: Difficulty): void => {
    for (const b of document.querySelectorAll<HTMLButtonElement>('[data-difficulty]')) {
      b.setAttribute('aria-pressed', String(b.dataset.difficulty === level));
    }
  };
  for (const b of document.querySelectorAll<HTMLButtonElement>('[data-difficulty]')) {
    const level = b.dataset.difficulty as Difficulty;
    if (!DIFFICULTIES.includes(level)) continue;
    b.addEventListener('click', () => {
      session.setDifficulty(level);
      save({ difficulty: level });
      mark(level);
    });
  }
  mark(session.difficulty); // shown, not saved

  const targetEl = byId<HTMLSelectElement>('target');
  if (!TARGETS.includes(session.target)) {
    targetEl.append(
      el('option', { text: String(session.target), attrs: { value: String(session.target) } }),
    );
  }
  targetEl.value = String(session.target);
  targetEl.addEventListener('change', () => {
    const n = Number(targetEl.value);
    session.setTarget(n);
    if (TARGETS.includes(n)) save({ target: n });
  });
}
