/**
 * The Unity runtime against Unity's documented behaviour (UnityCsReference Vector2.cs, Vector3.cs,
 * Mathf.cs), and the compiler's float rules: every float result is single precision.
 */
import { describe, expect, it } from 'vitest';
import { build, unity, wallScript } from './helpers';

const U = unity();
const f = Math.fround;

describe('Vector2 as Unity defines it', () => {
  it('Perpendicular turns counter-clockwise: (x, y) → (−y, x)', () => {
    const p = U.Vector2.Perpendicular(new U.Vector2(2, 6));
    expect([p.x, p.y]).toEqual([-6, 2]);
  });
  it('normalized divides by the magnitude in float; below kEpsilon (1e-5) it is zero', () => {
    const n = new U.Vector2(3, 4).normalized;
    expect([n.x, n.y]).toEqual([f(0.6), f(0.8)]);
    const tiny = new U.Vector2(5e-6, 0).normalized;
    expect([tiny.x, tiny.y]).toEqual([0, 0]);
    expect(new U.Vector2(2e-5, 0).normalized.x).toBe(1);
  });
  it('magnitude, sqrMagnitude, Dot and Distance round to float', () => {
    const v = new U.Vector2(0.1, 0.2);
    expect(v.sqrMagnitude).toBe(f(f(f(0.1) * f(0.1)) + f(f(0.2) * f(0.2))));
    expect(v.magnitude).toBe(f(Math.sqrt(v.sqrMagnitude)));
    expect(U.Vector2.Dot(new U.Vector2(1, 2), new U.Vector2(3, 4))).toBe(11);
    expect(U.Vector2.Distance(new U.Vector2(0, 0), new U.Vector2(3, 4))).toBe(5);
  });
  it('Reflect is −2(n·d)n + d', () => {
    const r = U.Vector2.Reflect(new U.Vector2(1, -1), new U.Vector2(0, 1));
    expect([r.x, r.y]).toEqual([1, 1]);
  });
  it('== is approximate: a squared distance under 1e-10', () => {
    expect(U.V2.eq(new U.Vector2(1, 1), new U.Vector2(1 + 5e-6, 1))).toBe(true);
    expect(U.V2.eq(new U.Vector2(1, 1), new U.Vector2(1 + 2e-5, 1))).toBe(false);
    expect(U.V2.eq(new U.Vector2(NaN, 0), new U.Vector2(NaN, 0))).toBe(false);
  });
  it('Vector3 → Vector2 drops z; Vector2 → Vector3 has z = 0', () => {
    const v = U.V2.fromV3(new U.Vector3(1, 2, 3));
    expect([v.x, v.y]).toEqual([1, 2]);
    expect(U.V3.fromV2(new U.Vector2(1, 2)).z).toBe(0);
  });
  it('Vector3.Project: (v·n / n·n) n, and zero onto a zero vector', () => {
    const p = U.Vector3.Project(new U.Vector3(2, 3, 0), new U.Vector3(0, 2, 0));
    expect([p.x, p.y, p.z]).toEqual([0, 3, 0]);
    expect(U.Vector3.Project(new U.Vector3(1, 1, 1), U.Vector3.zero).x).toBe(0);
  });
  it('ToString shows two decimals, as Unity does', () => {
    expect(String(new U.Vector2(1, 2.5))).toBe('(1.00, 2.50)');
  });
});

describe('Mathf as Unity defines it', () => {
  it('Sign(0) is 1, not 0', () => {
    expect(U.Mathf.Sign(0)).toBe(1);
    expect(U.Mathf.Sign(-0.5)).toBe(-1);
  });
  it('Clamp, Clamp01, Approximately, RoundToInt (halves to even)', () => {
    expect(U.Mathf.Clamp(5, 0, 3)).toBe(3);
    expect(U.Mathf.Clamp01(-1)).toBe(0);
    expect(U.Mathf.Approximately(1, 1 + 1e-7)).toBe(true);
    expect(U.Mathf.Approximately(1, 1.001)).toBe(false);
    expect([U.Mathf.RoundToInt(2.5), U.Mathf.RoundToInt(3.5), U.Mathf.RoundToInt(-2.5)]).toEqual([
      2, 4, -2,
    ]);
  });
  it('Sqrt and PI are floats', () => {
    expect(U.Mathf.Sqrt(2)).toBe(f(Math.SQRT2));
    expect(U.Mathf.PI).toBe(f(Math.PI));
  });
});

/** Runs `code` in Wall2D.Start() and returns wallVec. */
async function wallVecAfter(code: string, extra = ''): Promise<{ x: number; y: number }> {
  const { fn } = await build('wallVector', wallScript(code, extra));
  return fn({ a: { x: 0, y: 0 }, b: { x: 0, y: 1 } }) as { x: number; y: number };
}

