/**
 * teacher.html's layout: the step-link table used to break every link over two lines at
 * 1024×768 ("pool.html?" / "guide=q4a"), and with links kept whole the table widened the page
 * beyond an 800 px tablet and off the printed sheet; the phone header split the back link and the
 * title onto two rows. Links are now whole on wide screens, wrap rather than widen the page
 * below 901 px and on paper, and the phone header is one row.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { type Browser, launchBrowser, openPage, pageUrl } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const url = () => pageUrl(inject('baseUrl'), 'teacher.html');

describe('teacher.html links', () => {
  it("the lesson's Reflection opens the lab on the paper wall, ready to run", async () => {
    const o = await openPage(browser, url());
    try {
      const item = o.page.locator('li', { hasText: 'Reflection.' });
      await item.getByRole('link', { name: 'Lab' }).click();
      await o.page.waitForURL(/lab\.html/);
      await expect.poll(() => o.page.locator('#scene').inputValue()).toBe('paper-wall');
      expect(await o.page.locator('#grid').inputValue()).toBe('scene');
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('teacher.html layout', () => {
  it.each([
    [1280, 720],
    [1024, 768],
  ])('%i×%i: every step link on one line, nothing wider than the screen', async (w, h) => {
    const o = await openPage(browser, url(), { viewport: { width: w, height: h } });
    try {
      await expect.poll(() => o.page.locator('#step-links a').count()).toBe(15);
      const r = await o.page.evaluate(() => ({
        scroll: document.documentElement.scrollWidth,
        lines: [...document.querySelectorAll('#step-links a')].map(
          (a) => a.getClientRects().length,
        ),
      }));
      expect(r.scroll).toBeLessThanOrEqual(w);
      expect(
        r.lines.every((n) => n === 1),
        JSON.stringify(r.lines),
      ).toBe(true);
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('800 px wide and printed: the links wrap instead of widening the page', async () => {
    const o = await openPage(browser, url(), { viewport: { width: 800, height: 1000 } });
    try {
      await expect.poll(() => o.page.locator('#step-links a').count()).toBe(15);
      const width = () => o.page.evaluate(() => document.documentElement.scrollWidth);
      expect(await width()).toBeLessThanOrEqual(800);
      await o.page.setViewportSize({ width: 700, height: 1000 }); // about an A4 sheet's width
      await o.page.emulateMedia({ media: 'print' });
      expect(await width()).toBeLessThanOrEqual(700);
    } finally {
      await o.close();
    }
  });

  it('390×844: the back link and the title share one row', async () => {
    const o = await openPage(browser, url(), { viewport: { width: 390, height: 844 } });
    try {
      const [back, title] = await Promise.all(
        ['.page-header .back-link', '.page-header h1'].map((s) =>
          o.page.locator(s).evaluate((e) => e.getBoundingClientRect().toJSON() as DOMRect),
        ),
      );
      expect(Math.abs(back!.y + back!.height / 2 - (title!.y + title!.height / 2))).toBeLessThan(6);
      expect(await o.page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(
        390,
      );
    } finally {
      await o.close();
    }
  });
});
