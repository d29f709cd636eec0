/**
 * Hostile input: the correct scripts with a random token deleted, duplicated or swapped for
 * another, and random text. The compiler never throws, and when it refuses, its message places
 * the problem inside the source (a line and column that exist) in Unity's form.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { EXERCISES, type Exercise } from '../../../src/student/exercises';
import { CORRECT } from './solutions';
import { compile, csharpParser, load } from './helpers';

const TOKENS = [
  ';',
  '{',
  '}',
  '(',
  ')',
  '=',
  '.',
  ',',
  'float',
  'Vector2',
  'return',
  'if',
  '"',
  '/*',
  '$',
  '@',
  '=>',
  '<',
  '>',
];

function tokensOf(s: string): { start: number; end: number }[] {
  const out: { start: number; end: number }[] = [];
  const re = /\w+|[^\s\w]/g;
  for (let m = re.exec(s); m; m = re.exec(s))
    out.push({ start: m.index, end: m.index + m[0].length });
  return out;
}

async function checkResult(exercise: Exercise, source: string): Promise<void> {
  const c = await compile(exercise, source);
  // What compiles is valid JavaScript that loads (the runtime, the classes, the function).
  if (c.ok) return void expect(() => load(exercise, c)).not.toThrow();
  expect(c.message.length).toBeGreaterThan(0);
  // The compiler's own fault (an exception it did not expect) is a bug, even if reported safely.
  expect(c.message).not.toMatch(/could not read this code/);
  if (c.line !== null) {
    const lines = source.split('\n');
    expect(c.line).toBeGreaterThanOrEqual(1);
    expect(c.line).toBeLessThanOrEqual(lines.length + 1);
    expect(c.message).toMatch(/^\w+\.cs\(\d+,\d+\): error/);
  }
}

describe('mutated scripts never crash the compiler', () => {
  it('a token deleted, doubled or replaced, in every exercise', async () => {
    await csharpParser();
    await fc.assert(
      fc.asyncProperty(
        fc.constantFrom(...EXERCISES),
        fc.nat(),
        fc.constantFrom('delete', 'double', 'replace'),
        fc.constantFrom(...TOKENS),
        async (exercise, at, how, token) => {
          const src = CORRECT[exercise];
          const toks = tokensOf(src);
          const t = toks[at % toks.length]!;
          const word = src.slice(t.start, t.end);
          const middle = how === 'delete' ? '' : how === 'double' ? word + word : token;
          await checkResult(exercise, src.slice(0, t.start) + middle + src.slice(t.end));
        },
      ),
      { numRuns: 300 },
    );
  });

  it('random text', async () => {
    await fc.assert(
      fc.asyncProperty(
        fc.constantFrom(...EXERCISES),
        fc.string({ maxLength: 300 }),
        async (e, s) => {
          await checkResult(e, s);
        },
      ),
      { numRuns: 200 },
    );
  });
});
