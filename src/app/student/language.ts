/**
 * Which language each exercise's tab is written in, remembered per exercise as
 * `ricochet:lang:<exercise>` = 'javascript' | 'csharp' (anything else reads as JavaScript, the
 * default, and is left as it is). Each language keeps its own saved code (store.ts), so a tab
 * switched to C# and back finds the student's JavaScript where they left it. The starter, the
 * file name and the file types follow the language.
 */
import { EXERCISE_INFO, type Exercise } from '../../student/exercises';
import type { Language } from '../../student/language';
import { ADAPTERS } from '../../student/csharp/adapters';
import { CSHARP_STARTERS } from '../../student/csharp/starters';
import { STARTERS } from '../../student/starters';
import type { KeyValueStore } from '../storage';

export type { Language };

export const languageKey = (exercise: Exercise): string => `ricochet:lang:${exercise}`;

export const LANGUAGE_NAMES: Readonly<Record<Language, string>> = {
  javascript: 'JavaScript',
  csharp: 'C#',
};

export type LoadedLanguage = Readonly<{ language: Language; notice?: string }>;

/**
 * The tab's saved language; a value that is not a language (a hand-edited or corrupt entry)
 * reads as JavaScript, with a notice that says so (the entry is left as it is).
 */
export function readLanguage(storage: KeyValueStore, exercise: Exercise): LoadedLanguage {
  let raw: string | null;
  try {
    raw = storage.getItem(languageKey(exercise));
  } catch {
    return { language: 'javascript' };
  }
  if (raw === null || raw === 'javascript') return { language: 'javascript' };
  if (raw === 'csharp') return { language: 'csharp' };
  const shown = raw.length > 40 ? `${raw.slice(0, 40)}…` : raw;
  return {
    language: 'javascript',
    notice: `The saved language ${JSON.stringify(shown)} is not one this page knows, so this tab is in JavaScript (choose C# to switch; your code in each language is kept).`,
  };
}

export const loadLanguage = (storage: KeyValueStore, exercise: Exercise): Language =>
  readLanguage(storage, exercise).language;

export function saveLanguage(storage: KeyValueStore, exercise: Exercise, language: Language): void {
  try {
    storage.setItem(languageKey(exercise), language);
  } catch {
    // SafeStorage never throws; the choice stays for this visit.
  }
}

export const starterFor = (exercise: Exercise, language: Language): string =>
  language === 'csharp' ? CSHARP_STARTERS[exercise] : STARTERS[exercise];

/** The file a tab downloads as: the Unity script (`Wall2D.cs`) or the function (`wallVector.ts`). */
export const fileFor = (exercise: Exercise, language: Language): string =>
  language === 'csharp' ? ADAPTERS[exercise].file : `${EXERCISE_INFO[exercise].fn}.ts`;

/** The language a loaded file is in, by its name (`.cs` is C#), or null for "as the tab is". */
export function languageOfFile(name: string): Language | null {
  if (/\.cs$/i.test(name)) return 'csharp';
  if (/\.(ts|js|mjs|tsx|jsx)$/i.test(name)) return 'javascript';
  return null;
}
