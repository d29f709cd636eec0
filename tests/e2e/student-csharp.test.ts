/**
 * C# in "Your code" on both pages, in real Chromium: `studentCode.set(exercise, source,
 * { language: 'csharp' })` gives the same report as the JavaScript answer (counts, cases, hints);
 * a wrong Unity answer fails with the JavaScript hint; a syntax error and an unsupported feature
 * read as Unity's Console; Debug.Log shows in the Console under the results; "Use my code" plays
 * the scene on the C# code; a Share link carries the language; "Download for Unity" gives the
 * four scripts with the code in place and names a tab still in JavaScript. Hostile: a corrupt
 * saved language falls back to JavaScript with a notice; an endless C# loop times out; a syntax
 * error's line is marked; switching back and forth (and undoing after it) keeps both languages'
 * code; Restore my code after a C# link puts back the student's JavaScript and language.
 *
 * The compiler itself, first: its worker and the parser's wasm load only when C# is first
 * compiled (the page's first download has none of it), Vite serves the wasm under the pages' CSP
 * (a same-origin module worker may compile WebAssembly; the page may not), and
 * `window.ricochet.studentCode.compileCSharp` answers on Pong and Pool: a Unity answer compiles,
 * a missing `;` and an unsupported feature come back with Unity's wording, line and column;
 * `unityExport()` gives the four scripts with each tab's saved C# in place.
 *
 * One pool.html page takes the pool checks in order (and one pong.html page the Pong ones): each
 * check sets the code it needs, and those that need a first visit's storage clear it and reload
 * (`fresh`). A Share link is opened in a fresh browser context, where nothing is saved. The C#
 * translation itself (every construct, error wording, the same counts and hints as JavaScript)
 * is checked in node: tests/student/csharp/.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';
import { setCode } from './student-helpers';
import { snap } from './pool-helpers';
import { CORRECT, TWINS } from '../student/csharp/solutions';
import { SOLUTIONS } from '../student/solutions';

type Report = {
  passed: number;
  failed: number;
  error: string | null;
  outcome: string | null;
  cases: { name: string; ok: boolean; hint?: string | null; challenge?: boolean }[];
};
type Hook = {
  studentCode: {
    set(e: string, s: string, o?: { language?: string }): Promise<Report>;
    use(on: boolean): Promise<void>;
    unityExport(): Promise<{ name: string; text: string }[]>;
  };
};

const set = (page: Page, exercise: string, source: string, language?: string) =>
  setCode<Report>(page, exercise, source, language);

const failing = (r: Report) =>
  r.cases.filter((c) => !c.ok && !c.challenge).map((c) => `${c.name}: ${c.hint}`);

let browser: Browser;
let pool: OpenedPage;
let pong: OpenedPage;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const POOL = ['wallVector', 'normalVector', 'isColliding', 'response'] as const;

type Ws = {
  steps: number;
  code: string[] | null;
  ball: { position: { x: number; y: number }; velocity: { x: number; y: number } };
  lastBounce: { vf: { x: number; y: number } } | null;
};

/** Steps (paused) to `target`, in chunks the worker takes in a batch, waiting for each. */
async function stepTo(page: Page, target: number): Promise<Ws> {
  for (;;) {
    const s = await snap<Ws>(page);
    if (s.steps >= target) return s;
    const k = Math.min(60, target - s.steps);
    await page.evaluate((n) => window.ricochet!.step(n), k);
    await page.waitForFunction(
      (want) => (window.ricochet!.state() as { steps: number }).steps >= want,
      s.steps + k,
      { timeout: 20_000 },
    );
  }
}

// The worksheet scene shot at the wall's face, paused: it bounces at step 74 (dt 0.01).
const SHOT = 'pool.html?scene=worksheet&method=discrete&v=10,1&paused=1';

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

