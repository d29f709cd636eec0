/**
 * "Your code" on pong.html in real Chromium, with hostile inputs: each gives a clear message and
 * the page keeps running (the loop's ticks keep rising, the page's DOM is untouched, no page
 * error). Student code runs only in the code worker; these tests drive it through
 * window.ricochet.studentCode. Timings are printed, never asserted (the machine is shared).
 * One pong.html page takes the checks in order; a Share link opens in a fresh browser context.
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
import { printStepsPerSecond, setCode } from './student-helpers';

type Report = {
  passed: number;
  failed: number;
  error: string | null;
  cases: { name: string; ok: boolean }[];
};

const set = (page: Page, exercise: string, source: string) =>
  setCode<Report>(page, exercise, source);

const GOOD = `function handleBoundaryCollision(ball, bounds) {
  const position = { x: ball.position.x, y: ball.position.y };
  const velocity = { x: ball.velocity.x, y: ball.velocity.y };
  if (position.y + ball.radius >= bounds.max.y) {
    position.y = bounds.max.y - ball.radius;
    velocity.y = -velocity.y;
  } else if (position.y - ball.radius <= bounds.min.y) {
    position.y = bounds.min.y + ball.radius;
    velocity.y = -velocity.y;
  }
  return { position, velocity };
}`;

const body = (lines: string) => `function handleBoundaryCollision(ball, bounds) {\n${lines}\n}`;

const ticks = (page: Page): Promise<number> => page.evaluate(() => window.ricochet!.ticks ?? 0);

/** The page is alive: its loop ticks on, and the game's own DOM is still there. */
async function stillRunning(page: Page): Promise<void> {
  const t0 = await ticks(page);
  await page.waitForFunction((t) => (window.ricochet!.ticks ?? 0) > t + 5, t0, { timeout: 10_000 });
  expect(await page.evaluate(() => document.getElementById('canvas') !== null)).toBe(true);
}

let browser: Browser;
let pong: OpenedPage;
beforeAll(async () => {
  browser = await launchBrowser();
  pong = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
  await waitForHook(pong.page);
  await pong.page.waitForFunction(() => 'studentCode' in (window.ricochet as object));
});
afterAll(async () => {
  await pong?.close();
  await browser?.close();
});

