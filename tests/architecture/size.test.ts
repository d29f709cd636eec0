/**
 * No source file over 400 lines (issue 9: a page is wiring, a module is one concern). Long files
 * are where a second concern hides; the limit makes the split happen when the second one comes.
 * Counts every .ts file under src/ by its lines, independently of any tool.
 */
import { readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { filesUnder, ROOT as root } from './sourceFiles';

const LIMIT = 400;

describe('source files stay short', () => {
  const files = filesUnder(join(root, 'src'), ['.ts']);

  it('finds the sources (a walk that found nothing would pass vacuously)', () => {
    expect(files.length).toBeGreaterThan(100);
    expect(files.map((f) => relative(root, f))).toContain(join('src', 'physics', 'sweep.ts'));
  });

  it(`has no .ts file under src/ over ${LIMIT} lines`, () => {
    const long = files
      .map((f) => ({
        file: relative(root, f),
        lines: readFileSync(f, 'utf8').split('\n').length - 1,
      }))
      .filter((f) => f.lines > LIMIT);
    expect(long).toEqual([]);
  });
});
