/**
 * The truth must share no code with what it judges: every import of every file under
 * src/lab/truth (static, dynamic, type-only or re-export) must stay inside that folder or be the
 * decimal.js package. Read from the source text, so a new file or import is checked too.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = resolve(__dirname, '../../../src/lab/truth');

function filesUnder(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? filesUnder(p) : p.endsWith('.ts') ? [p] : [];
  });
}

/** Every module specifier in a TypeScript source: import/export … from '…', import('…'), import '…'. */
function specifiers(source: string): string[] {
  const out: string[] = [];
  const patterns = [
    /\b(?:import|export)\b[^'"`;]*?\bfrom\s*['"]([^'"]+)['"]/g,
    /\bimport\s*\(\s*['"]([^'"]+)['"]\s*\)/g,
    /\bimport\s+['"]([^'"]+)['"]/g,
  ];
  for (const re of patterns) for (const m of source.matchAll(re)) out.push(m[1]!);
  return out;
}

describe('src/lab/truth imports nothing from src/physics (or anything else of ours)', () => {
  it('the specifier reader finds every kind of import (checked on a sample)', () => {
    const sample = `import Decimal from 'decimal.js';
import type { Vec2 } from '../../physics/vec2';
export { x } from './decimal';
const m = await import('../../physics/sweep');
import './side-effect';
import {
  a,
  b,
} from '../../physics/index';`;
    expect(specifiers(sample).sort()).toEqual(
      [
        '../../physics/index',
        '../../physics/sweep',
        '../../physics/vec2',
        './decimal',
        './side-effect',
        'decimal.js',
      ].sort(),
    );
  });

  it('every file imports only its own folder and decimal.js', () => {
    const files = filesUnder(ROOT);
    expect(files.length).toBeGreaterThanOrEqual(4);
    const bad: string[] = [];
    for (const file of files) {
      for (const spec of specifiers(readFileSync(file, 'utf8'))) {
        if (spec === 'decimal.js') continue;
        const target = resolve(dirname(file), spec);
        const inside = !relative(ROOT, target).startsWith('..') && spec.startsWith('.');
        if (!inside) bad.push(`${relative(ROOT, file)} → ${spec}`);
      }
    }
    expect(bad).toEqual([]);
  });
});