/** Records the requests for the compiler's worker and wasm into `into`, from now on. */
function recordCompiler(o: OpenedPage, into: string[]): void {
  o.page.on('request', (r) => {
    if (/\.wasm$|csharpCompiler/.test(new URL(r.url()).pathname)) into.push(r.url());
  });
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

/** The page as on a first visit (nothing saved but `saved`), the shot loaded again. */
async function fresh(page: Page, saved: Record<string, string> = {}): Promise<void> {
  await page.evaluate((entries) => {
    localStorage.clear();
    for (const [k, v] of Object.entries(entries)) localStorage.setItem(k, v);
  }, saved);
  await page.goto(pageUrl(inject('baseUrl'), SHOT));
  await waitForHook(page);
}

describe('C# on pool.html', () => {
  const wasm: string[] = [];
  beforeAll(async () => {
    pool = await openPage(browser, pageUrl(inject('baseUrl'), SHOT));
    recordCompiler(pool, wasm);
    await waitForHook(pool.page);
  });
  afterAll(async () => {
    await pool?.close();
  });

  // First, while nothing of the compiler is loaded.
  it('compiles C# in its worker, loaded only when asked; errors read as Unity’s', async () => {
    await compilesInItsWorker(pool, wasm);
  });

  it('window.ricochet.studentCode.unityExport() gives the four scripts, each tab’s saved C# in place, a JavaScript tab as a comment', async () => {
    const o = pool;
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

  it('Use my code: the four Unity scripts take the steps, through the bounce, as the built-in code (float aside)', async () => {
    const o = pool;
    const { page } = o;
    // The built-in code's run first (the page as first opened), then the same shot again.
    expect((await snap<Ws>(page)).steps).toBe(0);
    const want = await stepTo(page, 120);
    expect(want.lastBounce).not.toBeNull();
    await page.goto(pageUrl(inject('baseUrl'), SHOT));
    await waitForHook(page);
    for (const e of POOL) expect((await set(page, e, CORRECT[e], 'csharp')).outcome).toBe('pass');
    await page.getByRole('button', { name: 'Use my code' }).click();
    await expect.poll(() => snap<Ws>(page).then((s) => s.code)).toEqual([...POOL]);
    const got = await stepTo(page, 120);
    expect(got.steps).toBe(120);
    expect(got.lastBounce).not.toBeNull();
    const off = Math.hypot(
      got.ball.position.x - want.ball.position.x,
      got.ball.position.y - want.ball.position.y,
    );
    // C# computes in float: the same bounce, within float's round-off of the double run.
    expect(off).toBeLessThan(1e-4);
    expect(got.ball.velocity.x).toBeCloseTo(want.ball.velocity.x, 4);
    expect(got.ball.velocity.y).toBeCloseTo(want.ball.velocity.y, 4);
    expect(
      await page.evaluate(() =>
        (
          window.ricochet as unknown as { studentCode: { stepsRun(): number } }
        ).studentCode.stepsRun(),
      ),
    ).toBe(120);
    expect(o.problems()).toEqual([]);
  }, 180_000);

  it('each exercise: the same report as JavaScript; a mistake gets the JavaScript hint; errors read as Unity’s', async () => {
    const o = pool;
    const { page } = o;
    for (const e of POOL) {
      const js = await set(page, e, SOLUTIONS[e]);
      const cs = await set(page, e, CORRECT[e], 'csharp');
      expect(cs.error, e).toBeNull();
      expect(cs.outcome, e).toBe('pass');
      expect([cs.passed, cs.failed], e).toEqual([js.passed, js.failed]);
      expect(cs.cases.map((c) => [c.name, c.ok])).toEqual(js.cases.map((c) => [c.name, c.ok]));
    }
    // The tab is marked as passed, and its switch says C#.
    expect(await page.getByRole('tab', { name: /Response/ }).getAttribute('data-state')).toBe(
      'pass',
    );
    const csharp = page.getByRole('button', { name: 'C# (Unity)' });
    expect(await csharp.getAttribute('aria-pressed')).toBe('true');
    expect(await page.locator('.code-lang-file').textContent()).toBe('Table2D.cs');

    const twin = TWINS.find((t) => t.exercise === 'normalVector' && t.name === 'not normalised')!;
    const bad = await set(page, 'normalVector', twin.source, 'csharp');
    expect(bad.outcome).toBe('fail');
    expect(failing(bad)[0]).toMatch(/Not normalised/);
    await expect.poll(() => page.locator('.code-results').textContent()).toMatch(/Not normalised/);

    const syntax = await set(
      page,
      'wallVector',
      CORRECT.wallVector.replace('bottom.position;', 'bottom.position'),
      'csharp',
    );
    expect(syntax.outcome).toBe('syntax');
    expect(syntax.error).toMatch(/^Wall2D\.cs\(\d+,\d+\): error CS1002: ; expected/);
    expect(syntax.passed).toBe(0);
    expect(await page.getByRole('tab', { name: /^wallVec/ }).getAttribute('data-state')).toBe(
      'error',
    );
    await expect.poll(() => page.locator('.code-error').textContent()).toMatch(/CS1002/);

    const generic = await set(
      page,
      'response',
      `using System.Collections.Generic;\n${CORRECT.response.replace(
        'Vector2 vi = white_ball.Velocity;',
        'Vector2 vi = white_ball.Velocity;\n            List<Vector2> seen = new List<Vector2>();',
      )}`,
      'csharp',
    );
    expect(generic.outcome).toBe('syntax');
    expect(generic.error).toMatch(/not supported in these exercises: generics/);
    expect(o.problems()).toEqual([]);
  }, 180_000);

  it('Debug.Log shows in the Console under the results, with the script and line; the Report says C#', async () => {
    const o = pool;
    const { page } = o;
    const r = await set(page, 'response', CORRECT.response, 'csharp');
    expect(r.outcome).toBe('pass');
    const line = CORRECT.response.split('\n').findIndex((l) => l.includes('Debug.Log')) + 1;
    const console = page.locator('.code-console');
    await expect
      .poll(() => console.textContent())
      .toMatch(new RegExp(`^\\[Table2D\\.cs:${line}\\] Collision detected  ×\\d+$`));
    expect(await page.locator('.code-console-title').textContent()).toBe('Console');
    // The printable Report says the tab is C#, with its script, and prints the C# code.
    await page.getByRole('button', { name: 'Report', exact: true }).click();
    const report = page.locator('.code-report-host .code-report');
    await expect.poll(() => report.textContent()).toContain('In C#: Table2D.cs');
    expect(await report.textContent()).toContain('public class Table2D : MonoBehaviour');
    expect(o.problems()).toEqual([]);
  }, 120_000);

  it('Download for Unity: a zip and the four scripts with the code in place; a JavaScript tab is named', async () => {
    const o = pool;
    const { page } = o;
    await set(page, 'normalVector', CORRECT.normalVector, 'csharp');
    await set(page, 'response', CORRECT.response, 'csharp');
    await set(page, 'wallVector', SOLUTIONS.wallVector);
    const scripts = await page.evaluate(() =>
      (window.ricochet as unknown as Hook).studentCode.unityExport(),
    );
    expect(scripts.map((s) => s.name)).toEqual([
      'PongBall.cs',
      'Wall2D.cs',
      'Ball2D.cs',
      'Table2D.cs',
    ]);
    expect(scripts.find((s) => s.name === 'Table2D.cs')!.text).toBe(CORRECT.response);
    expect(scripts.find((s) => s.name === 'Wall2D.cs')!.text).toContain(
      'normalVec = Vector2.Perpendicular(wallVec).normalized;',
    );
    // The wallVec tab is JavaScript: carried as a comment to translate.
    expect(scripts.find((s) => s.name === 'Wall2D.cs')!.text).toContain('top.minus(bottom)');

    await page.getByRole('button', { name: 'Download for Unity' }).click();
    const zip = page.getByRole('link', { name: /Ricochet-Unity-scripts\.zip/ });
    await expect.poll(() => zip.count(), { timeout: 60_000 }).toBe(1);
    await expect
      .poll(() => page.locator('.code-notice').textContent())
      .toMatch(/carried as a comment to translate: wallVec\. Switch that tab to C#/);
    const [download] = await Promise.all([page.waitForEvent('download'), zip.click()]);
    expect(download.suggestedFilename()).toBe('Ricochet-Unity-scripts.zip');
    const bytes = await page.evaluate(async () => {
      const a = document.querySelector<HTMLAnchorElement>('.code-unity-files a')!;
      return [...new Uint8Array(await (await fetch(a.href)).arrayBuffer()).slice(0, 4)];
    });
    expect(bytes).toEqual([0x50, 0x4b, 0x03, 0x04]); // "PK\3\4": a zip
    for (const name of ['PongBall.cs', 'Wall2D.cs', 'Ball2D.cs', 'Table2D.cs'])
      expect(await page.getByRole('link', { name, exact: true }).count()).toBe(1);
    expect(o.problems()).toEqual([]);
  }, 180_000);

  it('Download .cs names the Unity script; Load of a .cs file makes the tab C#', async () => {
    const o = pool;
    const { page } = o;
    // The Response tab in JavaScript, as a first visit has it (its button says Load .ts).
    await set(page, 'response', SOLUTIONS.response);
    await set(page, 'isColliding', CORRECT.isColliding, 'csharp');
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download .cs', exact: true }).click(),
    ]);
    expect(download.suggestedFilename()).toBe('Ball2D.cs');
    await page.getByRole('tab', { name: /^Response/ }).click();
    expect(await page.getByRole('button', { name: 'Load .ts', exact: true }).count()).toBe(1);
    const [chooser] = await Promise.all([
      page.waitForEvent('filechooser'),
      page.getByRole('button', { name: 'Load .ts', exact: true }).click(),
    ]);
    await chooser.setFiles({
      name: 'Table2D.cs',
      mimeType: 'text/plain',
      buffer: Buffer.from(CORRECT.response),
    });
    await expect
      .poll(() => page.locator('#code-tab-worksheet-response .cm-content').textContent())
      .toContain('public class Table2D');
    expect(
      await page
        .getByRole('group', { name: 'Language of Response' })
        .getByRole('button', { name: 'C# (Unity)' })
        .getAttribute('aria-pressed'),
    ).toBe('true');
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await expect
      .poll(() => page.locator('.code-summary').textContent(), { timeout: 60_000 })
      .toMatch(/Response: \d+ of \d+ passed ✓/);
    expect(o.problems()).toEqual([]);
  }, 180_000);

  it('a Share link carries each tab’s language: opened, the C# tab is C# and passes on Run', async () => {
    const { page } = pool;
    expect((await set(page, 'response', CORRECT.response, 'csharp')).outcome).toBe('pass');
    await page.getByRole('button', { name: 'Share link' }).click();
    const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
    expect(url).toMatch(/#code=/);
    // Opened in a fresh browser, where nothing is saved: the language is the link's.
    const p = await openPage(browser, url);
    try {
      await waitForHook(p.page);
      await expect
        .poll(() => p.page.locator('.code-panel').textContent())
        .toMatch(/came from a link/);
      await p.page.getByRole('tab', { name: /^Response/ }).click();
      expect(
        await p.page
          .getByRole('group', { name: 'Language of Response' })
          .getByRole('button', { name: 'C# (Unity)' })
          .getAttribute('aria-pressed'),
      ).toBe('true');
      expect(
        await p.page.locator('#code-tab-worksheet-response .cm-content').textContent(),
      ).toContain('public class Table2D');
      await p.page.getByRole('button', { name: 'Run', exact: true }).click();
      await expect
        .poll(() => p.page.locator('.code-summary').textContent(), { timeout: 60_000 })
        .toMatch(/Response: \d+ of \d+ passed ✓/);

      // The student's own Response is JavaScript: the C# link opened again replaces neither
      // their code nor their language for good; Restore my code puts back both.
      const mine = '// my own JavaScript\n' + SOLUTIONS.response;
      await p.page.evaluate((source) => {
        localStorage.setItem('ricochet:code:response', JSON.stringify({ version: 1, source }));
        localStorage.setItem('ricochet:lang:response', 'javascript');
      }, mine);
      // The page drops the hash once open: the link is opened again, as a new load.
      await p.page.goto('about:blank');
      await p.page.goto(url);
      await waitForHook(p.page);
      const restore = p.page.getByRole('button', { name: 'Restore my code (Response)' });
      await restore.click();
      const group = p.page.getByRole('group', { name: 'Language of Response' });
      expect(
        await group.getByRole('button', { name: 'JavaScript' }).getAttribute('aria-pressed'),
      ).toBe('true');
      await expect
        .poll(() => p.page.locator('#code-tab-worksheet-response .cm-content').textContent())
        .toContain('// my own JavaScript');
      expect(
        await p.page.evaluate(() => [
          localStorage.getItem('ricochet:lang:response'),
          JSON.parse(localStorage.getItem('ricochet:code:response')!).source,
        ]),
      ).toEqual(['javascript', mine]);
      expect(p.problems()).toEqual([]);
    } finally {
      await p.close();
    }
  }, 180_000);

  it('JavaScript | C# per tab: the C# starter, remembered on reload, each language’s code kept', async () => {
    const o = pool;
    const { page } = o;
    await fresh(page);
    await page.getByRole('button', { name: 'Open the code editor' }).click();
    await page.getByRole('tab', { name: /^normalVec/ }).click();
    const group = page.getByRole('group', { name: 'Language of normalVec' });
    const js = group.getByRole('button', { name: 'JavaScript' });
    const cs = group.getByRole('button', { name: 'C# (Unity)' });
    expect(await js.getAttribute('aria-pressed')).toBe('true');
    const editor = page.locator('#code-tab-worksheet-normalVector .cm-content');
    await editor.click();
    await page.keyboard.press('Control+End');
    await page.keyboard.type('\n// my JavaScript note');
    await cs.click();
    await expect.poll(() => editor.textContent()).toContain('public class Wall2D : MonoBehaviour');
    expect(await cs.getAttribute('aria-pressed')).toBe('true');
    expect(await page.locator('.code-lang-file').textContent()).toBe('Wall2D.cs');
    expect(await page.getByRole('button', { name: 'Download .cs', exact: true }).count()).toBe(1);
    // C# highlighting was fetched and applied (CodeMirror's token spans in the C# mode).
    await expect.poll(() => editor.locator('span').count()).toBeGreaterThan(10);
    await page.reload();
    await waitForHook(page);
    await page.getByRole('button', { name: 'Open the code editor' }).click();
    await page.getByRole('tab', { name: /^normalVec/ }).click();
    expect(
      await page
        .getByRole('group', { name: 'Language of normalVec' })
        .getByRole('button', { name: 'C# (Unity)' })
        .getAttribute('aria-pressed'),
    ).toBe('true');
    await expect.poll(() => editor.textContent()).toContain('public class Wall2D');
    // The other tabs stayed JavaScript.
    await page.getByRole('tab', { name: /^wallVec/ }).click();
    expect(
      await page
        .getByRole('group', { name: 'Language of wallVec' })
        .getByRole('button', { name: 'JavaScript' })
        .getAttribute('aria-pressed'),
    ).toBe('true');
    // Back to JavaScript on normalVec: the student's JavaScript is where they left it.
    await page.getByRole('tab', { name: /^normalVec/ }).click();
    await page
      .getByRole('group', { name: 'Language of normalVec' })
      .getByRole('button', { name: 'JavaScript' })
      .click();
    await expect.poll(() => editor.textContent()).toContain('// my JavaScript note');
    expect(o.problems()).toEqual([]);
  }, 180_000);

  it('hostile: a corrupt saved language, an endless C# loop, a syntax error marked, both languages kept', async () => {
    const o = pool;
    const { page } = o;
    await fresh(page, { 'ricochet:lang:response': 'C♯ (typo)' });
    await page.getByRole('button', { name: 'Open the code editor' }).click();
    // The unknown language reads as JavaScript, and the panel says so, naming the value.
    await expect
      .poll(() => page.locator('.code-notice').textContent())
      .toContain('The saved language "C♯ (typo)" is not one this page knows');
    await page.getByRole('tab', { name: /^Response/ }).click();
    const group = page.getByRole('group', { name: 'Language of Response' });
    const js = group.getByRole('button', { name: 'JavaScript' });
    const cs = group.getByRole('button', { name: 'C# (Unity)' });
    expect(await js.getAttribute('aria-pressed')).toBe('true');

    // Both languages' code survives switching back and forth; Ctrl+Z after a switch never
    // brings the other language's text in (each language has its own undo history).
    const editor = page.locator('#code-tab-worksheet-response .cm-content');
    // What is saved is the truth (CodeMirror draws only the lines near the view).
    const saved = (key: string) => page.evaluate((k) => localStorage.getItem(k) ?? '', key);
    const JS_KEY = 'ricochet:code:response';
    const CS_KEY = 'ricochet:code:response:csharp';
    const atEnd = async () => {
      await editor.click();
      await page.keyboard.press('Control+End');
      return editor.textContent();
    };
    await atEnd();
    await page.keyboard.type('\n// js note');
    await cs.click();
    await expect.poll(() => editor.textContent()).toContain('public class Table2D');
    // The starter's lines to complete are marked.
    await expect
      .poll(() => editor.locator('.cm-todo').first().textContent())
      .toMatch(/^\/\/ TODO Question 5/);
    await atEnd();
    await page.keyboard.type('\n// cs note');
    await js.click();
    await expect.poll(atEnd).toContain('// js note');
    expect(await editor.textContent()).not.toContain('public class Table2D');
    await cs.click();
    await expect.poll(atEnd).toContain('// cs note');
    expect(await editor.textContent()).not.toContain('// js note');
    // Undo all the way in C#'s own history: the C# starter, never the JavaScript.
    for (let i = 0; i < 4; i++) await page.keyboard.press('Control+z');
    await expect.poll(() => saved(CS_KEY)).not.toContain('// cs note');
    expect(await saved(CS_KEY)).toContain('public class Table2D');
    expect(await saved(CS_KEY)).not.toContain('// js note');
    for (let i = 0; i < 4; i++) await page.keyboard.press('Control+y');
    await expect.poll(() => saved(CS_KEY)).toContain('// cs note');
    expect(await saved(JS_KEY)).toContain('// js note');
    expect(await saved(JS_KEY)).not.toContain('// cs note');

    // An endless loop in C# times out (the sandbox is stopped), never passes; the next
    // correct script passes in the fresh sandbox.
    const endless = CORRECT.isColliding.replace(
      'return d <= Radius;',
      'while (true) { d = d + 1f; }\n        return d <= Radius;',
    );
    const looped = await set(page, 'isColliding', endless, 'csharp');
    expect(looped.outcome).toBe('timeout');
    expect(looped.passed).toBe(0);
    expect(await page.getByRole('tab', { name: /^IsColliding/ }).getAttribute('data-state')).toBe(
      'error',
    );
    expect((await set(page, 'isColliding', CORRECT.isColliding, 'csharp')).outcome).toBe('pass');

    // A syntax error: Unity's file(line,col) wording, and that line marked in the editor
    // until the next edit.
    const broken = CORRECT.wallVector.replace('bottom.position;', 'bottom.position');
    const syntax = await set(page, 'wallVector', broken, 'csharp');
    const at = /^Wall2D\.cs\((\d+),(\d+)\): error CS1002: ; expected/.exec(syntax.error ?? '');
    expect(at, syntax.error ?? '').not.toBeNull();
    const line = Number(at![1]);
    expect(broken.split('\n')[line - 1]).toContain('bottom.position');
    const marked = page.locator('#code-tab-worksheet-wallVector .cm-error-line');
    await expect.poll(() => marked.count()).toBe(1);
    expect(await marked.getAttribute('title')).toMatch(/CS1002/);
    expect(
      await marked.evaluate(
        (el) =>
          [...el.parentElement!.children].filter((c) => c.matches('.cm-line')).indexOf(el) + 1,
      ),
    ).toBe(line);
    await page.locator('#code-tab-worksheet-wallVector .cm-content').click();
    await page.keyboard.type(' ');
    await expect.poll(() => marked.count()).toBe(0);

    // A wrong Unity answer: the failing case is drawn with its hint, as for JavaScript.
    const twin = TWINS.find((t) => t.exercise === 'normalVector' && t.name === 'not normalised')!;
    expect((await set(page, 'normalVector', twin.source, 'csharp')).outcome).toBe('fail');
    await expect.poll(() => page.locator('.code-results canvas').count()).toBeGreaterThan(0);

    // After a reload: Response is C# with its note, and its JavaScript is still there.
    await page.reload();
    await waitForHook(page);
    await page.getByRole('button', { name: 'Open the code editor' }).click();
    await page.getByRole('tab', { name: /^Response/ }).click();
    expect(await cs.getAttribute('aria-pressed')).toBe('true');
    await expect.poll(atEnd).toContain('// cs note');
    await js.click();
    await expect.poll(atEnd).toContain('// js note');
    // A reload may cut the favicon's request short; nothing else may go wrong.
    expect(o.problems()).toEqual([]);
  }, 180_000);

  // Last: it takes the page to the lab.
  it('measures the saved C# IsCollidingWith and Table2D on the single-ball scenes', async () => {
    const o = pool;
    const { page } = o;
    for (const e of ['isColliding', 'response'] as const)
      expect((await set(page, e, CORRECT[e], 'csharp')).outcome).toBe('pass');
    await page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
    await page.getByRole('button', { name: 'Measure your code' }).click();
    await expect
      .poll(() => page.locator('#your-code-title + p + button + p').textContent(), {
        timeout: 90_000,
      })
      .toMatch(/Measured 6 cases\./);
    const rows = await page
      .locator('#your-code-table tbody tr.your-code')
      .evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent ?? '')));
    expect(rows).toHaveLength(6);
    // The worksheet's discrete check, in float: fine at 30 r/s in the bounce house, through
    // the paper wall at 3000 r/s, as the JavaScript answer measures.
    const cell = (scene: RegExp, speed: string) =>
      rows.find((r) => scene.test(r[0]!) && r[1] === speed)!;
    expect(cell(/bounce/i, '30')[3]).toBe('none');
    expect(cell(/paper/i, '3000')[3]).toBe('tunnel');
    expect(o.problems()).toEqual([]);
  }, 180_000);
});

