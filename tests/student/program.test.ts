import { describe, expect, it } from 'vitest';
import {
  MAX_SOURCE,
  buildWorkerScript,
  compileSource,
  locateInStack,
  mapLine,
} from '../../src/student/program';

describe('compileSource', () => {
  it('strips TypeScript and keeps every line where it was', () => {
    const src =
      'type V = {\n  x: number;\n};\nfunction wallVector(w: any): V {\n  return w as V;\n}';
    const out = compileSource('wallVector', src);
    expect(out.ok).toBe(true);
    if (out.ok) {
      expect(out.code.split('\n')).toHaveLength(src.split('\n').length);
      expect(out.code.split('\n')[4]).toMatch(/return w\s*;/);
    }
  });
  it('reports a syntax error at its line and column (1-based)', () => {
    const out = compileSource(
      'response',
      'function collisionResponse(vi, wall) {\n  return vi +;\n}',
    );
    expect(out).toMatchObject({ ok: false, line: 2, column: 14 });
    if (!out.ok) expect(out.message).toMatch(/^Syntax error at line 2, column 14/);
  });
  it('refuses import, export and import()', () => {
    expect(compileSource('response', "import x from 'y';")).toMatchObject({ ok: false, line: 1 });
    expect(compileSource('response', 'export function f() {}')).toMatchObject({
      ok: false,
      line: 1,
    });
    const dyn = compileSource(
      'response',
      "function f() {\n  import('https://evil.example/x.js');\n}",
    );
    expect(dyn).toMatchObject({ ok: false, line: 2 });
  });
  it('refuses a source over the limit with its size, without parsing it', () => {
    const out = compileSource('response', '// x\n'.repeat(MAX_SOURCE));
    expect(out.ok).toBe(false);
    if (!out.ok) expect(out.message).toMatch(/KB long; the limit is 100 KB/);
  });
});

describe('worker script', () => {
  const built = buildWorkerScript('http://127.0.0.1/assets/runtime.js', [
    { exercise: 'wallVector', code: 'function wallVector(w) {\n  return w.b;\n}' },
    { exercise: 'response', code: 'function collisionResponse(vi) {\n  throw new Error("x");\n}' },
  ]);
  const lines = built.source.split('\n');

  it('puts each student line where its range says', () => {
    for (const r of built.ranges) {
      expect(lines[r.start - 1]).toMatch(/^function /);
      expect(mapLine(built.ranges, r.start + 1)).toEqual({ exercise: r.exercise, line: 2 });
    }
    expect(mapLine(built.ranges, 1)).toBeNull();
  });
  it('loads the runtime before any student code and returns each named function', () => {
    expect(built.source.indexOf('importScripts(')).toBeLessThan(
      built.source.indexOf('function wallVector'),
    );
    expect(built.source).toContain(
      'return typeof collisionResponse === "function" ? collisionResponse : undefined;',
    );
  });
  it('finds the student line in a V8 and a Firefox stack', () => {
    const url = 'blob:http://127.0.0.1/1234-abcd';
    const r = built.ranges[1]!;
    const v8 = `Error: x\n    at collisionResponse (${url}:${r.start + 1}:9)\n    at check (${url}:3:1)`;
    expect(locateInStack(v8, url, built.ranges)).toEqual({
      exercise: 'response',
      line: 2,
      column: 9,
    });
    const ff = `collisionResponse@${url}:${r.start + 1}:9\n`;
    expect(locateInStack(ff, url, built.ranges)).toEqual({
      exercise: 'response',
      line: 2,
      column: 9,
    });
    expect(locateInStack('at somewhere (http://x/y.js:1:1)', url, built.ranges)).toBeNull();
  });
});
