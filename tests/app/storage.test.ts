import { describe, expect, it } from 'vitest';
import {
  createStorage,
  loadSettings,
  saveSettings,
  settingsKey,
  type KeyValueStore,
} from '../../src/app/storage';

/** A Map-backed Storage; `failReads`/`failWrites` make it throw like a blocked or full store. */
function fakeStore(initial: Record<string, string> = {}) {
  const data = new Map(Object.entries(initial));
  const store = {
    data,
    failReads: false,
    failWrites: false,
    getItem(k: string) {
      if (store.failReads) throw new DOMException('denied', 'SecurityError');
      return data.get(k) ?? null;
    },
    setItem(k: string, v: string) {
      if (store.failWrites) throw new DOMException('full', 'QuotaExceededError');
      data.set(k, v);
    },
    removeItem(k: string) {
      if (store.failWrites) throw new DOMException('full', 'QuotaExceededError');
      data.delete(k);
    },
  };
  return store;
}

type Settings = { volume: number; mode: 'ai' | '2p' };
const DEFAULTS: Settings = { volume: 0.5, mode: 'ai' };
const validate = (raw: unknown): Settings | undefined => {
  const r = raw as Partial<Settings> | null;
  if (!r || typeof r !== 'object') return undefined;
  if (typeof r.volume !== 'number' || !(r.volume >= 0 && r.volume <= 1)) return undefined;
  if (r.mode !== 'ai' && r.mode !== '2p') return undefined;
  return { volume: r.volume, mode: r.mode };
};
const KEY = settingsKey('pong');

describe('createStorage', () => {
  it('uses localStorage while it works', () => {
    const backing = fakeStore();
    const s = createStorage(() => backing);
    s.setItem('a', '1');
    expect(backing.data.get('a')).toBe('1');
    expect(s.getItem('a')).toBe('1');
    s.removeItem('a');
    expect(s.getItem('a')).toBeNull();
    expect(s.kind).toBe('local');
    expect(s.problem).toBeNull();
  });

  it('falls back to memory when opening localStorage throws', () => {
    const s = createStorage(() => {
      throw new DOMException('The operation is insecure.', 'SecurityError');
    });
    expect(s.kind).toBe('memory');
    expect(s.problem).toMatch(/SecurityError/);
    s.setItem('k', 'v');
    expect(s.getItem('k')).toBe('v');
    s.removeItem('k');
    expect(s.getItem('k')).toBeNull();
  });

  it('falls back to memory when there is no localStorage', () => {
    const s = createStorage(() => undefined);
    expect(s.kind).toBe('memory');
    expect(s.problem).toMatch(/no local storage/);
  });

  it('keeps writes in memory on a full quota, and earlier saved values stay readable', () => {
    const backing = fakeStore({ old: 'kept' });
    const s = createStorage(() => backing);
    backing.failWrites = true;
    expect(() => s.setItem('new', 'x')).not.toThrow();
    expect(s.getItem('new')).toBe('x');
    expect(s.getItem('old')).toBe('kept');
    expect(s.kind).toBe('memory');
    expect(s.problem).toMatch(/QuotaExceededError/);
    s.removeItem('old');
    expect(s.getItem('old')).toBeNull();
    expect(backing.data.get('old')).toBe('kept'); // nothing destroyed on disk
  });

  it('returns null, not a throw, when reads fail', () => {
    const backing = fakeStore({ a: '1' });
    const s = createStorage(() => backing);
    backing.failReads = true;
    expect(s.getItem('a')).toBeNull();
    expect(s.problem).toMatch(/read/);
  });
});

