/**
 * The compiler's messages: line and column as Unity's Console shows them, Roslyn's wording and
 * code, "not supported in these exercises" for what the subset leaves out, and never a crash nor
 * a pass: every broken script comes back ok: false.
 */
import { describe, expect, it } from 'vitest';
import { compile, wallScript } from './helpers';

async function message(start: string, extra = ''): Promise<string> {
  const c = await compile('wallVector', wallScript(start, extra));
  if (c.ok) return 'compiled';
  return c.message;
}

describe('syntax errors', () => {
  it('a missing ; is "; expected" at the end of its line', async () => {
    const src = wallScript(
      '        wallVec = top.position - bottom.position\n        normalVec = Vector2.zero;',
    );
    const c = await compile('wallVector', src);
    expect(c.ok).toBe(false);
    if (c.ok) return;
    expect(c.message).toBe('Wall2D.cs(12,49): error CS1002: ; expected');
    expect([c.line, c.column]).toEqual([12, 49]);
  });
  it('a missing } is "} expected"', async () => {
    const c = await compile(
      'wallVector',
      'public class Wall2D : MonoBehaviour\n{\n    void Start()\n    {\n    }\n',
    );
    expect(c.ok ? 'compiled' : c.message).toMatch(/error CS1513: } expected/);
  });
  it('a missing ) is ") expected"', async () => {
    expect(await message('        wallVec = Vector2.Perpendicular(Vector2.up;')).toMatch(
      /error CS1026: \) expected/,
    );
  });
});

describe("Roslyn's errors, with line and column", () => {
  it.each([
    [
      '        normalvec = Vector2.zero;',
      /Wall2D\.cs\(12,9\): error CS0103: The name 'normalvec' does not exist in the current context/,
    ],
    [
      '        wallVec = top.position.normalised;',
      /CS1061: 'Vector3' does not contain a definition for 'normalised'/,
    ],
    [
      '        wallVec = Vector2.Project(wallVec, Vector2.up);',
      /CS0117: 'Vector2' does not contain a definition for 'Project'/,
    ],
    [
      '        float x = 0.5;',
      /CS0664: Literal of type double cannot be implicitly converted to type 'float'; use an 'F' suffix/,
    ],
    [
      '        float x = Math.Sqrt(2);',
      /CS0266: Cannot implicitly convert type 'double' to 'float'. An explicit conversion exists/,
    ],
    ['        int i = 1.5f;', /CS0266: Cannot implicitly convert type 'float' to 'int'/],
    ['        bool b = 1;', /CS0029: Cannot implicitly convert type 'int' to 'bool'/],
    ['        wallVec = wallVec * wallVec * top.position;', /compiled/],
    [
      '        Vector3 v = top.position * top.position;',
      /CS0019: Operator '\*' cannot be applied to operands of type 'Vector3' and 'Vector3'/,
    ],
    [
      '        wallVec = wallVec - top.position;',
      /CS0034: Operator '-' is ambiguous on operands of type 'Vector2' and 'Vector3'/,
    ],
    [
      '        float d = Vector2.Dot(wallVec);',
      /CS1501: No overload for method 'Dot' takes 1 arguments/,
    ],
    [
      '        transform.position.x = 1;',
      /CS1612: Cannot modify the return value of 'Transform.position' because it is not a variable/,
    ],
    [
      '        wallVec.magnitude = 1;',
      /CS0200: Property or indexer 'Vector2.magnitude' cannot be assigned to -- it is read only/,
    ],
    [
      '        float m = wallVec.magnitude();',
      /CS1955: Non-invocable member 'Vector2.magnitude' cannot be used like a method/,
    ],
    [
      '        float a = 1; float a = 2;',
      /CS0128: A local variable or function named 'a' is already defined in this scope/,
    ],
    ['        float a = 1; if (true) { float a = 2; }', /CS0136/],
    ['        Vector2.Dot(wallVec, wallVec) == 1;', /error/],
    ['        break;', /CS0139: No enclosing loop/],
    [
      '        Vectr2 v = wallVec;',
      /CS0246: The type or namespace name 'Vectr2' could not be found/,
    ],
    ['        if (wallVec) { }', /CS0029: Cannot implicitly convert type 'Vector2' to 'bool'/],
    ['        return 1;', /CS0127: Since 'Wall2D.Start\(\)' returns void/],
  ])('%s', async (start, want) => {
    expect(await message(start)).toMatch(want);
  });

  it('a method that can end without its value is CS0161', async () => {
    const m = await message(
      '',
      '    float F(float x) { if (x > 0) return x; }\n    void Awake() { F(1); }',
    );
    expect(m).toMatch(/CS0161: 'Wall2D\.F\(float\)': not all code paths return a value/);
  });
});

