/**
 * A page's saved settings, the one way every page reads and writes them.
 *
 *   const settings = openSettings(pageStorage(), 'pong', {
 *     version: 1,
 *     defaults: { muted: false, volume: 0.8 },
 *     fields: { muted: isBoolean, volume: (raw) => numberIn(raw, 0, 1) },
 *   });
 *   if (settings.notice) showNotice(settings.notice, { kind: 'warning' });
 *   settings.update({ volume: 0.5 });   // saved (unknown fields kept)
 *
 * Stored as `ricochet:<scene>:settings` = JSON `{ "version": n, "value": { … } }`.
 * - Each field is validated on its own: a bad field falls back to its default and the notice names
 *   it; the other fields are kept.
 * - Opening never writes. Only `update` writes, and it keeps every field it does not know (saved by
 *   another page version) and re-reads the entry first, so another tab's save is not lost.
 * - An entry saved by a NEWER version is never overwritten: it is not used (its fields may mean
 *   something else), changes last for this page only, and the notice says so.
 * - A corrupt entry (not JSON, not an object) is replaced by the first `update`, and the notice says
 *   so before that happens.
 * - URL parameters must never be passed to `update`: a page applies them over `value` for the
 *   visit only (see src/app/pages/pong.ts).
 * Nothing here throws, even when the storage itself throws.
 */
import type { SafeStorage } from './storage';
import { settingsKey } from './storage';

export type SettingsSchema<T> = Readonly<{
  version: number;
  defaults: T;
  /** Per field: the valid value from the saved raw value, or undefined to use the default. */
  fields: { readonly [K in keyof T]: (raw: unknown) => T[K] | undefined };
}>;

export type Settings<T> = {
  /** The settings in force (defaults, then what was saved, then updates). */
  readonly value: T;
  /** What went wrong reading or saving, for a notice (the latest problem; undefined when fine). */
  readonly notice?: string;
  /** Applies `patch` and saves it (unless the saved entry belongs to a newer version). */
  update(patch: Partial<T>): void;
};

type Entry =
  | { kind: 'missing' }
  | { kind: 'unreadable'; why: string }
  | { kind: 'newer'; version: number }
  | { kind: 'ok'; version: number; value: Record<string, unknown> };

const MAX_SHOWN = 40;

function shortJson(v: unknown): string {
  let s: string;
  try {
    s = JSON.stringify(v) ?? String(v);
  } catch {
    s = String(v);
  }
  return s.length > MAX_SHOWN ? `${s.slice(0, MAX_SHOWN)}…` : s;
}

function readEntry(storage: SafeStorage, key: string, version: number): Entry {
  let text: string | null;
  try {
    text = storage.getItem(key);
  } catch {
    return { kind: 'unreadable', why: 'could not be read (the browser refused)' };
  }
  if (text === null) return { kind: 'missing' };
  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch {
    return { kind: 'unreadable', why: 'could not be read (not valid JSON)' };
  }
  if (typeof parsed !== 'object' || parsed === null || Array.isArray(parsed)) {
    return { kind: 'unreadable', why: 'were not in the expected format' };
  }
  const saved = parsed as { version?: unknown; value?: unknown };
  if (typeof saved.version !== 'number' || !Number.isInteger(saved.version)) {
    return { kind: 'unreadable', why: 'had no valid version' };
  }
  if (saved.version > version) return { kind: 'newer', version: saved.version };
  const value = saved.value;
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    return { kind: 'unreadable', why: 'were not in the expected format' };
  }
  return { kind: 'ok', version: saved.version, value: value as Record<string, unknown> };
}

function problemOf(storage: SafeStorage): string | null {
  try {
    return storage.problem;
  } catch {
    return null;
  }
}

/** Opens the settings of `scene` (see the file comment for every rule). */
export function openSettings<T>(
  storage: SafeStorage,
  scene: string,
  schema: SettingsSchema<T>,
): Settings<T> {
  const key = settingsKey(scene);
  const { version, defaults, fields } = schema;
  const names = Object.keys(fields) as (keyof T & string)[];
  let value: T = { ...defaults };
  let notice: string | undefined;
  let blocked = false; // a newer version's entry: never written

  const first = readEntry(storage, key, version);
  if (first.kind === 'unreadable') {
    notice = `Saved settings ${first.why}, so the defaults are used; changing a setting replaces them.`;
  } else if (first.kind === 'newer') {
    blocked = true;
    notice = `Saved settings come from a newer version of Ricochet (${first.version}); they are kept as they are, the defaults are used here, and changes last until you close this page.`;
  } else if (first.kind === 'ok') {
    const bad: string[] = [];
    const next = { ...defaults };
    for (const name of names) {
      if (!(name in first.value)) continue;
      const raw = first.value[name];
      let v: T[typeof name] | undefined;
      try {
        v = fields[name](raw);
      } catch {
        v = undefined;
      }
      if (v === undefined) bad.push(`${name} (${shortJson(raw)})`);
      else next[name] = v;
    }
    value = next;
    if (bad.length > 0) {
      notice = `Ignored saved setting${bad.length > 1 ? 's' : ''} ${bad.join(', ')}: not valid here, so ${bad.length > 1 ? 'their defaults are' : 'its default is'} used.`;
    }
  }
  if (notice === undefined) notice = problemOf(storage) ?? undefined;

  const save = (): void => {
    // Re-read: another tab (or a newer version) may have written since we opened.
    const now = readEntry(storage, key, version);
    if (now.kind === 'newer') {
      if (!blocked) {
        notice = `Saved settings were just written by a newer version of Ricochet (${now.version}); they are kept, and changes here last until you close this page.`;
      }
      blocked = true;
      return;
    }
    const kept: Record<string, unknown> = now.kind === 'ok' ? { ...now.value } : {};
    for (const name of names) kept[name] = value[name];
    try {
      storage.setItem(key, JSON.stringify({ version, value: kept }));
    } catch (err) {
      notice = `Settings could not be saved (${err instanceof Error ? err.message : String(err)}); they last until you close this page.`;
      return;
    }
    let memoryOnly: boolean;
    try {
      memoryOnly = storage.kind === 'memory';
    } catch {
      memoryOnly = true;
    }
    if (memoryOnly) notice = problemOf(storage) ?? 'Settings are kept for this page only.';
  };

  return {
    get value() {
      return value;
    },
    get notice() {
      return notice;
    },
    update(patch) {
      const next = { ...value };
      for (const name of names) {
        if (!(name in patch)) continue;
        const v = patch[name];
        // Only values the schema accepts are kept (a page bug must not save junk).
        let ok: T[typeof name] | undefined;
        try {
          ok = fields[name](v);
        } catch {
          ok = undefined;
        }
        if (ok !== undefined) next[name] = ok;
      }
      value = next;
      if (!blocked) save();
    },
  };
}

/** Field validators for schemas. */
export const field = {
  boolean: (raw: unknown): boolean | undefined => (typeof raw === 'boolean' ? raw : undefined),
  number:
    (min: number, max: number) =>
    (raw: unknown): number | undefined =>
      typeof raw === 'number' && raw >= min && raw <= max ? raw : undefined,
  oneOf:
    <const V extends string | number>(options: readonly V[]) =>
    (raw: unknown): V | undefined =>
      (options as readonly unknown[]).includes(raw) ? (raw as V) : undefined,
};