describe('the C# subset, construct by construct', () => {
  it('float arithmetic is single precision; double stays double until cast', async () => {
    expect(
      (await wallVecAfter('float a = 0.1f; float b = a * 3; wallVec = new Vector2(b, 0);')).x,
    ).toBe(f(f(0.1) * 3));
    const d = await wallVecAfter('double a = 0.1; wallVec = new Vector2((float)(a * 3), 0);');
    expect(d.x).toBe(f(0.1 * 3));
  });
  it('int division truncates, and int → float is implicit', async () => {
    expect(
      await wallVecAfter('int a = 7 / 2; float b = a; wallVec = new Vector2(b, -7 / 2);'),
    ).toEqual({ x: 3, y: -3 });
  });
  it('(int) casts truncate toward zero', async () => {
    expect(await wallVecAfter('wallVec = new Vector2((int)2.9f, (int)-2.9f);')).toEqual({
      x: 2,
      y: -2,
    });
  });
  it('a struct is a value: changing a copy leaves the original', async () => {
    expect(
      await wallVecAfter('Vector2 a = new Vector2(1, 2); Vector2 b = a; b.x = 5; wallVec = a;'),
    ).toEqual({ x: 1, y: 2 });
  });
  it('component assignment and compound operators on vectors', async () => {
    expect(
      await wallVecAfter('wallVec.x = 3; wallVec.y += 2; wallVec *= 2; wallVec -= Vector2.one;'),
    ).toEqual({ x: 5, y: 3 });
  });
  it('if / else if / else, ternary, && || !', async () => {
    expect(
      await wallVecAfter(
        'float x = 2; if (x > 3) x = 1; else if (!(x < 1) && (x == 2 || false)) x = 7; else x = 0; wallVec = new Vector2(x, x > 5 ? 1 : 0);',
      ),
    ).toEqual({ x: 7, y: 1 });
  });
  it('for, while, do, break, continue, ++ and --', async () => {
    const v = await wallVecAfter(
      'int s = 0; for (int i = 0; i < 10; i++) { if (i == 2) continue; if (i == 5) break; s += i; } int k = 3; while (k > 0) k--; do { k++; } while (k < 4); wallVec = new Vector2(s, k);',
    );
    expect(v).toEqual({ x: 1 + 3 + 4, y: 4 });
  });
  it('a method of the class, static and instance, with its return value', async () => {
    const extra =
      '    static float Twice(float x) { return 2 * x; }\n    Vector2 Up() { return Vector2.up * Twice(1.5f); }';
    expect(await wallVecAfter('wallVec = Up();', extra)).toEqual({ x: 0, y: 3 });
  });
  it('Vector3 → Vector2 on assignment, and (Vector2) casts', async () => {
    expect(
      await wallVecAfter(
        'wallVec = (Vector2)(top.position - bottom.position) + (Vector2)Vector3.right;',
      ),
    ).toEqual({ x: 1, y: 1 });
  });
  it("a null reference is C#'s NullReferenceException", async () => {
    const { fn } = await build('wallVector', wallScript('top = null; wallVec = top.position;'));
    expect(() => fn({ a: { x: 0, y: 0 }, b: { x: 0, y: 1 } })).toThrow(
      /Object reference not set to an instance of an object/,
    );
  });
  it('int division by zero is DivideByZeroException', async () => {
    const { fn } = await build('wallVector', wallScript('int z = 0; int q = 1 / z;'));
    expect(() => fn({ a: { x: 0, y: 0 }, b: { x: 0, y: 1 } })).toThrow(/divide by zero/);
  });
  it("Debug.Log writes to the console with its line and C#'s formatting", async () => {
    const { fn, logs } = await build(
      'wallVector',
      wallScript('Debug.Log("v = " + Vector2.up + " " + 0.5f + " " + true); Debug.Log(1 / 3f);'),
    );
    fn({ a: { x: 0, y: 0 }, b: { x: 0, y: 1 } });
    expect(logs().lines).toEqual([
      { kind: 'log', text: 'v = (0.00, 1.00) 0.5 True', line: 12 },
      { kind: 'log', text: '0.3333333', line: 12 },
    ]);
    expect(logs().lines).toEqual([]);
  });
  it('interpolated strings', async () => {
    const { fn, logs } = await build(
      'wallVector',
      wallScript('float x = 2.5f; Debug.Log($"x is {x}, up is {Vector2.up}");'),
    );
    fn({ a: { x: 0, y: 0 }, b: { x: 0, y: 1 } });
    expect(logs().lines[0]!.text).toBe('x is 2.5, up is (0.00, 1.00)');
  });
  it('an exception line maps back to the C# line', async () => {
    const { compile } = await import('./helpers');
    const c = await compile('wallVector', wallScript('int z = 0;\n        int q = 1 / z;'));
    expect(c.ok).toBe(true);
    if (!c.ok) return;
    const generated = c.code.split('\n').findIndex((l) => l.includes('$U.idiv')) + 1;
    expect(c.lines[generated - 1]).toBe(13);
  });
});
