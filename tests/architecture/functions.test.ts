/**
 * No function in src/ is longer than 150 lines, counted by the TypeScript compiler's own parse
 * from the function's first token (its comment not included) to its closing brace: function
 * declarations and expressions, arrow functions, methods, accessors and constructors, nested
 * ones each on their own. A function that long holds more than one concern (a page built as one
 * closure over its mutable state is the usual case); split it by concern into named pieces.
 */
import { readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { filesUnder, ROOT } from './sourceFiles';

const LIMIT = 150;

/** What a function-like node is called, for the report ("<anonymous>" when nothing names it). */
function nameOf(node: ts.SignatureDeclaration, sf: ts.SourceFile): string {
  if (node.name) return node.name.getText(sf);
  const parent = node.parent;
  if (ts.isVariableDeclaration(parent) || ts.isPropertyAssignment(parent))
    return parent.name.getText(sf);
  return '<anonymous>';
}

/** Every function in `text` over `limit` lines, as "path:line name (N lines)". */
export function longFunctions(path: string, text: string, limit = LIMIT): string[] {
  const sf = ts.createSourceFile(path, text, ts.ScriptTarget.Latest, true, ts.ScriptKind.TS);
  const found: string[] = [];
  const visit = (node: ts.Node): void => {
    if (ts.isFunctionLike(node) && 'body' in node && node.body) {
      const first = sf.getLineAndCharacterOfPosition(node.getStart(sf)).line;
      const last = sf.getLineAndCharacterOfPosition(node.getEnd()).line;
      const lines = last - first + 1;
      if (lines > limit) found.push(`${path}:${first + 1} ${nameOf(node, sf)} (${lines} lines)`);
    }
    ts.forEachChild(node, visit);
  };
  visit(sf);
  return found;
}

/** A body of `n` lines in all: the opening line, n − 2 statements, the closing brace. */
const body = (n: number): string => `{\n${'  x++;\n'.repeat(n - 2)}}`;

describe('functions in src/ stay short', () => {
  it(`the check counts each kind of function, start to closing brace, over ${LIMIT} lines`, () => {
    const source = [
      '/** a comment above is not counted */',
      `export function fits() ${body(LIMIT)}`,
      `function tooLong() ${body(LIMIT + 1)}`,
      `const arrow = () => ${body(LIMIT + 1)};`,
      `const o = { method() ${body(LIMIT + 1)}, inner: function () ${body(LIMIT)} };`,
      `class C { get g() ${body(LIMIT + 1)} }`,
    ].join('\n');
    const found = longFunctions('a.ts', source).map((f) => f.replace(/:\d+ /, ' '));
    expect(found).toEqual([
      `a.ts tooLong (${LIMIT + 1} lines)`,
      `a.ts arrow (${LIMIT + 1} lines)`,
      `a.ts method (${LIMIT + 1} lines)`,
      `a.ts g (${LIMIT + 1} lines)`,
    ]);
  });

  it('counts a function nested in a long one on its own', () => {
    const inner = `  const inner = () => ${body(LIMIT + 1)};`;
    const source = `function outer() {\n${inner}\n}`;
    expect(longFunctions('b.ts', source).map((f) => f.split(' ')[1])).toEqual(['outer', 'inner']);
  });

  it(`has no function under src/ over ${LIMIT} lines`, () => {
    const files = filesUnder(join(ROOT, 'src'), ['.ts']);
    expect(files.length).toBeGreaterThan(100);
    const found = files.flatMap((f) => longFunctions(relative(ROOT, f), readFileSync(f, 'utf8')));
    expect(found).toEqual([]);
  });
});
