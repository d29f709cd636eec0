/**
 * The docs' pictures are the ones `npm run screenshots` makes (scripts/screenshotList.ts), and
 * only those: every image a document links under docs/screenshots is in the list, every listed
 * picture is shown by a document, and the folder holds nothing else.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { SHOTS } from '../../scripts/screenshotList';

const ROOT = join(import.meta.dirname, '..', '..');
const DOCS = [
  'README.md',
  ...readdirSync(join(ROOT, 'docs'))
    .filter((f) => f.endsWith('.md'))
    .map((f) => `docs/${f}`),
];

/** The files under docs/screenshots a markdown text links to (as images or plain links). */
function linkedPictures(markdown: string): string[] {
  return [...markdown.matchAll(/(?:docs\/)?screenshots\/([A-Za-z0-9._-]+\.png)/g)].map(
    (m) => m[1]!,
  );
}

const linked = new Set(DOCS.flatMap((f) => linkedPictures(readFileSync(join(ROOT, f), 'utf8'))));
const listed = SHOTS.map((s) => s.file);
const present = readdirSync(join(ROOT, 'docs', 'screenshots')).filter((f) => !f.startsWith('.'));

describe('docs/screenshots', () => {
  it('finds links the way the docs write them', () => {
    expect(
      linkedPictures('![a](docs/screenshots/pong-debug.png) and (screenshots/lab-chart.png)'),
    ).toEqual(['pong-debug.png', 'lab-chart.png']);
  });
  it('every picture a document shows is made by npm run screenshots', () => {
    expect([...linked].filter((f) => !listed.includes(f))).toEqual([]);
  });
  it('every picture the script makes is shown by a document', () => {
    expect(listed.filter((f) => !linked.has(f))).toEqual([]);
  });
  it('the folder holds exactly the listed pictures', () => {
    expect([...present].sort()).toEqual([...listed].sort());
  });
  it('each picture is listed once, with a real window size and a page', () => {
    expect(new Set(listed).size).toBe(listed.length);
    for (const s of SHOTS) {
      expect(s.width, s.file).toBeGreaterThanOrEqual(320);
      expect(s.height, s.file).toBeGreaterThanOrEqual(320);
      expect(s.path, s.file).toMatch(/^[a-z]+\.html(\?|$)/);
    }
  });
});
