import { describe, expect, it } from 'vitest';
import { openSettings, field } from '../../src/app/settings';
import { type KeyValueStore, type SafeStorage, createStorage } from '../../src/app/storage';

type S = { muted: boolean; volume: number; level: 'easy' | 'hard' };
const SCHEMA = {
  version: 2,
  defaults: { muted: false, volume: 0.8, level: 'easy' } as S,
  fields: {
    muted: field.boolean,
    volume: field.number(0, 1),
    level: field.oneOf(['easy', 'hard'] as const),
  },
};
const KEY = 'ricochet:test:settings';

function memoryStore(init: Record<string, string> = {}) {
  const map = new Map(Object.entries(init));
  let writes = 0;
  const store: KeyValueStore = {
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => {
      writes++;
      map.set(k, v);
    },
    removeItem: (k) => void map.delete(k),
  };
  return { store, map, writes: () => writes, storage: createStorage(() => store) };
}
const saved = (map: Map<string, string>) =>
  JSON.parse(map.get(KEY)!) as { version: number; value: Record<string, unknown> };

describe('openSettings', () => {
  it('nothing saved: the defaults, no notice, and opening writes nothing', () => {
    const m = memoryStore();
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value).toEqual(SCHEMA.defaults);
    expect(s.notice).toBeUndefined();
    expect(m.writes()).toBe(0);
  });

  it('reads valid saved fields and saves an update with the version', () => {
    const m = memoryStore({
      [KEY]: JSON.stringify({ version: 2, value: { muted: true, volume: 0.3, level: 'hard' } }),
    });
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value).toEqual({ muted: true, volume: 0.3, level: 'hard' });
    s.update({ volume: 0.5 });
    expect(s.value.volume).toBe(0.5);
    expect(saved(m.map)).toEqual({
      version: 2,
      value: { muted: true, volume: 0.5, level: 'hard' },
    });
  });

  it('corrupt JSON: defaults, a notice saying so, and the entry is only replaced by an update', () => {
    const m = memoryStore({ [KEY]: '{"version":2,"value":{' });
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value).toEqual(SCHEMA.defaults);
    expect(s.notice).toMatch(/not valid JSON/);
    expect(m.map.get(KEY)).toBe('{"version":2,"value":{'); // still there until the user changes something
    s.update({ muted: true });
    expect(saved(m.map)).toEqual({ version: 2, value: { ...SCHEMA.defaults, muted: true } });
  });

  it.each([
    ['an array', '[1,2]'],
    ['a number', '7'],
    ['null', 'null'],
    ['no version', '{"value":{}}'],
    ['a value that is a string', '{"version":2,"value":"muted"}'],
  ])('%s is not the expected format: defaults with a notice', (_what, text) => {
    const m = memoryStore({ [KEY]: text });
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value).toEqual(SCHEMA.defaults);
    expect(s.notice).toMatch(/Saved settings/);
  });

  it('a field of the wrong type falls back alone, and the notice names it', () => {
    const m = memoryStore({
      [KEY]: JSON.stringify({
        version: 2,
        value: { muted: 'yes', volume: 0.2, level: 'impossible' },
      }),
    });
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value).toEqual({ muted: false, volume: 0.2, level: 'easy' });
    expect(s.notice).toContain('muted ("yes")');
    expect(s.notice).toContain('level ("impossible")');
    expect(s.notice).not.toContain('volume');
  });

  it('NaN-like and out-of-range numbers are refused (JSON turns NaN into null)', () => {
    const m = memoryStore({ [KEY]: JSON.stringify({ version: 2, value: { volume: NaN } }) });
    expect(openSettings(m.storage, 'test', SCHEMA).value.volume).toBe(0.8);
    const m2 = memoryStore({ [KEY]: JSON.stringify({ version: 2, value: { volume: 1.5 } }) });
    expect(openSettings(m2.storage, 'test', SCHEMA).value.volume).toBe(0.8);
  });

  it('a newer version is kept, not overwritten, not used, and the notice says so', () => {
    const text = JSON.stringify({ version: 3, value: { brandNew: true, muted: true } });
    const m = memoryStore({ [KEY]: text });
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value).toEqual(SCHEMA.defaults);
    expect(s.notice).toMatch(/newer version of Ricochet \(3\); they are kept/);
    s.update({ volume: 0.1 });
    expect(s.value.volume).toBe(0.1); // in force for this page
    expect(m.map.get(KEY)).toBe(text); // byte for byte the newer version's entry
    expect(m.writes()).toBe(0);
  });

  it('a newer version written by another tab after opening is not overwritten either', () => {
    const m = memoryStore();
    const s = openSettings(m.storage, 'test', SCHEMA);
    const text = JSON.stringify({ version: 9, value: { x: 1 } });
    m.map.set(KEY, text);
    s.update({ muted: true });
    expect(m.map.get(KEY)).toBe(text);
    expect(s.notice).toMatch(/newer version/);
  });

  it('unknown fields are kept on save, including ones another tab added since', () => {
    const m = memoryStore({
      [KEY]: JSON.stringify({ version: 2, value: { volume: 0.4, fromLater: [1, 2] } }),
    });
    const s = openSettings(m.storage, 'test', SCHEMA);
    m.map.set(
      KEY,
      JSON.stringify({ version: 2, value: { volume: 0.4, fromLater: [1, 2], otherTab: 'x' } }),
    );
    s.update({ level: 'hard' });
    expect(saved(m.map).value).toEqual({
      muted: false,
      volume: 0.4,
      level: 'hard',
      fromLater: [1, 2],
      otherTab: 'x',
    });
  });

  it('an older version: valid fields carried over, saved later under the new version', () => {
    const m = memoryStore({
      [KEY]: JSON.stringify({ version: 1, value: { muted: true, gone: 1 } }),
    });
    const s = openSettings(m.storage, 'test', SCHEMA);
    expect(s.value.muted).toBe(true);
    expect(m.writes()).toBe(0);
    s.update({});
    expect(saved(m.map)).toEqual({
      version: 2,
      value: { muted: true, volume: 0.8, level: 'easy', gone: 1 },
    });
  });

  it('update refuses values the schema does not accept (a page bug must not save junk)', () => {
    const m = memoryStore();
    const s = openSettings(m.storage, 'test', SCHEMA);
    s.update({ volume: Number.NaN, level: 'nope' as never, muted: true });
    expect(s.value).toEqual({ muted: true, volume: 0.8, level: 'easy' });
  });

  it('a storage that throws on every call: defaults, a notice, and updates still apply', () => {
    const boom = (): never => {
      throw new DOMException('denied', 'SecurityError');
    };
    const storage = createStorage(() => ({ getItem: boom, setItem: boom, removeItem: boom }));
    const s = openSettings(storage, 'test', SCHEMA);
    expect(s.value).toEqual(SCHEMA.defaults);
    s.update({ muted: true });
    expect(s.value.muted).toBe(true);
    expect(s.notice).toMatch(/Saving is off/);
    // Even a broken SafeStorage (not from createStorage) that throws never reaches the page.
    const raw = {
      getItem: boom,
      setItem: boom,
      removeItem: boom,
      get kind(): 'local' {
        return boom();
      },
      get problem(): null {
        return boom();
      },
    } as SafeStorage;
    const r = openSettings(raw, 'test', SCHEMA);
    expect(r.value).toEqual(SCHEMA.defaults);
    expect(() => r.update({ volume: 0.2 })).not.toThrow();
    expect(r.value.volume).toBe(0.2);
    expect(r.notice).toMatch(/could not be saved/);
  });

  it('a full quota after opening: the value is kept for the page and the notice says saving is off', () => {
    let full = false;
    const map = new Map<string, string>();
    const storage = createStorage(() => ({
      getItem: (k) => map.get(k) ?? null,
      setItem: (k, v) => {
        if (full) throw new DOMException('full', 'QuotaExceededError');
        map.set(k, v);
      },
      removeItem: (k) => void map.delete(k),
    }));
    const s = openSettings(storage, 'test', SCHEMA);
    s.update({ volume: 0.6 });
    expect(s.notice).toBeUndefined();
    full = true;
    s.update({ volume: 0.7 });
    expect(s.value.volume).toBe(0.7);
    expect(s.notice).toMatch(/QuotaExceededError/);
    expect(JSON.parse(map.get(KEY)!).value.volume).toBe(0.6); // the last good save is intact
  });
});
