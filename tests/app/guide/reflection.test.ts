/**
 * The reflection's three answers: counted as a teacher counts words, saved, and never lost when
 * what was saved cannot be read.
 */
import { describe, expect, it } from 'vitest';
import {
  PROMPTS,
  REFLECTION_KEY,
  countWords,
  loadReflection,
  saveReflection,
} from '../../../src/app/guide/reflection';
import type { KeyValueStore } from '../../../src/app/storage';

function memory(init: Record<string, string> = {}): KeyValueStore & { data: Map<string, string> } {
  const data = new Map(Object.entries(init));
  return {
    data,
    getItem: (k) => data.get(k) ?? null,
    setItem: (k, v) => void data.set(k, v),
    removeItem: (k) => void data.delete(k),
  };
}

describe('countWords', () => {
  it.each([
    ['', 0],
    ['   \n\t ', 0],
    ['one', 1],
    ['two words', 2],
    ['  spaced   out\nover lines  ', 4],
    ['a — dash, and 3 numbers 4 5', 7],
    ['it’s vf = 2 * P + vi', 5],
    ['déjà vu 漢字', 3],
  ])('%j has %i words', (text, n) => {
    expect(countWords(text)).toBe(n);
  });
});

describe('saving and loading', () => {
  it('three prompts, saved and read back', () => {
    expect(PROMPTS).toHaveLength(3);
    const s = memory();
    expect(saveReflection(s, ['a', 'b c', ''])).toBe(true);
    expect(loadReflection(s)).toEqual({ answers: ['a', 'b c', ''] });
  });

  it('nothing saved: three empty answers', () => {
    expect(loadReflection(memory())).toEqual({ answers: ['', '', ''] });
  });

  it.each([
    'not json',
    '{"version":2,"answers":["a","b","c"]}',
    '{"version":1,"answers":["a"]}',
    '{"version":1,"answers":[1,2,3]}',
  ])('an unreadable entry %j is kept aside and offered back, never lost', (raw) => {
    const s = memory({ [REFLECTION_KEY]: raw });
    const r = loadReflection(s);
    expect(r.answers).toEqual(['', '', '']);
    expect(r.unreadable).toBe(raw);
    expect(s.data.get(`${REFLECTION_KEY}:unreadable`)).toBe(raw);
  });

  it('a storage that refuses: the save says false', () => {
    const s = memory();
    s.setItem = () => {
      throw new Error('QuotaExceededError');
    };
    expect(saveReflection(s, ['a', 'b', 'c'])).toBe(false);
  });
});