describe('C# on pong.html', () => {
  const wasm: string[] = [];
  beforeAll(async () => {
    pong = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
    recordCompiler(pong, wasm);
    await waitForHook(pong.page);
  });
  afterAll(async () => {
    await pong?.close();
  });

  // First, while nothing of the compiler is loaded.
  it('compiles C# in its worker, loaded only when asked; errors read as Unity’s', async () => {
    await compilesInItsWorker(pong, wasm);
  });

  it('boundary and update order: pass, fail with the hint, syntax error, unsupported; plays; a fault names the C# line', async () => {
    const o = pong;
    const { page } = o;
    const js = await set(page, 'boundary', SOLUTIONS.boundary);
    const cs = await set(page, 'boundary', CORRECT.boundary, 'csharp');
    expect(cs.outcome).toBe('pass');
    expect([cs.passed, cs.failed]).toEqual([js.passed, js.failed]);
    const order = await set(page, 'updateOrder', CORRECT.updateOrder, 'csharp');
    expect(order.outcome).toBe('pass');
    const swapped = TWINS.find((t) => t.exercise === 'updateOrder')!;
    const bad = await set(page, 'updateOrder', swapped.source, 'csharp');
    expect(bad.outcome).toBe('fail');
    expect(failing(bad)[0]).toMatch(/check after moving/i);
    const syntax = await set(
      page,
      'updateOrder',
      CORRECT.updateOrder.replace('MoveBall();', 'MoveBall()'),
      'csharp',
    );
    expect(syntax.error).toMatch(/^PongBall\.cs\(\d+,\d+\): error CS1002: ; expected/);
    const coroutine = await set(
      page,
      'boundary',
      CORRECT.boundary.replace(
        'void HandleBoundaryCollision()',
        'System.Collections.IEnumerator Wait() { yield return null; }\n\n    void HandleBoundaryCollision()',
      ),
      'csharp',
    );
    // A coroutine the exercise never runs is left out with a warning: the script still passes.
    expect(coroutine.outcome).toBe('pass');
    const yielded = await set(
      page,
      'boundary',
      CORRECT.boundary.replace(
        'transform.position = position;',
        'transform.position = position;\n        StartCoroutine(null);',
      ),
      'csharp',
    );
    expect(yielded.outcome).toBe('syntax');
    expect(yielded.error).toMatch(/not supported in these exercises/);

    // Use my code: the C# boundary plays Pong (the update order's syntax error is left out).
    expect((await set(page, 'updateOrder', CORRECT.updateOrder, 'csharp')).outcome).toBe('pass');
    expect((await set(page, 'boundary', CORRECT.boundary, 'csharp')).outcome).toBe('pass');
    await page.evaluate(() => (window.ricochet as unknown as Hook).studentCode.use(true));
    expect(await page.evaluate(() => (window.ricochet!.state() as { code: unknown }).code)).toEqual(
      ['boundary', 'updateOrder'],
    );
    const s0 = await page.evaluate(() => (window.ricochet!.state() as { steps: number }).steps);
    await page.waitForFunction(
      (s) => (window.ricochet!.state() as { steps: number }).steps > s + 240,
      s0,
      { timeout: 30_000 },
    );

    // A NullReferenceException once the ball is in the top half: the game pauses, naming the
    // C# line (the compiled JavaScript's line mapped back).
    const broken = CORRECT.boundary.replace(
      'Vector2 position = transform.position;',
      'Vector2 position = transform.position;\n        Transform nothing = null;\n        if (position.y > 0) position = nothing.position;',
    );
    const line = broken.split('\n').findIndex((l) => l.includes('nothing.position')) + 1;
    expect((await set(page, 'boundary', broken, 'csharp')).outcome).toBe('exception');
    await page.evaluate(() =>
      (window.ricochet as unknown as { start(m: string): void }).start('watch'),
    );
    await page.waitForFunction(() => window.ricochet!.paused, null, { timeout: 90_000 });
    await expect
      .poll(() => page.locator('.code-panel').textContent())
      .toMatch(
        new RegExp(
          `Your code stopped the game\\. handleBoundaryCollision\\(ball, bounds\\) \\(line ${line}\\): threw NullReferenceException`,
        ),
      );
    expect(o.problems()).toEqual([]);
  }, 240_000);

  it('Share link and Download for Unity on Pong: PongBall.cs carries the C# code', async () => {
    const o = pong;
    const { page } = o;
    expect((await set(page, 'boundary', CORRECT.boundary, 'csharp')).outcome).toBe('pass');
    const scripts = await page.evaluate(() =>
      (window.ricochet as unknown as Hook).studentCode.unityExport(),
    );
    const pongBall = scripts.find((s) => s.name === 'PongBall.cs')!.text;
    expect(pongBall).toContain('position.y = TopBoundary - Radius;');
    expect(pongBall).toContain('Velocity.y = -Mathf.Abs(Velocity.y);');
    await page.getByRole('button', { name: 'Download for Unity' }).click();
    await expect
      .poll(() => page.getByRole('link', { name: 'PongBall.cs', exact: true }).count(), {
        timeout: 60_000,
      })
      .toBe(1);
    await page.getByRole('button', { name: 'Share link' }).click();
    const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
    expect(o.problems()).toEqual([]);
    // Opened in a fresh browser, where nothing is saved: the language is the link's.
    const p = await openPage(browser, url);
    try {
      await waitForHook(p.page);
      await expect
        .poll(() => p.page.locator('.code-panel').textContent())
        .toMatch(/came from a link/);
      expect(
        await p.page
          .getByRole('group', { name: 'Language of Boundary' })
          .getByRole('button', { name: 'C# (Unity)' })
          .getAttribute('aria-pressed'),
      ).toBe('true');
      await p.page.getByRole('button', { name: 'Run', exact: true }).click();
      await expect
        .poll(() => p.page.locator('.code-summary').textContent(), { timeout: 60_000 })
        .toMatch(/Boundary: \d+ of \d+ passed ✓/);
      expect(p.problems()).toEqual([]);
    } finally {
      await p.close();
    }
  }, 180_000);
});
