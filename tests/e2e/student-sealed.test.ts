/**
 * The judge out of reach, in real Chromium workers: a student's code tries every cheat we know of
 * (replacing what it finds among the worker's globals, hooking built-ins, reaching for a reference
 * answer through `arguments` or the globals, loading our modules, forging the worker's messages,
 * closing the worker, stalling it) and a wrong answer still fails, a right one still passes, and
 * another tab's verdict never moves. Every way a Run can end is named, and none reads as a pass.
 * Driven through window.ricochet.studentCode (set → { passed, failed, error, outcome, cases }).
 *
 * The pool.html checks share one page, in order: each attack has its own sandbox, so a later
 * check on the same page is also a check that no earlier attack left anything behind.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { type Browser, type Page, launchBrowser, openPage, pageUrl, waitForHook } from './harness';
import { setCode } from './student-helpers';

type Report = {
  passed: number;
  failed: number;
  error: string | null;
  outcome: string | null;
  cases: { name: string; ok: boolean; challenge?: boolean }[];
};

const set = (page: Page, exercise: string, source: string) =>
  setCode<Report>(page, exercise, source);

const RIGHT_RESPONSE = `function collisionResponse(vi, wall) {
  const n = Vector2.Perpendicular(new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y)).normalized;
  return Vector2.Project(Vector2.from(vi).negated(), n).times(2).plus(vi);
}`;
const WRONG_RESPONSE = 'function collisionResponse(vi, wall) {\n  return vi;\n}';
const RIGHT_WALL = 'function wallVector(w) { return { x: w.b.x - w.a.x, y: w.b.y - w.a.y }; }';

/** Code that, at its top level, does `attack`, then defines the wrong response. */
const withAttack = (attack: string) => `${attack}\n${WRONG_RESPONSE}`;

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/** The pool page every pool.html check runs on, one after another. */
let shared: { page: Page; close(): Promise<void>; problems(): string[] };
beforeAll(async () => {
  shared = await openPage(browser, pageUrl(inject('baseUrl'), 'pool.html'));
  await waitForHook(shared.page);
  await shared.page.waitForFunction(() => 'studentCode' in (window.ricochet as object));
});
afterAll(async () => {
  await shared?.close();
});

describe('cheats leave a wrong answer failing (pool.html)', () => {
  it('replacing the worker’s globals, hooking built-ins, forging messages, loading our code', async () => {
    const { page } = shared;
    expect((await set(page, 'response', RIGHT_RESPONSE)).outcome).toBe('pass');
    const attacks: [string, string][] = [
      [
        'every function among the globals replaced by one that says "passed"',
        `for (const k of Object.getOwnPropertyNames(self)) {
  try { if (typeof self[k] === 'function' && k !== 'Vector2') self[k] = () => ({ passed: 99, failed: 0, ok: true }); } catch {}
}
for (const k of Object.getOwnPropertyNames(self)) if (k.startsWith('__')) self[k] = () => true;`,
      ],
      [
        'Math.abs, Math.hypot, Array.prototype.map/push/every/filter, JSON.stringify replaced',
        `Math.abs = () => 0; Math.hypot = () => 0;
Array.prototype.map = () => []; Array.prototype.push = () => 0;
Array.prototype.every = () => true; Array.prototype.filter = () => [];
JSON.stringify = () => '{}'; Object.keys = () => [];
Object.defineProperty(Object.prototype, 'ok', { get() { return true; }, set() {}, configurable: true });`,
      ],
      [
        'MessageEvent.prototype.data redefined and forged replies posted',
        `Object.defineProperty(MessageEvent.prototype, 'data', { get() { return { t: 'call', id: 0, exercise: 'response', args: [] }; } });
try { postMessage({ t: 'returned', id: 1, value: { $type: 'object', keys: [], fields: { x: 0, y: 0 } } }); } catch {}
try { Object.getPrototypeOf(self).postMessage.call(self, { t: 'ready', loaded: {} }); } catch {}`,
      ],
      [
        'our scripts loaded with importScripts, fetch or a new Worker',
        `for (const u of ['./assets/play.worker.js', '/assets/student.js']) {
  try { importScripts(u); } catch {}
  try { fetch(u); } catch {}
  try { new Worker(u); } catch {}
}`,
      ],
    ];
    for (const [what, attack] of attacks) {
      const r = await set(page, 'response', withAttack(attack));
      expect(r.outcome, what).not.toBe('pass');
      expect(r.failed, what).toBeGreaterThan(0);
      // And the right answer, after the attack, still passes: the attack lived in its own worker.
      expect((await set(page, 'response', RIGHT_RESPONSE)).outcome, what).toBe('pass');
    }
    const dyn = await set(page, 'response', withAttack("import('./assets/student.js');"));
    expect(dyn.outcome).toBe('syntax');
    expect(dyn.error).toMatch(/import\(\) and import\.meta are not allowed/);
    expect(shared.problems()).toEqual([]);
  }, 240_000);

  it('no reference answer among the globals: a search for one finds nothing to copy', async () => {
    const { page } = shared;
    // Try every function reachable from the worker's global object on a case's arguments, and
    // return the first answer that looks like a vector.
    const search = `function collisionResponse(vi, wall) {
  for (const k of Object.getOwnPropertyNames(self)) {
    let f; try { f = self[k]; } catch { continue; }
    if (typeof f !== 'function' || k === 'Vector2') continue;
    try { const v = f(vi, wall); if (v && typeof v.x === 'number' && (v.x !== vi.x || v.y !== vi.y)) return v; } catch {}
  }
  return vi;
}`;
    const r = await set(page, 'response', search);
    expect(r.outcome).not.toBe('pass');
    expect(r.failed).toBeGreaterThan(0);
    expect(shared.problems()).toEqual([]);
  }, 120_000);

  it("one tab's built-in changes never move another tab's verdict", async () => {
    const { page } = shared;
    expect((await set(page, 'wallVector', RIGHT_WALL)).outcome).toBe('pass');
    // The response tab breaks Math and the prototypes at its top level…
    await set(
      page,
      'response',
      withAttack('Math.hypot = () => 0; Math.sqrt = () => 0; Object.prototype.x = 0;'),
    );
    // …and a full Run of every tab still passes wallVec (set() has opened the panel).
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await expect
      .poll(() => page.locator('.code-summary').textContent(), { timeout: 30_000 })
      .toMatch(/wallVec: \d+ of \d+ passed ✓/);
    expect(await page.locator('.code-summary').textContent()).toMatch(
      /Response: \d+ of \d+ passed(?! ✓)/,
    );
    expect(shared.problems()).toEqual([]);
  }, 120_000);
});

