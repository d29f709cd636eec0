/**
 * The lab's method glossary (src/app/lab/glossary.ts) as data: every method the lab runs is
 * explained exactly once, with a sentence, when it goes wrong, and pseudo-code of at least three
 * lines. tests/e2e/lab.test.ts checks that the page shows each entry.
 */
import { describe, expect, it } from 'vitest';
import { GLOSSARY } from '../../../src/app/lab/glossary';
import { ALL_METHODS } from '../../../src/lab/plans';

describe('the lab glossary', () => {
  it('explains every method the lab runs, each in exactly one entry', () => {
    const covered = GLOSSARY.flatMap((e) => e.methods);
    expect([...covered].sort()).toEqual([...ALL_METHODS].sort());
    expect(new Set(covered).size).toBe(covered.length);
  });

  it('gives each entry a title, the idea, when it goes wrong and pseudo-code', () => {
    for (const e of GLOSSARY) {
      expect(e.title.trim(), 'title').not.toBe('');
      expect(e.idea.trim().length, `${e.title}: idea`).toBeGreaterThan(20);
      expect(e.catch.trim().length, `${e.title}: when it goes wrong`).toBeGreaterThan(20);
      expect(e.code.length, `${e.title}: pseudo-code lines`).toBeGreaterThanOrEqual(3);
      for (const line of e.code) expect(line.trim(), `${e.title}: a blank line`).not.toBe('');
    }
  });
});
