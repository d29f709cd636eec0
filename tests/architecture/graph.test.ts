/**
 * docs/architecture.md's dependency graph is the real one: the arrows between folders that
 * `npm run graph` prints (dependency-cruiser, collapsed to src/<layer>/ and src/app/pages/) are
 * exactly the arrows listed in the document's "npm run graph prints" block, so an import that
 * adds an arrow, or one that removes the last import behind an arrow, fails here until the
 * contract says so.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { cruise } from 'dependency-cruiser';
import { describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '..', '..');
const config = createRequire(import.meta.url)(join(root, '.dependency-cruiser.cjs')) as {
  options: Record<string, unknown>;
};

/** The arrows `npm run graph` prints (the same options as package.json's script). */
async function realArrows(): Promise<string[]> {
  const { output } = await cruise(
    ['src'],
    {
      ...config.options,
      includeOnly: '^src/',
      collapse: '^src/(app/pages|[^/]+)/',
      outputType: 'text',
    },
    undefined,
    { tsConfig: { fileName: join(root, 'tsconfig.json') } },
  );
  return String(output)
    .split('\n')
    .map((l) => l.trim())
    .filter((l) => l.includes('→'))
    .map((l) => l.replace(/\s+/g, ' '))
    .sort();
}

/** The arrows in the fenced block after "`npm run graph` prints" in docs/architecture.md. */
function documentedArrows(): string[] {
  const doc = readFileSync(join(root, 'docs', 'architecture.md'), 'utf8');
  const at = doc.indexOf('`npm run graph` prints');
  expect(at, 'docs/architecture.md has a "`npm run graph` prints" block').toBeGreaterThan(-1);
  const block = /```\n([\s\S]*?)```/.exec(doc.slice(at))?.[1] ?? '';
  const arrows: string[] = [];
  for (const line of block.split('\n')) {
    const m = /^(\S+) → (.+)$/.exec(line.trim());
    if (!m) continue;
    for (const to of m[2]!.split(',')) arrows.push(`${m[1]} → ${to.trim()}`);
  }
  return arrows.sort();
}

describe('docs/architecture.md', () => {
  it('lists exactly the arrows npm run graph prints', async () => {
    expect(documentedArrows()).toEqual(await realArrows());
  }, 60_000);
});
