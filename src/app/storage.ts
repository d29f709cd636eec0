/**
 * Safe storage and versioned settings.
 *
 * `createStorage()` wraps `localStorage`; when it is missing or throws (private mode, blocked
 * cookies, a full quota) it falls back to an in-memory map for the rest of the page's life and
 * records a human-readable `problem`. Nothing here ever throws at the caller.
 *
 * Settings are saved as JSON `{ "version": n, "value": … }`. `loadSettings` returns the saved value
 * only when it parses, has the expected version and passes `validate`; otherwise it returns the
 * defaults with a `notice` to show. Saved data that is valid is never overwritten by a load, and
 * data saved by a newer version is left untouched.
 */

export type KeyValueStore = {
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
};

export type SafeStorage = KeyValueStore & {
  /** 'local' while localStorage works; 'memory' once it failed (or was never there). */
  readonly kind: 'local' | 'memory';
  /** Why storage fell back to memory, for a notice; null while all is well. */
  readonly problem: string | null;
};

function describe(err: unknown): string {
  if (err instanceof Error) return err.name && err.name !== 'Error' ? err.name : err.message;
  return String(err);
}

/**
 * A storage that never throws. `open` returns the backing store (default: `window.localStorage`,
 * which may itself throw on access).
 */
export function createStorage(
  open: () => KeyValueStore | null | undefined = () => globalThis.localStorage,
): SafeStorage {
  // Values written (or removed: null) while writes fail; they shadow the backing store.
  const memory = new Map<string, string | null>();
  let backing: KeyValueStore | null = null;
  let canRead = false;
  let canWrite = false;
  let problem: string | null = null;

  const note = (what: string, err: unknown): void => {
    problem ??= `Saving is off: the browser refused ${what} (${describe(err)}). Settings last until you close this page.`;
  };

  try {
    backing = open() ?? null;
    if (backing === null) problem = 'Saving is off: this browser has no local storage.';
    canRead = canWrite = backing !== null;
  } catch (err) {
    note('access to local storage', err);
  }

  return {
    getItem(key) {
      if (memory.has(key)) return memory.get(key) ?? null;
      if (!backing || !canRead) return null;
      try {
        return backing.getItem(key);
      } catch (err) {
        canRead = false;
        note('to read local storage', err);
        return null;
      }
    },
    setItem(key, value) {
      if (backing && canWrite) {
        try {
          backing.setItem(key, value);
          memory.delete(key);
          return;
        } catch (err) {
          // A full quota or a blocked store: keep the value for this page; earlier saved
          // values stay readable.
          canWrite = false;
          note('to write local storage', err);
        }
      }
      memory.set(key, value);
    },
    removeItem(key) {
      if (backing && canWrite) {
        try {
          backing.removeItem(key);
          memory.delete(key);
          return;
        } catch (err) {
          canWrite = false;
          note('to write local storage', err);
        }
      }
      memory.set(key, null);
    },
    get kind() {
      return backing && canRead && canWrite ? 'local' : 'memory';
    },
    get problem() {
      return problem;
    },
  };
}

let shared: SafeStorage | null = null;
/** The page's one shared safe storage over `localStorage`. */
export function pageStorage(): SafeStorage {
  shared ??= createStorage();
  return shared;
}

/** Returns the valid settings, or undefined when `raw` is not acceptable. May also throw. */
export type Validate<T> = (raw: unknown) => T | undefined;

export type Loaded<T> = Readonly<{ value: T; notice?: string }>;

/** The storage key convention for a page's settings: `ricochet:<scene>:settings`. */
export function settingsKey(scene: string): string {
  return `ricochet:${scene}:settings`;
}

/**
 * Loads settings saved under `key` with `saveSettings`. Missing → defaults, no notice. Unreadable,
 * wrong version or invalid → defaults plus a notice; an older or corrupt entry is replaced by the
 * defaults (so the notice shows once), a newer version's entry is kept as it is.
 */
export function loadSettings<T>(
  key: string,
  version: number,
  validate: Validate<T>,
  defaults: T,
  storage: KeyValueStore = pageStorage(),
): Loaded<T> {
  let text: string | null;
  try {
    text = storage.getItem(key);
  } catch {
    text = null; // only a raw store can throw; the safe storage already reported its problem
  }
  if (text === null) {
    const problem = 'problem' in storage ? (storage as SafeStorage).problem : null;
    return problem ? { value: defaults, notice: problem } : { value: defaults };
  }

  const reset = (why: string): Loaded<T> => {
    try {
      storage.setItem(key, JSON.stringify({ version, value: defaults }));
    } catch {
      // Ignore: the defaults are in use either way.
    }
    return { value: defaults, notice: `Saved settings ${why}, so the defaults are used.` };
  };

  let parsed: unknown;
  try {
    parsed = JSON.parse(text);
  } catch {
    return reset('could not be read (not valid JSON)');
  }
  if (
    typeof parsed !== 'object' ||
    parsed === null ||
    !('version' in parsed) ||
    !('value' in parsed)
  ) {
    return reset('were not in the expected format');
  }
  const saved = parsed as { version: unknown; value: unknown };
  if (typeof saved.version !== 'number' || !Number.isInteger(saved.version)) {
    return reset('had no valid version');
  }
  if (saved.version > version) {
    // Written by a newer Ricochet (another tab, a later deployment): do not destroy it.
    return {
      value: defaults,
      notice: `Saved settings come from a newer version (${saved.version}); they are kept but not used here, so the defaults are used.`,
    };
  }
  if (saved.version < version) return reset(`were from an older version (${saved.version})`);
  let value: T | undefined;
  try {
    value = validate(saved.value);
  } catch {
    value = undefined;
  }
  if (value === undefined) return reset('had values out of range');
  return { value };
}

/** Saves `value` under `key` with its version. Returns a notice when it could not be kept. */
export function saveSettings<T>(
  key: string,
  version: number,
  value: T,
  storage: SafeStorage = pageStorage(),
): Readonly<{ saved: boolean; notice?: string }> {
  storage.setItem(key, JSON.stringify({ version, value }));
  if (storage.kind === 'memory') {
    return { saved: false, notice: storage.problem ?? 'Settings are kept for this page only.' };
  }
  return { saved: true };
}
