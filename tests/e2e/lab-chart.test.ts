/**
 * The lab's cost-against-error chart read by a student: a plain-words reading above it, axes in
 * units a student knows (computer time in µs or ms per second of play, error in radii with an
 * "exact" end on the right), and a point that opens its case on the Pool page as a map cell does
 * (a click used to show only the tooltip). The points table has the same link per row.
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

describe('lab.html chart', () => {
  it('reads in plain words and a point opens its case on the Pool page', async () => {
    const opened = await openPage(
      browser,
      pageUrl(inject('baseUrl'), 'lab.html?scene=paper-wall&grid=scene&jobs=2'),
    );
    const { page } = opened;
    try {
      expect(await page.textContent('.chart-reading')).toMatch(/Right and low is good/);
      await page.click('#run');
      await page.waitForFunction(() => document.body.dataset.labState === 'done', null, {
        timeout: 150_000,
      });
      await page.waitForFunction(() => window.ricochetLab!.chart.pointCount > 0);
      const layout = (await page.evaluate(() => window.ricochetLab!.chart.layout()))!;
      // Every point knows its case: the same link its map cell has.
      const cells = await page.$$eval('#maps a[href]', (as) =>
        as.map((a) => a.getAttribute('href')),
      );
      expect(layout.points.length).toBeGreaterThan(0);
      for (const p of layout.points) expect(cells, p.method).toContain(p.href);
      // The points table links each row too.
      expect(await page.locator('#chart-table tbody a[href]').count()).toBe(layout.points.length);
      // Right is exact: the exact method's points sit right of the worksheet's discrete ones.
      const meanX = (m: string) => {
        const xs = layout.points.filter((p) => p.method === m).map((p) => p.x);
        return xs.reduce((a, b) => a + b, 0) / xs.length;
      };
      expect(meanX('swept')).toBeGreaterThan(meanX('discrete'));

      await page.locator('#chart').scrollIntoViewIfNeeded();
      const canvas = (await page.locator('#chart').boundingBox())!;
      const target = layout.points.find((p) => p.method === 'discrete') ?? layout.points[0]!;
      // (The page opened rewrites its own address afterwards: compare what was asked for.)
      const asked = page.waitForRequest(/pool\.html/);
      await page.mouse.click(canvas.x + target.x, canvas.y + target.y);
      expect(new URL((await asked).url()).search).toBe(new URL(target.href!, 'http://x/').search);
      await page.waitForFunction(() => window.ricochet !== undefined);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 200_000);
});