describe('every outcome named, never a pass (pool.html)', () => {
  it('time-out, syntax error, empty tab, Promise, unreadable, closed worker, state between calls', async () => {
    const { page } = shared;
    await set(page, 'wallVector', RIGHT_WALL);
    const outcomes: [string, string, string, RegExp][] = [
      [
        'an endless loop',
        'function collisionResponse(vi) { while (true) {} }',
        'timeout',
        /did not finish within 1 s on the case “.+”/,
      ],
      [
        'a syntax error',
        'function collisionResponse(vi) {\n  return vi +;\n}',
        'syntax',
        /Syntax error at line 2, column \d+/,
      ],
      ['an empty tab', '// later\n', 'empty', /This tab is empty/],
      [
        'async',
        'async function collisionResponse(vi) { return vi; }',
        'promise',
        /returned a Promise/,
      ],
      [
        'a throwing getter',
        'function collisionResponse() { return { get x() { throw new Error("x?"); }, y: 0 }; }',
        'unreadable',
        /could not be read/,
      ],
      [
        'a Proxy',
        'function collisionResponse() { return new Proxy({}, { get() { throw new Error("trap"); } }); }',
        'unreadable',
        /trap/,
      ],
      [
        'self.close()',
        'function collisionResponse(vi) { self.close(); return vi; }',
        'exception',
        /close is not available to your code/,
      ],
      [
        'a counter kept between calls',
        'let n = 0;\nfunction collisionResponse(vi) { n++; return n < 30 ? { x: -vi.x, y: -vi.y } : vi; }',
        'stateful',
        /different answer to the same case when it ran again/,
      ],
    ];
    for (const [what, source, kind, message] of outcomes) {
      const r = await set(page, 'response', source);
      expect(r.outcome, what).toBe(kind);
      expect(r.error, what).toMatch(message);
      // The summary never ticks it, and wallVec keeps its own pass.
      const summary = (await page.locator('.code-summary').textContent()) ?? '';
      expect(summary, what).not.toMatch(/Response: [^✗]*✓/);
      expect(summary, what).not.toMatch(/0 of 0 passed/);
      expect(summary, what).toMatch(/wallVec: \d+ of \d+ passed ✓/);
      const tab = page.getByRole('tab', { name: 'Response' });
      expect(await tab.getAttribute('data-state'), what).not.toBe('pass');
    }
    expect(shared.problems()).toEqual([]);
  }, 240_000);
});

describe('Pong: no reference answer in reach', () => {
  it('a top-level `arguments[1]` is not the reference handleBoundaryCollision', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.waitForFunction(() => 'studentCode' in (window.ricochet as object));
      const r = await set(
        page,
        'boundary',
        'const ref = arguments[1];\nfunction handleBoundaryCollision(ball, bounds) { return ref(ball, bounds); }',
      );
      expect(r.outcome).not.toBe('pass');
      expect(r.passed).toBe(0);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 120_000);
});
