/**
 * docs/architecture.md is the physics contract: every name src/physics/index.ts exports (values
 * and types) must be described there, in backticks, so the document cannot fall behind the code.
 * The names are read from the index's export lists, independently of the document.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import * as physics from '../../src/physics';

const root = join(import.meta.dirname, '..', '..');
const doc = readFileSync(join(root, 'docs', 'architecture.md'), 'utf8');
const index = readFileSync(join(root, 'src', 'physics', 'index.ts'), 'utf8');

/** Every name in the `export { … } from` lists of the index, `type` prefixes dropped. */
function exportedNames(source: string): string[] {
  const names: string[] = [];
  for (const block of source.matchAll(/export\s*\{([^}]*)\}/g)) {
    for (const part of (block[1] ?? '').split(',')) {
      const name = part
        .trim()
        .replace(/^type\s+/, '')
        .split(/\s+as\s+/)
        .pop()
        ?.trim();
      if (name) names.push(name);
    }
  }
  return names;
}

/** True when `name` appears in the document inside backticks, alone or as a call `name(…)`. */
function documented(name: string): boolean {
  return new RegExp(`\`${name}(\\(|\`|\\s*[|<])`).test(doc);
}

describe('docs/architecture.md describes the physics contract', () => {
  const names = exportedNames(index);

  it('reads the export lists (every runtime export is among the names found)', () => {
    expect(names.length).toBeGreaterThan(40);
    for (const value of Object.keys(physics)) expect(names, value).toContain(value);
  });

  it('mentions every exported name', () => {
    expect(names.filter((name) => !documented(name))).toEqual([]);
  });

  it('would notice a missing one', () => {
    expect(documented('advanceBall')).toBe(true);
    expect(documented('advanceBallz')).toBe(false);
  });
});
