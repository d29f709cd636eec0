import { describe, expect, it } from 'vitest';
import {
  MAX_SOURCE,
  admit,
  compileJavaScript,
  locateInStack,
  mapLine,
} from '../../src/student/program';
import type { LineRange } from '../../src/student/lines';

describe('compileJavaScript', () => {
  it('strips TypeScript and keeps every line where it was', () => {
    const src =
      'type V = {\n  x: number;\n};\nfunction wallVector(w: any): V {\n  return w as V;\n}';
    const out = compileJavaScript('wallVector', src);
    expect(out.ok).toBe(true);
    if (out.ok) {
      expect(out.program.code.split('\n')).toHaveLength(src.split('\n').length);
      expect(out.program.code.split('\n')[4]).toMatch(/return w\s*;/);
      expect(out.program.declares).toEqual(['wallVector']);
      expect(out.program.empty).toBe(false);
    }
  });
  it('reports a syntax error at its line and column (1-based)', () => {
    const out = compileJavaScript(
      'response',
      'function collisionResponse(vi, wall) {\n  return vi +;\n}',
    );
    expect(out).toMatchObject({ ok: false, line: 2, column: 14, kind: 'syntax' });
    if (!out.ok) expect(out.message).toMatch(/^Syntax error at line 2, column 14/);
  });
  it('refuses import, export, import() and import.meta, but not the word in a string or a property', () => {
    expect(compileJavaScript('response', "import x from 'y';")).toMatchObject({
      ok: false,
      line: 1,
    });
    expect(compileJavaScript('response', 'export function f() {}')).toMatchObject({
      ok: false,
      line: 1,
    });
    const dyn = compileJavaScript(
      'response',
      "function f() {\n  import('https://evil.example/x.js');\n}",
    );
    expect(dyn).toMatchObject({ ok: false, line: 2 });
    expect(
      compileJavaScript('response', 'function f() {\n  import /* hidden */ ("./x.js");\n}'),
    ).toMatchObject({ ok: false, line: 2 });
    expect(compileJavaScript('response', 'const m = import.meta;')).toMatchObject({ ok: false });
    expect(
      compileJavaScript('response', "const s = 'import(x)'; const o = { import: 1 }; o.import;").ok,
    ).toBe(true);
  });
  it('refuses a source over the limit with its size and the limit, without parsing it', () => {
    const out = compileJavaScript('response', '// x\n'.repeat(MAX_SOURCE));
    expect(out).toMatchObject({ ok: false, kind: 'too-big' });
    if (!out.ok)
      expect(out.message).toMatch(
        /is 500 KB long; the limit is 100 KB per exercise, so it was not run/,
      );
  });
  it('an empty tab (spaces and comments) is marked empty', () => {
    const out = compileJavaScript('response', '  // not yet\n/* later */\n');
    expect(out.ok && out.program.empty).toBe(true);
  });
  it('admits a compiled program only without modules (whatever language made it)', () => {
    expect(admit({ exercise: 'response', language: 'csharp', code: 'import("x");' })).toMatchObject(
      { ok: false },
    );
    expect(
      admit({
        exercise: 'response',
        language: 'csharp',
        code: 'function collisionResponse(v) { return v; }',
      }),
    ).toBeNull();
  });
});

describe('lines', () => {
  const ranges: LineRange[] = [
    { exercise: 'wallVector', start: 10, lines: 3 },
    { exercise: 'response', start: 20, lines: 3 },
  ];
  it('maps a script line to its exercise and student line', () => {
    expect(mapLine(ranges, 21)).toEqual({ exercise: 'response', line: 2 });
    expect(mapLine(ranges, 1)).toBeNull();
  });
  it('finds the student line in a V8 and a Firefox stack', () => {
    const url = 'blob:http://127.0.0.1/1234-abcd';
    const v8 = `Error: x\n    at collisionResponse (${url}:21:9)\n    at check (${url}:3:1)`;
    expect(locateInStack(v8, url, ranges)).toEqual({ exercise: 'response', line: 2, column: 9 });
    const ff = `collisionResponse@${url}:21:9\n`;
    expect(locateInStack(ff, url, ranges)).toEqual({ exercise: 'response', line: 2, column: 9 });
    expect(locateInStack('at somewhere (http://x/y.js:1:1)', url, ranges)).toBeNull();
  });
});