describe('student code on pong.html', () => {
  it('checks a right answer, then each hostile input gives a clear message and the page keeps running', async () => {
    const opened = pong;
    const { page } = opened;

    const good = await set(page, 'boundary', GOOD);
    expect(good.error).toBeNull();
    expect(good.failed).toBe(0);
    expect(good.passed).toBeGreaterThan(10);

    const hostile: [string, string, RegExp][] = [
      [
        'while (true) {}',
        body('  while (true) {}'),
        /did not finish within 1 s on the case “.+” \(an endless loop\?\), so it was stopped/,
      ],
      [
        'throw',
        body('  throw new Error("nope");'),
        /threw Error: nope at line 2, on the case “.+”/,
      ],
      ['a syntax error', body('  return ball +;'), /Syntax error at line 2, column 16/],
      [
        'a duplicate declaration (only the browser sees it)',
        body('  let x = 1;\n  let x = 2;\n  return ball;'),
        // Chromium gives a worker's parse error no line under the test server (it does under a
        // plain static server); the runner then names the exercise by loading each alone.
        /already been declared at line 3|could not parse this code/,
      ],
      [
        'NaN',
        body('  return { position: { x: NaN, y: 0 }, velocity: ball.velocity };'),
        /result\.position\.x is NaN/,
      ],
      ['a string', body('  return "up";'), /result is a string \("up"\)/],
      ['nothing', body('  ball.position.y = 0;'), /result is nothing \(undefined\)/],
      [
        'document.body.innerHTML',
        body('  document.body.innerHTML = "";\n  return ball;'),
        /document does not exist here: your code runs in a worker/,
      ],
      [
        'fetch to another origin',
        body('  fetch("https://example.com/steal?" + 1);\n  return ball;'),
        /fetch is not available to your code/,
      ],
      [
        'importScripts',
        body('  importScripts("https://example.com/x.js");\n  return ball;'),
        /importScripts is not available/,
      ],
      [
        'self.postMessage',
        body('  self.postMessage({ type: "checked", id: 1, reports: [] });\n  return ball;'),
        /postMessage is not available/,
      ],
      [
        'a 1 MB source',
        `${'// padding\n'.repeat(95_000)}${GOOD}`,
        /is 1045 KB long; the limit is 100 KB per exercise, so it was not run/,
      ],
    ];
    for (const [what, source, message] of hostile) {
      const t0 = Date.now();
      const r = await set(page, 'boundary', source);
      console.log(`${what}: ${Date.now() - t0} ms: ${r.error}`);
      expect(r.error, what).toMatch(message);
      await stillRunning(page);
    }
    // After all that, a right answer works again in the restarted worker.
    expect((await set(page, 'boundary', GOOD)).failed).toBe(0);
    expect(opened.problems()).toEqual([]);
  }, 240_000);

  it('code from a link is shown and runs only when Run is pressed', async () => {
    const first = pong.page;
    // Make the link through the panel's own Share button (the checks before opened the panel).
    await first.getByRole('tab', { name: 'Boundary' }).click();
    await set(first, 'boundary', body('  while (true) {}'));
    await first.getByRole('button', { name: 'Share link' }).click();
    const url = await first.getByRole('textbox', { name: 'Share link' }).inputValue();
    expect(url).toMatch(/#code=/);
    expect(pong.problems()).toEqual([]);

    const opened = await openPage(browser, url);
    const { page } = opened;
    await waitForHook(page);
    await expect
      .poll(() => page.locator('.code-panel').textContent())
      .toMatch(/came from a link.*runs only when you press Run/);
    // Shown in the editor, not run: the page ticks on and nothing was checked.
    expect(await page.locator('.cm-content').first().textContent()).toContain('while (true) {}');
    await stillRunning(page);
    expect(await page.locator('.code-summary').textContent()).toMatch(/not run/);
    // Run: the endless loop is stopped after 1 s with a message, and the page keeps running.
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await expect
      .poll(() => page.locator('.code-panel').textContent(), { timeout: 20_000 })
      .toMatch(/did not finish within 1 s/);
    await stillRunning(page);
    expect(opened.problems()).toEqual([]);
    await opened.close();
  }, 120_000);

  it("plays Pong on the student's boundary, and a NaN mid-game pauses it with a notice naming the function", async () => {
    const opened = pong;
    const { page } = opened;
    await set(page, 'boundary', GOOD);
    await page.evaluate(() =>
      (
        window.ricochet as unknown as { studentCode: { use(on: boolean): Promise<void> } }
      ).studentCode.use(true),
    );
    expect(await page.evaluate(() => (window.ricochet!.state() as { code: unknown }).code)).toEqual(
      ['boundary', 'updateOrder'],
    );
    // The worker steps the game: the simulated steps keep pace with the page's 120 Hz loop.
    await printStepsPerSecond(page, 'student Pong', 240, 120, 20_000);

    // NaN once the ball is in the top half: the game pauses with the function's name.
    await set(
      page,
      'boundary',
      body(
        '  if (ball.position.y > 0) return { position: { x: NaN, y: 0 }, velocity: ball.velocity };\n  return { position: ball.position, velocity: ball.velocity };',
      ),
    );
    await page.evaluate(() =>
      (window.ricochet as unknown as { start(m: string): void }).start('watch'),
    );
    await page.waitForFunction(() => window.ricochet!.paused, null, { timeout: 90_000 });
    await expect
      .poll(() => page.locator('.code-panel').textContent())
      .toMatch(
        /Your code stopped the game\. handleBoundaryCollision\(ball, bounds\): handleBoundaryCollision's result\.position\.x is NaN — called with \{"ball"/,
      );
    // The built-in code at once.
    await page.getByRole('button', { name: 'Use the built-in code' }).click();
    expect(
      await page.evaluate(() => (window.ricochet!.state() as { code: unknown }).code),
    ).toBeNull();
    await page.evaluate(() => window.ricochet!.resume());
    await stillRunning(page);
    expect(opened.problems()).toEqual([]);
  }, 180_000);
});
