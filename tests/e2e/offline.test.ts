/**
 * Works offline in class: after one visit, each page runs with no network. In Chromium, with
 * service workers allowed: visit a page, wait until src/app/offline.ts reports the site cached
 * ("available offline" on screen), go offline (context.setOffline), reload, and check the page
 * runs: every page from the server root; from the deep sub-path a class host uses, Pong and the
 * index (the worker's scope and cache follow the folder the site is served from).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
  type Browser,
  type OpenedPage,
  type Page,
} from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/** What "the page runs" means for each page, checked after an offline reload. */
const RUNS: Record<string, (page: Page) => Promise<void>> = {
  'pong.html': async (page) => {
    await waitForHook(page);
    const before = await page.evaluate(() => (window.ricochet!.state() as { steps: number }).steps);
    await expect
      .poll(() => page.evaluate(() => (window.ricochet!.state() as { steps: number }).steps))
      .toBeGreaterThan(before);
  },
  'pool.html': async (page) => {
    await waitForHook(page);
    expect(await page.evaluate(() => window.ricochet!.scene)).toMatch(/worksheet|pool/);
    await page.evaluate(() => window.ricochet!.step(5));
  },
  'lab.html': async (page) => {
    await expect.poll(() => page.locator('canvas').count()).toBeGreaterThan(0);
  },
  'findings.html': async (page) => {
    await expect.poll(() => page.locator('h1, h2').count()).toBeGreaterThan(0);
  },
  'teacher.html': async (page) => {
    await expect
      .poll(() => page.locator('#step-links a[href*="guide="]').count())
      .toBeGreaterThan(0);
  },
  'index.html': async (page) => {
    await expect.poll(() => page.locator('a[href*="pong.html"]').count()).toBeGreaterThan(0);
  },
};

/**
 * Visits pong.html from `base` with service workers allowed and waits until the site is cached
 * and the page says so; checks the worker's scope is `base` itself.
 */
async function visitOnce(base: string): Promise<OpenedPage> {
  const opened = await openPage(browser, pageUrl(base, 'pong.html'), { serviceWorkers: 'allow' });
  const { page } = opened;
  // The first visit installs the worker, which caches the whole site, and says so.
  await expect
    .poll(() => page.evaluate(() => document.documentElement.dataset.offline), {
      timeout: 30_000,
    })
    .toBe('ready');
  await expect
    .poll(() => page.locator('.notice').allTextContents())
    .toContainEqual(expect.stringMatching(/available offline on this device/));
  const scope = await page.evaluate(async () => (await navigator.serviceWorker.ready).scope);
  expect(scope).toBe(base); // from the sub-path: the sub-path, not the server root
  return opened;
}

describe('offline, served from the deep sub-path', () => {
  // The smoke test of the sub-path: the worker's scope and cache follow the folder the site is
  // in. That every page runs offline is checked from the server root, below.
  it('after one visit, Pong reloads and runs, and the index opens, with the network off', async () => {
    const base = inject('subpathUrl');
    const opened = await visitOnce(base);
    const { page, context } = opened;
    try {
      await context.setOffline(true);
      await page.reload();
      await RUNS['pong.html']!(page);
      await page.goto(pageUrl(base, 'index.html'));
      await RUNS['index.html']!(page);
      await context.setOffline(false);
      expect(opened.pageErrors).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('offline, served from the server root', () => {
  it('after one visit, every page reloads and runs with the network off', async () => {
    const base = inject('baseUrl');
    const opened = await visitOnce(base);
    const { page, context } = opened;
    try {
      await context.setOffline(true);
      for (const [name, runs] of Object.entries(RUNS)) {
        // Each page with parameters too: the cache ignores them (a shared link works offline).
        const url = pageUrl(base, name === 'pool.html' ? `${name}?scene=pool` : name);
        await page.goto(url);
        await runs(page);
        await page.reload();
        await runs(page);
      }
      // Offline really is offline: a file that was never cached fails.
      const missing = await page.evaluate(async () => {
        try {
          return (await fetch('never-cached.txt')).status;
        } catch {
          return 'network error';
        }
      });
      expect(missing).not.toBe(200);
      await context.setOffline(false);
      expect(opened.pageErrors).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 120_000);
});
