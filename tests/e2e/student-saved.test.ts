/**
 * Saved work on pool.html in real Chromium: a link's code never replaces the student's own
 * without their say (Use my code refuses to play it before Run, their code is kept aside and
 * "Restore my code" brings it back, also after Run); two tabs of the same browser follow each
 * other's saves; a save the browser refuses is said at once; a source too big says the limit.
 * One pool.html page (and the pages it opens beside it, sharing its storage) takes the checks
 * in order.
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

let browser: Browser;
let opened: OpenedPage;
beforeAll(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pool.html'));
});
afterAll(async () => {
  await opened?.close();
  await browser?.close();
});

const MINE = 'function collisionResponse(vi, wall) {\n  return { x: -vi.x, y: -vi.y }; // mine\n}';
const LINKED = 'function collisionResponse(vi, wall) {\n  return vi; // from the link\n}';

const saved = (page: Page) =>
  page.evaluate(() => {
    const raw = localStorage.getItem('ricochet:code:response');
    return raw ? (JSON.parse(raw) as { source: string }).source : null;
  });

const shown = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const box = [...document.querySelectorAll<HTMLElement>('.code-editor')].find((b) => !b.hidden);
    return [...(box?.querySelectorAll('.cm-line') ?? [])].map((l) => l.textContent).join('\n');
  });

async function openPool(page: Page): Promise<void> {
  await waitForHook(page);
  await page.waitForFunction(() => 'studentCode' in (window.ricochet as object));
}

describe('saved work', () => {
  it("a link's code never replaces the student's own silently: Restore my code, before and after Run", async () => {
    const { page, context } = opened;
    await openPool(page);
    const linked = await context.newPage();
    try {
      await setCode(page, 'response', LINKED);
      await page.getByRole('button', { name: 'Share link' }).click();
      const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
      await setCode(page, 'response', MINE);
      expect(await saved(page)).toBe(MINE);

      await linked.goto(url);
      await openPool(linked);
      await expect
        .poll(() => linked.locator('.code-panel').textContent(), { timeout: 20_000 })
        .toMatch(/came from a link.*Your own code is kept/);
      await linked.getByRole('tab', { name: 'Response' }).click();
      expect(await shown(linked)).toBe(LINKED);
      // Use my code does not play (or save) code from a link before Run.
      await linked.getByRole('button', { name: 'Use my code' }).click();
      await expect
        .poll(() => linked.locator('.code-status').textContent())
        .toMatch(/has not run yet: press Run first/);
      expect(await saved(linked)).toBe(MINE);
      // Run saves the link's code; the student's own is still one button away.
      await linked.getByRole('button', { name: 'Run', exact: true }).click();
      await expect.poll(() => saved(linked), { timeout: 30_000 }).toBe(LINKED);
      await linked.getByRole('button', { name: 'Restore my code (Response)' }).click();
      await expect.poll(() => shown(linked)).toBe(MINE);
      await expect.poll(() => saved(linked)).toBe(MINE);
      expect(opened.problems()).toEqual([]);
    } finally {
      await linked.close();
    }
  }, 180_000);

  it('two tabs on the same exercise follow each other’s saves', async () => {
    const { page, context } = opened;
    await openPool(page);
    const other = await context.newPage();
    try {
      await setCode(page, 'response', MINE);
      await other.goto(pageUrl(inject('baseUrl'), 'pool.html'));
      await openPool(other);
      await other.getByRole('button', { name: 'Open the code editor' }).click();
      await other.getByRole('tab', { name: 'Response' }).click();
      await expect.poll(() => shown(other)).toBe(MINE);
      // An edit in the first tab shows in the second at once, and says so.
      await setCode(page, 'response', LINKED);
      await expect.poll(() => shown(other), { timeout: 10_000 }).toBe(LINKED);
      expect(await other.locator('.code-status').textContent()).toMatch(
        /Response was changed in another tab/,
      );
      expect(opened.problems()).toEqual([]);
    } finally {
      await other.close();
    }
  }, 120_000);

  it('a 1 MB source is refused with the limit, not run (the link case: tests/student/store.test.ts)', async () => {
    const { page } = opened;
    await openPool(page);
    const r = (await setCode(page, 'response', `${'// pad\n'.repeat(150_000)}${MINE}`)) as {
      error: string;
    };
    expect(r.error).toMatch(
      /is 1\d{3} KB long; the limit is 100 KB per exercise, so it was not run/,
    );
    expect(opened.problems()).toEqual([]);
  }, 120_000);

  it('a save the browser refuses is said at once', async () => {
    // Last: the page's storage refuses code from here on (the tabs beside it are closed).
    const { page } = opened;
    await openPool(page);
    await page.evaluate(() => {
      const real = Storage.prototype.setItem;
      Storage.prototype.setItem = function (key: string, value: string) {
        if (key.startsWith('ricochet:code:')) {
          throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
        }
        return real.call(this, key, value);
      };
    });
    await setCode(page, 'response', MINE);
    await expect
      .poll(() => page.locator('.code-notice').textContent())
      .toMatch(/Your code is not being saved: .*QuotaExceededError.*Download \.ts/);
    expect(opened.problems()).toEqual([]);
  }, 120_000);
});
