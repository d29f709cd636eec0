/**
 * lab.html in real Chromium: the quick experiment runs in the Web Worker to completion, the
 * chart draws its points and the maps their cells, Cancel stops a long run part-way, and a map
 * cell links to pool.html with a case that parses and opens paused on that exact ball.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { parseWorksheetUrl } from '../../src/app/poolUrl';
import { buildScene } from '../../src/lab/scenes';
import { launchBrowser, openPage, pageUrl, waitForHook, type Browser } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

describe('lab.html', () => {
  it('runs the quick experiment in the worker and draws the chart and the maps', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'lab.html'));
    const { page } = opened;
    try {
      // Before a run the chart says so instead of showing an empty grid; after it, it does not.
      expect(await page.isVisible('#chart-empty')).toBe(true);
      await page.click('#run');
      await page.waitForFunction(() => document.body.dataset.labState === 'running');
      await page.waitForFunction(() => document.body.dataset.labState !== 'running', null, {
        timeout: 150_000,
      });
      expect(await page.evaluate(() => document.body.dataset.labState)).toBe('done');
      const bar = await page.evaluate(() => {
        const p = document.getElementById('progress') as HTMLProgressElement;
        return { value: p.value, max: p.max };
      });
      expect(bar.max).toBe(7 * 12 * 2); // quick grid: 7 scenes × 12 methods × 2 speeds × 1 dt
      expect(bar.value).toBe(bar.max);
      expect(await page.isVisible('#chart-empty')).toBe(false);

      // The chart: the swept series' colour (#06d6a0) is on the canvas.
      await page.selectOption('#scene', 'paper-wall');
      await page.waitForTimeout(300);
      const sweptPixels = await page.evaluate(() => {
        const c = document.getElementById('chart') as HTMLCanvasElement;
        const data = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (
            Math.abs(data[i]! - 6) < 12 &&
            Math.abs(data[i + 1]! - 214) < 12 &&
            Math.abs(data[i + 2]! - 160) < 12
          )
            n++;
        }
        return n;
      });
      expect(sweptPixels).toBeGreaterThan(20);

      // The maps: one per method, two cells each; discrete tunnels at speed, swept never fails.
      expect(await page.locator('table.map').count()).toBe(12);
      expect(await page.locator('table.map a.cell').count()).toBe(24);
      const failures = (m: string) =>
        page
          .locator(`table.map[data-method="${m}"] a.cell`)
          .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.failure));
      expect(await failures('discrete')).toContain('tunnel');
      expect(await failures('swept')).toEqual(['fine', 'fine']);

      // A cell's link opens that case, paused, in the pool debugger.
      const href = await page
        .locator('table.map[data-method="discrete"] a.cell[data-failure="tunnel"]')
        .first()
        .getAttribute('href');
      expect(href).toMatch(/^\.\/pool\.html\?scene=worksheet&/);
      const target = new URL(href!, page.url());
      const parsed = parseWorksheetUrl(target.search);
      expect(parsed.problems).toEqual([]);
      expect(parsed.spec.method).toBe('discrete');
      expect(parsed.spec.paused).toBe(true);
      expect(parsed.spec.walls.length + 1).toBe(buildScene('paper-wall', 0).walls.length);

      await page.goto(target.href);
      await waitForHook(page);
      const state = (await page.evaluate(() => window.ricochet!.state())) as {
        ball: { position: { x: number; y: number } };
      };
      expect(state.ball.position.x).toBeCloseTo(parsed.spec.ball.x, 9);
      expect(state.ball.position.y).toBeCloseTo(parsed.spec.ball.y, 9);
      expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('cancels a long run part-way and keeps the cases done so far', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'lab.html'));
    const { page } = opened;
    try {
      await page.selectOption('#grid', 'full');
      await page.click('#run');
      await page.waitForFunction(
        () => (document.getElementById('progress') as HTMLProgressElement).value >= 5,
        null,
        { timeout: 60_000 },
      );
      await page.click('#cancel');
      await page.waitForFunction(() => document.body.dataset.labState === 'cancelled', null, {
        timeout: 10_000,
      });
      const bar = await page.evaluate(() => {
        const p = document.getElementById('progress') as HTMLProgressElement;
        return { value: p.value, max: p.max };
      });
      expect(bar.value).toBeGreaterThanOrEqual(5);
      expect(bar.value).toBeLessThan(bar.max);
      // Nothing more arrives after the cancel.
      await page.waitForTimeout(1000);
      const later = await page.evaluate(
        () => (document.getElementById('progress') as HTMLProgressElement).value,
      );
      expect(later).toBe(bar.value);
      expect(await page.textContent('#progress-text')).toMatch(/Cancelled/);
      expect(await page.isEnabled('#run')).toBe(true);
      expect(await page.locator('table.map a.cell').count()).toBeGreaterThan(0);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
