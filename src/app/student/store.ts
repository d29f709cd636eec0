/**
 * The student's code, saved per exercise in the page's safe storage as
 * `ricochet:code:<exercise>` = JSON { version: 1, source } (C# code, kept apart so switching a
 * tab's language loses neither: `ricochet:code:<exercise>:csharp`). Nothing saved is ever lost: an entry
 * that cannot be read is kept as it is under `…:unreadable` before anything else is written,
 * and the panel says so and offers it back. Share links carry code in the address hash
 * (lz-string), never saved until the student presses Run.
 */
import { compressToEncodedURIComponent, decompressFromEncodedURIComponent } from 'lz-string';
import { type Exercise, isExercise } from '../../student/exercises';
import { type Language, isLanguage } from '../../student/language';
import { MAX_SOURCE } from '../../student/program';
import type { KeyValueStore } from '../storage';

const VERSION = 1;

export function codeKey(exercise: Exercise, language: Language = 'javascript'): string {
  return `ricochet:code:${exercise}${language === 'javascript' ? '' : `:${language}`}`;
}

export type Loaded = Readonly<{ source: string | null; notice?: string; unreadable?: string }>;

/** The saved code for `exercise` (in `language`), null when nothing is saved. */
export function loadCode(
  storage: KeyValueStore,
  exercise: Exercise,
  language: Language = 'javascript',
): Loaded {
  let raw: string | null;
  try {
    raw = storage.getItem(codeKey(exercise, language));
  } catch {
    return { source: null, notice: 'Saved code could not be read (storage refused).' };
  }
  if (raw === null) return { source: null };
  try {
    const parsed = JSON.parse(raw) as { version?: unknown; source?: unknown };
    if (parsed && parsed.version === VERSION && typeof parsed.source === 'string') {
      return { source: parsed.source };
    }
  } catch {
    // handled below
  }
  const aside = `${codeKey(exercise, language)}:unreadable`;
  try {
    if (storage.getItem(aside) === null) storage.setItem(aside, raw);
  } catch {
    // the raw text is still returned below
  }
  return {
    source: null,
    unreadable: raw,
    notice: `Your saved code for this tab could not be read, so the starter is shown. The saved text is kept (under ${aside}): press “Show saved text” to get it back.`,
  };
}

/**
 * Saves `source` for `exercise` (in `language`); false when it could not be kept past this page
 * (the browser refused: a full quota, private mode), so the panel can say so at once.
 */
export function saveCode(
  storage: KeyValueStore,
  exercise: Exercise,
  source: string,
  language: Language = 'javascript',
): boolean {
  try {
    storage.setItem(codeKey(exercise, language), JSON.stringify({ version: VERSION, source }));
  } catch {
    return false; // SafeStorage never throws; a raw store might: the code stays in the editor.
  }
  return !('kind' in storage) || (storage as { kind: string }).kind === 'local';
}

/** The source in a saved entry's text (another tab's write, read from a `storage` event). */
export function savedSource(raw: string | null): string | null {
  if (raw === null) return null;
  try {
    const parsed = JSON.parse(raw) as { version?: unknown; source?: unknown };
    return parsed && parsed.version === VERSION && typeof parsed.source === 'string'
      ? parsed.source
      : null;
  } catch {
    return null;
  }
}

/** Where the student's own code is kept while a tab shows code from a link. */
export const mineKey = (exercise: Exercise, language: Language = 'javascript'): string =>
  `${codeKey(exercise, language)}:mine`;

/** Keeps the student's own code aside (a link's code is about to be shown in its tab). */
export function keepMine(
  storage: KeyValueStore,
  exercise: Exercise,
  source: string,
  language: Language = 'javascript',
): void {
  try {
    storage.setItem(mineKey(exercise, language), JSON.stringify({ version: VERSION, source }));
  } catch {
    // the code is still in the main entry until Run
  }
}

/** The student's own code kept aside for `exercise` (in `language`), or null. */
export function loadMine(
  storage: KeyValueStore,
  exercise: Exercise,
  language: Language = 'javascript',
): string | null {
  try {
    return savedSource(storage.getItem(mineKey(exercise, language)));
  } catch {
    return null;
  }
}

/**
 * The hash fragment that shares these sources: `#code=…`; `languages` names the tabs not in
 * JavaScript (a link without them is all JavaScript).
 */
export function shareHash(
  sources: Partial<Record<Exercise, string>>,
  languages: Partial<Record<Exercise, Language>> = {},
): string {
  const other = Object.fromEntries(Object.entries(languages).filter(([, l]) => l !== 'javascript'));
  const payload =
    Object.keys(other).length > 0
      ? { v: VERSION, sources, languages: other }
      : { v: VERSION, sources };
  return `#code=${compressToEncodedURIComponent(JSON.stringify(payload))}`;
}

export type Shared =
  | { kind: 'none' }
  | {
      kind: 'ok';
      sources: Partial<Record<Exercise, string>>;
      /** The tabs written in another language than JavaScript (absent: none). */
      languages?: Partial<Record<Exercise, Language>>;
    }
  | { kind: 'bad'; message: string };

/** Reads code from an address hash; a broken or cut-short link says so. */
export function readShared(hash: string): Shared {
  const m = /(?:^#|&)code=([^&]*)/.exec(hash);
  if (!m) return { kind: 'none' };
  const bad: Shared = {
    kind: 'bad',
    message:
      'The code in this link could not be read (it may have been cut short), so nothing from it is shown.',
  };
  let text: string | null;
  try {
    text = decompressFromEncodedURIComponent(m[1]!);
  } catch {
    return bad;
  }
  if (!text) return bad;
  try {
    const parsed = JSON.parse(text) as { v?: unknown; sources?: unknown; languages?: unknown };
    if (parsed.v !== VERSION || typeof parsed.sources !== 'object' || parsed.sources === null) {
      return bad;
    }
    const sources: Partial<Record<Exercise, string>> = {};
    const tooBig: string[] = [];
    for (const [k, s] of Object.entries(parsed.sources)) {
      if (!isExercise(k) || typeof s !== 'string') continue;
      if (s.length > MAX_SOURCE) tooBig.push(`${Math.round(s.length / 1000)} KB`);
      else sources[k] = s;
    }
    if (Object.keys(sources).length === 0) {
      if (tooBig.length === 0) return bad;
      return {
        kind: 'bad',
        message: `The code in this link is ${tooBig.join(' and ')} long; the limit is ${Math.round(MAX_SOURCE / 1000)} KB per exercise, so it was not loaded.`,
      };
    }
    const languages: Partial<Record<Exercise, Language>> = {};
    const named = typeof parsed.languages === 'object' && parsed.languages !== null;
    for (const [k, l] of Object.entries(named ? parsed.languages! : {})) {
      // An unknown language reads as JavaScript, the default.
      if (isExercise(k) && sources[k] !== undefined && isLanguage(l) && l !== 'javascript')
        languages[k] = l;
    }
    return Object.keys(languages).length > 0
      ? { kind: 'ok', sources, languages }
      : { kind: 'ok', sources };
  } catch {
    return bad;
  }
}
