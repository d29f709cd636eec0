/**
 * Which language each exercise's tab is written in, remembered per exercise as
 * `ricochet:lang:<exercise>` = 'javascript' | 'csharp' (anything else reads as JavaScript, the
 * default, and is left as it is). The starter for a tab follows its language.
 */
import { type Exercise, EXERCISES } from '../../student/exercises';
import { CSHARP_STARTERS } from '../../student/csharp/starters';
import { STARTERS } from '../../student/starters';
import type { KeyValueStore } from '../storage';
import { loadCode } from './store';

export type Language = 'javascript' | 'csharp';

export const languageKey = (exercise: Exercise): string => `ricochet:lang:${exercise}`;

export function loadLanguage(storage: KeyValueStore, exercise: Exercise): Language {
  try {
    return storage.getItem(languageKey(exercise)) === 'csharp' ? 'csharp' : 'javascript';
  } catch {
    return 'javascript';
  }
}

export function saveLanguage(storage: KeyValueStore, exercise: Exercise, language: Language): void {
  try {
    storage.setItem(languageKey(exercise), language);
  } catch {
    // SafeStorage never throws; the choice stays for this visit.
  }
}

export const starterFor = (exercise: Exercise, language: Language): string =>
  language === 'csharp' ? CSHARP_STARTERS[exercise] : STARTERS[exercise];

/** Every exercise's saved code and language (the starter where nothing is saved). */
export function savedTabs(
  storage: KeyValueStore,
): Record<Exercise, { source: string; language: Language }> {
  const out = {} as Record<Exercise, { source: string; language: Language }>;
  for (const e of EXERCISES) {
    const language = loadLanguage(storage, e);
    out[e] = { source: loadCode(storage, e).source ?? starterFor(e, language), language };
  }
  return out;
}
