/**
 * The catalogue of typical wrong answers (catalogue.ts), through the sandbox as the page checks
 * them: each fails (never a pass), one of its failing cases' hints names its own mistake, no
 * other entry of the same exercise is named by that pattern, and the right answers pass.
 */
import { describe, expect, it } from 'vitest';
import { EXERCISES } from '../../src/student/exercises';
import { checkInNode } from '../app/student/realmNode';
import { CATALOGUE } from './catalogue';
import { SOLUTIONS } from './solutions';

const hintsOf = (source: string, exercise: (typeof EXERCISES)[number]) => {
  const r = checkInNode(exercise, source);
  return {
    r,
    hints: r.cases.filter((c) => !c.ok && !c.challenge).map((c) => c.hint ?? ''),
  };
};

describe('the catalogue of wrong answers', () => {
  it('has at least 40 entries across the six exercises', () => {
    expect(CATALOGUE.length).toBeGreaterThanOrEqual(40);
    for (const e of EXERCISES)
      expect(
        CATALOGUE.some((w) => w.exercise === e),
        e,
      ).toBe(true);
  });

  for (const w of CATALOGUE) {
    it(`${w.exercise}: ${w.mistake} fails with its own hint`, () => {
      const { r, hints } = hintsOf(w.source, w.exercise);
      expect(r.outcome.kind, r.error ?? '').not.toBe('pass');
      expect(hints.length).toBeGreaterThan(0);
      expect(
        hints.some((h) => w.hint.test(h)),
        hints.join('\n'),
      ).toBe(true);
    });
  }

  it('the hints tell every entry from every other of its exercise', () => {
    // An entry's signature: which of its exercise's patterns its hints match. Two mistakes may
    // share a hint where they really give the same answer (a hand-written normal divides by zero
    // on a zero-length wall whatever else it gets wrong), never all of them.
    const signature = (w: (typeof CATALOGUE)[number]) => {
      const hints = hintsOf(w.source, w.exercise).hints;
      return CATALOGUE.filter((o) => o.exercise === w.exercise)
        .map((o) => (hints.some((h) => o.hint.test(h)) ? '1' : '0'))
        .join('');
    };
    const seen = new Map<string, string>();
    const same: string[] = [];
    for (const w of CATALOGUE) {
      const key = `${w.exercise}:${signature(w)}`;
      if (seen.has(key)) same.push(`“${w.mistake}” and “${seen.get(key)}” get the same hints`);
      seen.set(key, w.mistake);
    }
    expect(same).toEqual([]);
  });

  for (const e of EXERCISES) {
    it(`${e}: the right answer passes`, () => {
      expect(checkInNode(e, SOLUTIONS[e]).outcome.kind).toBe('pass');
    });
  }
});
