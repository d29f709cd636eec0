/**
 * Comments in src/ say what the code is and why, never which issue asked for it: an issue number
 * belongs in the commit message (`git log -S` finds it), where it cannot go stale.
 */
import { readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';
import { filesUnder, ROOT } from './sourceFiles';

const ISSUE = /\b[Ii]ssues? #?\d+/;
const sources = filesUnder(join(ROOT, 'src'), ['.ts', '.js', '.css', '.html']);

/** The lines of `text` that cite an issue by number, as "path:line: text". */
function issueCitations(path: string, text: string): string[] {
  return text
    .split('\n')
    .flatMap((line, i) => (ISSUE.test(line) ? [`${path}:${i + 1}: ${line.trim()}`] : []));
}

describe('comments in src/', () => {
  it('the check finds a citation, in any of its usual spellings', () => {
    expect(issueCitations('a.ts', '// fine\n// (issue 10, item 7)\n/* Issue #3 */')).toEqual([
      'a.ts:2: // (issue 10, item 7)',
      'a.ts:3: /* Issue #3 */',
    ]);
    expect(issueCitations('a.ts', '// the issues this wall raises, 2 of them')).toEqual([]);
  });
  it('cite no issue number', () => {
    expect(sources.length).toBeGreaterThan(100);
    const found = sources.flatMap((f) =>
      issueCitations(relative(ROOT, f), readFileSync(f, 'utf8')),
    );
    expect(found).toEqual([]);
  });
});
