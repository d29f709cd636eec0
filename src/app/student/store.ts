/**
 * The student's code, saved per exercise in the page's safe storage as
 * `ricochet:code:<exercise>` = JSON { version: 1, source }. Nothing saved is ever lost: an entry
 * that cannot be read is kept as it is under `…:unreadable` before anything else is written,
 * and the panel says so and offers it back. Share links carry code in the address hash
 * (lz-string), never saved until the student presses Run.
 */
import { compressToEncodedURIComponent, decompressFromEncodedURIComponent } from 'lz-string';
import { type Exercise, isExercise } from '../../student/exercises';
import { MAX_SOURCE } from '../../student/program';
import type { KeyValueStore } from '../storage';

const VERSION = 1;

export function codeKey(exercise: Exercise): string {
  return `ricochet:code:${exercise}`;
}

export type Loaded = Readonly<{ source: string | null; notice?: string; unreadable?: string }>;

/** The saved code for `exercise`, null when nothing is saved. */
export function loadCode(storage: KeyValueStore, exercise: Exercise): Loaded {
  let raw: string | null;
  try {
    raw = storage.getItem(codeKey(exercise));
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
  const aside = `${codeKey(exercise)}:unreadable`;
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
 * Saves `source` for `exercise`; false when it could not be kept past this page (the browser
 * refused: a full quota, private mode), so the panel can say so at once.
 */
export function saveCode(storage: KeyValueStore, exercise: Exercise, source: string): boolean {
  try {
    storage.setItem(codeKey(exercise), JSON.stringify({ version: VERSION, source }));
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
export const mineKey = (exercise: Exercise): string => `${codeKey(exercise)}:mine`;

/** Keeps the student's own code aside (a link's code is about to be shown in its tab). */
export function keepMine(storage: KeyValueStore, exercise: Exercise, source: string): void {
  try {
    storage.setItem(mineKey(exercise), JSON.stringify({ version: VERSION, source }));
  } catch {
    // the code is still in the main entry until Run
  }
}

/** The student's own code kept aside for `exercise`, or null. */
export function loadMine(storage: KeyValueStore, exercise: Exercise): string | null {
  try {
    return savedSource(storage.getItem(mineKey(exercise)));
  } catch {
    return null;
  }
}

/** The hash fragment that shares these sources: `#code=…`. */
export function shareHash(sources: Partial<Record<Exercise, string>>): string {
  return `#code=${compressToEncodedURIComponent(JSON.stringify({ v: VERSION, sources }))}`;
}

export type Shared =
  | { kind: 'none' }
  | { kind: 'ok'; sources: Partial<Record<Exercise, string>> }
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
    const parsed = JSON.parse(text) as { v?: unknown; sources?: unknown };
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
    if (Object.keys(sources).length > 0) return { kind: 'ok', sources };
    if (tooBig.length > 0) {
      return {
        kind: 'bad',
        message: `The code in this link is ${tooBig.join(' and ')} long; the limit is ${Math.round(MAX_SOURCE / 1000)} KB per exercise, so it was not loaded.`,
      };
    }
    return bad;
  } catch {
    return bad;
  }
}
