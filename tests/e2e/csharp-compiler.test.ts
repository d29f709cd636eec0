/**
 * The C# compiler in the built site: its worker and the parser's wasm load only when C# is
 * first compiled (the page's first download has none of it), Vite serves the wasm under the
 * pages' CSP (a same-origin module worker may compile WebAssembly; the page may not), and
 * `window.ricochet.studentCode.compileCSharp` answers on Pong and Pool: a Unity answer compiles,
 * a missing `;` and an unsupported feature come back with Unity's wording, line and column.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

type Compiled = { ok: boolean; message?: string; line?: number; column?: number; code?: string };

const WALL = `using UnityEngine;
public class Wall2D : MonoBehaviour
{
    public Transform top;
    public Transform bottom;
    public Vector2 wallVec;
    public Vector2 normalVec;
    void Start()
    {
        wallVec = top.position - bottom.position
        normalVec = Vector2.Perpendicular(wallVec).normalized;
    }
}
`;

/** A page with the requests for the compiler's worker and wasm recorded from its start. */
async function openRecording(name: string): Promise<{ o: OpenedPage; wasm: string[] }> {
  const wasm: string[] = [];
  const o = await openPage(browser, pageUrl(inject('baseUrl'), name));
  o.page.on('request', (r) => {
    if (/\.wasm$|csharpCompiler/.test(new URL(r.url()).pathname)) wasm.push(r.url());
  });
  await waitForHook(o.page);
  return { o, wasm };
}

/** The first compile fetches the compiler; a missing `;` and generics read as Unity's. */
async function compilesInItsWorker(o: OpenedPage, wasm: string[]): Promise<void> {
  const compile = (exercise: string, source: string) =>
    o.page.evaluate(
      ([e, s]) =>
        (
          window.ricochet as unknown as {
            studentCode: { compileCSharp(e: string, s: string): Promise<Compiled> };
          }
        ).studentCode.compileCSharp(e!, s!),
      [exercise, source],
    );
  expect(wasm).toEqual([]);
  const broken = await compile('wallVector', WALL);
  expect(broken.ok).toBe(false);
  expect(broken.message).toBe('Wall2D.cs(10,49): error CS1002: ; expected');
  expect(wasm.some((u) => u.endsWith('.wasm'))).toBe(true);
  const fixed = await compile('wallVector', WALL.replace('position\n', 'position;\n'));
  expect(fixed.ok, fixed.message).toBe(true);
  expect(fixed.code).toContain('function wallVector(wall)');
  const linq = await compile(
    'wallVector',
    WALL.replace('position\n', 'position;\n').replace(
      'normalVec =',
      'var l = new System.Collections.Generic.List<Vector2>();\n        normalVec =',
    ),
  );
  expect(linq.ok).toBe(false);
  expect(linq.message).toMatch(
    /^Wall2D\.cs\(11,\d+\): error: not supported in these exercises: generics/,
  );
  expect(o.problems()).toEqual([]);
}

describe('pong.html', () => {
  it('compiles C# in its worker, loaded only when asked; errors read as Unity’s', async () => {
    const { o, wasm } = await openRecording('pong.html');
    try {
      await compilesInItsWorker(o, wasm);
    } finally {
      await o.close();
    }
  });
});

// One pool.html page for both checks: the compile first (nothing of the compiler is loaded
// before it), then the export on the compiler it loaded.
describe('pool.html', () => {
  let pool: { o: OpenedPage; wasm: string[] };
  beforeAll(async () => {
    pool = await openRecording('pool.html');
  });
  afterAll(async () => {
    await pool?.o.close();
  });

  it('compiles C# in its worker, loaded only when asked; errors read as Unity’s', async () => {
    await compilesInItsWorker(pool.o, pool.wasm);
  });

  it('window.ricochet.studentCode.unityExport() gives the four scripts, each tab’s saved C# in place, a JavaScript tab as a comment', async () => {
    const { o } = pool;
    const ball = `using UnityEngine;
public class Ball2D : MonoBehaviour
{
    public float Radius = 0.5f;
    public Vector2 Velocity;
    public bool IsCollidingWith(Wall2D other)
    {
        // my own test
        return Vector2.Distance(transform.position, other.center) <= Radius;
    }
}
`;
    const scripts = await o.page.evaluate(async (source) => {
      localStorage.setItem(
        'ricochet:code:isColliding:csharp',
        JSON.stringify({ version: 1, source }),
      );
      localStorage.setItem('ricochet:lang:isColliding', 'csharp');
      localStorage.setItem(
        'ricochet:code:response',
        JSON.stringify({
          version: 1,
          source: 'function collisionResponse(vi, wall) { return vi; }',
        }),
      );
      const sc = (
        window.ricochet as unknown as {
          studentCode: { unityExport(): Promise<{ name: string; text: string }[]> };
        }
      ).studentCode;
      return sc.unityExport();
    }, ball);
    expect(scripts.map((s) => s.name)).toEqual([
      'PongBall.cs',
      'Wall2D.cs',
      'Ball2D.cs',
      'Table2D.cs',
    ]);
    expect(scripts[2]!.text).toBe(ball);
    expect(scripts[3]!.text).toContain('public class Table2D : MonoBehaviour');
    expect(scripts[3]!.text).toContain('// function collisionResponse(vi, wall) { return vi; }');
    expect(o.problems()).toEqual([]);
  });
});