describe('not supported in these exercises', () => {
  it.each([
    [
      '        var l = new List<Vector2>();',
      /not supported in these exercises: generics \(List<…>\)/,
    ],
    [
      '        Vector2 v = GetComponent<Rigidbody2D>().velocity;',
      /not supported in these exercises: GetComponent/,
    ],
    [
      '        StartCoroutine(null);',
      /not supported in these exercises: coroutines \(StartCoroutine\)/,
    ],
    ['        var t = typeof(Wall2D);', /not supported in these exercises: reflection \(typeof\)/],
    ['        var n = GetType();', /not supported in these exercises: reflection \(GetType\)/],
    ['        float s = new float[2].Sum();', /not supported in these exercises/],
    ['        System.Func<float> f = () => 1f;', /not supported in these exercises/],
    ['        try { } catch { }', /not supported in these exercises: try\/catch/],
    ['        switch (1) { default: break; }', /not supported in these exercises: switch/],
  ])('%s', async (start, want) => {
    expect(await message(start)).toMatch(want);
  });

  it('LINQ over an array field', async () => {
    const m = await message(
      '        int n = walls.Where(w => true).Count();',
      '    public Wall2D[] walls;',
    );
    expect(m).toMatch(/not supported in these exercises: LINQ \(Where\)|lambdas/);
  });

  it('a coroutine the exercise does not run is left out with a warning, not an error', async () => {
    const extra = '    IEnumerator Blink() { yield return null; }\n    public AudioSource sound;';
    const c = await compile(
      'wallVector',
      wallScript('        wallVec = top.position - bottom.position;', extra),
    );
    expect(c.ok, c.ok ? '' : c.message).toBe(true);
    if (!c.ok) return;
    expect(c.warnings.map((w) => w.message).join('\n')).toMatch(
      /Blink\(\) is left out.*coroutines \(IEnumerator\)/,
    );
  });

  it('an unsupported member the exercise needs is an error', async () => {
    const extra = '    public AudioSource sound;';
    expect(await message('        sound.Play();', extra)).toMatch(
      /not supported in these exercises: Unity's AudioSource/,
    );
  });
});

describe('never a crash, never a pass', () => {
  it.each([
    ['empty', ''],
    ['not C#', 'function wallVector(wall) { return { x: 1, y: 2 }; }'],
    ['binary junk', '\u0000\u0001{{{{)))'],
    ['only a using', 'using UnityEngine;'],
    ['a class with the wrong name', 'public class Wall : MonoBehaviour { void Start() {} }'],
    [
      'deep nesting',
      `public class Wall2D : MonoBehaviour { void Start() { float x = ${'('.repeat(500)}1${')'.repeat(500)}; } }`,
    ],
  ])('%s', async (_name, src) => {
    const c = await compile('wallVector', src);
    expect(c.ok).toBe(false);
    if (!c.ok) expect(c.message.length).toBeGreaterThan(5);
  });

  it('a script too long is refused with the limit', async () => {
    const c = await compile('wallVector', ' '.repeat(100_001));
    expect(c.ok ? '' : c.message).toMatch(/limit is 100 KB/);
  });

  it('a Wall2D without the field the checks set says which', async () => {
    const c = await compile(
      'wallVector',
      'public class Wall2D : MonoBehaviour { public Transform top; public Transform bottom; void Start() {} }',
    );
    expect(c.ok ? '' : c.message).toMatch(/Wall2D needs the field `public Vector2 wallVec;`/);
  });
});