describe('loadSettings / saveSettings', () => {
  it('gives the defaults without a notice when nothing is saved', () => {
    const s = createStorage(() => fakeStore());
    expect(loadSettings(KEY, 1, validate, DEFAULTS, s)).toEqual({ value: DEFAULTS });
  });

  it('round-trips valid settings', () => {
    const s = createStorage(() => fakeStore());
    expect(saveSettings(KEY, 1, { volume: 0.2, mode: '2p' }, s)).toEqual({ saved: true });
    expect(loadSettings(KEY, 1, validate, DEFAULTS, s)).toEqual({
      value: { volume: 0.2, mode: '2p' },
    });
  });

  const corrupt: [string, string][] = [
    ['not JSON', '{"version":1,"value":'],
    ['a bare number', '42'],
    ['null', 'null'],
    ['no version', '{"value":{"volume":0.2,"mode":"ai"}}'],
    ['an older version', '{"version":0,"value":{"volume":0.2,"mode":"ai"}}'],
    ['a fractional version', '{"version":1.5,"value":{"volume":0.2,"mode":"ai"}}'],
    ['an out-of-range value', '{"version":1,"value":{"volume":7,"mode":"ai"}}'],
    ['a wrong enum', '{"version":1,"value":{"volume":0.2,"mode":"cheat"}}'],
    ['NaN smuggled as a string', '{"version":1,"value":{"volume":"NaN","mode":"ai"}}'],
  ];
  for (const [name, text] of corrupt) {
    it(`replaces ${name} by the defaults with a notice, touching no other key`, () => {
      const backing = fakeStore({ [KEY]: text, 'ricochet:other': 'keep me' });
      const s = createStorage(() => backing);
      const got = loadSettings(KEY, 1, validate, DEFAULTS, s);
      expect(got.value).toEqual(DEFAULTS);
      expect(got.notice).toMatch(/defaults/);
      expect(backing.data.get('ricochet:other')).toBe('keep me');
      // The bad entry was replaced, so the next load is clean.
      expect(loadSettings(KEY, 1, validate, DEFAULTS, s)).toEqual({ value: DEFAULTS });
    });
  }

  it('survives a validator that throws: the defaults, a notice saying why, the entry replaced', () => {
    const backing = fakeStore({ [KEY]: '{"version":1,"value":{}}', 'ricochet:other': 'keep me' });
    const s = createStorage(() => backing);
    const got = loadSettings(
      KEY,
      1,
      () => {
        throw new TypeError('boom');
      },
      DEFAULTS,
      s,
    );
    expect(got).toEqual({
      value: DEFAULTS,
      notice: 'Saved settings had values out of range, so the defaults are used.',
    });
    // The entry that made it throw is gone, so the notice shows once; nothing else was touched.
    expect(JSON.parse(backing.data.get(KEY)!)).toEqual({ version: 1, value: DEFAULTS });
    expect(backing.data.get('ricochet:other')).toBe('keep me');
    expect(loadSettings(KEY, 1, validate, DEFAULTS, s)).toEqual({ value: DEFAULTS });
  });

  it('never overwrites settings saved by a newer version', () => {
    const newer = '{"version":3,"value":{"volume":0.9,"mode":"2p","extra":true}}';
    const backing = fakeStore({ [KEY]: newer });
    const got = loadSettings(
      KEY,
      2,
      validate,
      DEFAULTS,
      createStorage(() => backing),
    );
    expect(got.value).toEqual(DEFAULTS);
    expect(got.notice).toMatch(/newer version/);
    expect(backing.data.get(KEY)).toBe(newer);
  });

  it('does not destroy valid saved data when reads fail, and says saving is off', () => {
    const valid = '{"version":1,"value":{"volume":0.3,"mode":"ai"}}';
    const backing = fakeStore({ [KEY]: valid });
    backing.failReads = true;
    const s = createStorage(() => backing);
    const got = loadSettings(KEY, 1, validate, DEFAULTS, s);
    expect(got.value).toEqual(DEFAULTS);
    expect(got.notice).toMatch(/Saving is off/);
    expect(backing.data.get(KEY)).toBe(valid);
  });

  it('reports when a save could only be kept in memory', () => {
    const backing = fakeStore();
    backing.failWrites = true;
    const s = createStorage(() => backing);
    const res = saveSettings(KEY, 1, DEFAULTS, s);
    expect(res.saved).toBe(false);
    expect(res.notice).toMatch(/Saving is off/);
    expect(loadSettings(KEY, 1, validate, DEFAULTS, s).value).toEqual(DEFAULTS);
  });

  it('accepts a plain KeyValueStore that throws', () => {
    const raw: KeyValueStore = {
      getItem: () => {
        throw new Error('nope');
      },
      setItem: () => {},
      removeItem: () => {},
    };
    expect(loadSettings(KEY, 1, validate, DEFAULTS, raw)).toEqual({ value: DEFAULTS });
  });
});
