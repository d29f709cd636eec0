/**
 * The lab's "Measure your code" against hostile code, in real Chromium: code far too slow on some
 * cells gets a "too slow" row for each of them (the sandbox's watchdog stops it) and the other
 * cells are still measured; code that throws on some cells marks only those; and replacing
 * performance.now in the student's realm does not change the cost the page measures (the page
 * times it with its own clock). Every cell too slow, each in a fresh sandbox:
 * tests/app/lab/yourCodeRun.test.ts. One page runs both measurements, one after the other.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  launchBrowser,
  openPage,
  pageUrl,
} from './harness';
import { IS_COLLIDING, RESPONSE, saveOnPool } from './student-helpers';

let browser: Browser;
let opened: OpenedPage;
beforeAll(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
});
afterAll(async () => {
  await opened?.close();
  await browser?.close();
});

/** Measures and returns the "your code" rows' cells' text. */
async function measure(page: Page): Promise<string[][]> {
  await page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
  await page.getByRole('button', { name: 'Measure your code' }).click();
  await expect
    .poll(() => page.locator('#your-code-title + p + button + p').textContent(), {
      timeout: 120_000,
    })
    .toMatch(/^Measured /);
  return page.$$eval('#your-code-table tr.your-code', (rows) =>
    rows.map((r) => [...r.children].map((c) => c.textContent ?? '')),
  );
}

/** A fast ball: the 3000 r/s cells (the others are 30 r/s). */
const FAST = 'Math.hypot(ball.velocity.x, ball.velocity.y) > 100';

describe('Measure your code, hostile', () => {
  it('code far too slow on the fast cells: each of them a "too slow" row, the others measured, and the page carries on', async () => {
    const { page } = opened;
    // Right answers, but on a fast ball each call spins for 20 ms: a run of that cell takes
    // seconds, past the 2 s a cell may take.
    const slow = IS_COLLIDING.replace(
      '{\n',
      `{\n  if (${FAST}) { const until = Date.now() + 20; while (Date.now() < until) {} }\n`,
    );
    await saveOnPool(page, slow, RESPONSE);
    const rows = await measure(page);
    expect(rows).toHaveLength(6);
    for (const r of rows) {
      const line = r.join(' ');
      if (r[1] === '3000')
        expect(line).toMatch(/Too slow: one run of this case .* took more than 2 s/);
      else {
        expect(line).not.toMatch(/Too slow/);
        expect(r.at(-1), line).toMatch(/^\d+(\.\d+)? (µs|ms)$/);
      }
    }
    expect(await page.getByRole('button', { name: 'Measure your code' }).isEnabled()).toBe(true);
    expect(opened.problems()).toEqual([]);
  }, 240_000);

  it('a throw on the fast cells marks those cells; the others are measured, at a cost the student’s performance.now = () => 0 does not change', async () => {
    const { page } = opened;
    // Throws only when the ball is fast (the 3000 r/s cells); the clocks the student's code can
    // reach are replaced at its top level.
    const picky = RESPONSE.replace(
      '{\n',
      '{\n  if (Math.hypot(vi.x, vi.y) > 100) throw new RangeError("too fast for me");\n',
    );
    await saveOnPool(
      page,
      `performance.now = () => 0; Date.now = () => 0;\n${IS_COLLIDING}`,
      picky,
    );
    const rows = await measure(page);
    expect(rows).toHaveLength(6);
    const thrown = rows.filter((r) =>
      /threw RangeError: too fast for me at step \d+/.test(r.join(' ')),
    );
    expect(thrown.length).toBeGreaterThan(0);
    expect(thrown.length).toBeLessThan(6);
    const slow = rows.filter((r) => r[1] === '30');
    expect(slow).toHaveLength(3);
    for (const r of slow) {
      expect(r.join(' ')).not.toMatch(/threw/);
      const cost = r.at(-1) ?? '';
      expect(cost, r.join(' | ')).toMatch(/^\d+(\.\d+)? (µs|ms)$/);
      expect(cost).not.toMatch(/^0(\.0+)? /);
    }
    expect(opened.problems()).toEqual([]);
  }, 240_000);
});
