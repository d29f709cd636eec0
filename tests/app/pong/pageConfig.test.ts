/** Pong's settings and address parameters: the address changes the visit, never what is saved. */
import { describe, expect, it } from 'vitest';
import {
  PONG_SETTINGS,
  effectiveSettings,
  openPongSettings,
  readPongParams,
} from '../../../src/app/pong/pageConfig';
import { createStorage } from '../../../src/app/storage';

const KEY = 'ricochet:pong:settings';
function store(init: Record<string, string> = {}) {
  const map = new Map(Object.entries(init));
  const storage = createStorage(() => ({
    getItem: (k) => map.get(k) ?? null,
    setItem: (k, v) => void map.set(k, v),
    removeItem: (k) => void map.delete(k),
  }));
  return { map, storage };
}
const D = PONG_SETTINGS.defaults;

describe('readPongParams', () => {
  it('good values override for the visit; bad ones are ignored with one notice', () => {
    const p = readPongParams('?debug=1&target=21&difficulty=tough&seed=5', D);
    expect(p).toMatchObject({
      debug: true,
      target: 21,
      difficulty: 'tough',
      seed: 5,
      notice: null,
    });
    const bad = readPongParams('?target=abc&difficulty=insane', { ...D, target: 7 });
    expect(bad.target).toBeUndefined();
    expect(bad.difficulty).toBeUndefined();
    expect(bad.notice).toMatch(/target="abc".*using 7/);
    expect(bad.notice).toMatch(/difficulty="insane"/);
  });

  it('a seed a double cannot hold (1e-400 reads as 0) is refused with a notice; seed 1 is used', () => {
    // Number('1e-400') is 0, a whole number in range, so a plain check would take it silently.
    const p = readPongParams('?seed=1e-400', D);
    expect(p.seed).toBe(1);
    expect(p.notice).toContain('seed="1e-400"');
    expect(p.notice).toContain('too close to 0');
    expect(p.notice).toContain('using 1');
  });

  it('500 unknown parameters give one short notice (issue 10, item 19)', () => {
    const q = Array.from({ length: 500 }, (_, i) => `junk${i}=1`).join('&');
    const p = readPongParams(`?${q}`, D);
    expect(p.notice).toBe('Ignored unknown parameters "junk0", "junk1", "junk2" and 497 more.');
  });

  it('a 100 KB parameter name is shortened in the notice', () => {
    const p = readPongParams(`?${'x'.repeat(100_000)}=1&debug=maybe`, D);
    expect(p.notice!.length).toBeLessThan(200);
    expect(p.notice).toContain(`"${'x'.repeat(24)}…"`);
  });
});

describe('Pong settings with the address (issue 10, item 18)', () => {
  it('URL overrides are in force but never saved, even after the player changes something', () => {
    const { map, storage } = store({
      [KEY]: JSON.stringify({ version: 1, value: { ...D, target: 5, debug: false } }),
    });
    const settings = openPongSettings(storage);
    const params = readPongParams('?debug=1&target=21&difficulty=easy', settings.value);
    const visit = effectiveSettings(settings.value, params);
    expect([visit.debug, visit.target, visit.difficulty]).toEqual([true, 21, 'easy']);
    settings.update({ muted: true }); // what the page does when M is pressed
    const saved = JSON.parse(map.get(KEY)!).value;
    expect(saved).toMatchObject({ muted: true, target: 5, debug: false, difficulty: 'medium' });
  });

  it('the target chosen in the menu is saved; a newer version is left alone', () => {
    const { map, storage } = store();
    openPongSettings(storage).update({ target: 21 });
    expect(openPongSettings(storage).value.target).toBe(21);
    const newer = JSON.stringify({ version: 2, value: { brandNew: true } });
    map.set(KEY, newer);
    const s = openPongSettings(storage);
    expect(s.notice).toMatch(/newer version/);
    s.update({ difficulty: 'hard' });
    expect(map.get(KEY)).toBe(newer);
  });
});
