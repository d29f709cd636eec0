/**
 * The harness's `problems()` (harness.ts) tells a page's own failures from the browser leaving
 * the page: a request a navigation cut off is not a problem, the same abort by the page itself is.
 * Each request is held by a route until the test lets it go, so the timing is the test's.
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

describe('problems() and aborted requests', () => {
  it('a request still on its way when the page navigates is not a problem', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      let held!: () => void;
      const arrived = new Promise<void>((ok) => (held = ok));
      await page.route('**/held.txt', () => held()); // never answered
      await page.evaluate(() => void fetch('held.txt').catch(() => undefined));
      await arrived;
      await page.goto(pageUrl(inject('baseUrl'), 'teacher.html'));
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('nor is one the old page starts while the navigation is under way', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      let letGo!: () => void;
      const released = new Promise<void>((ok) => (letGo = ok));
      let documentAsked = false;
      await page.route('**/teacher.html', async (route) => {
        documentAsked = true;
        await released;
        await route.continue();
      });
      // The old page asks for held.txt every few ms until it is gone; none is ever answered.
      let duringNavigation = 0;
      let oneDuring!: () => void;
      const sawOne = new Promise<void>((ok) => (oneDuring = ok));
      await page.route('**/held.txt*', () => {
        if (documentAsked && ++duringNavigation === 1) oneDuring();
      });
      await page.evaluate(() => {
        let n = 0;
        setInterval(() => void fetch(`held.txt?${n++}`).catch(() => undefined), 5);
      });
      const going = page.goto(pageUrl(inject('baseUrl'), 'teacher.html'));
      await sawOne;
      letGo();
      await going;
      expect(duringNavigation).toBeGreaterThan(0);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("the page's own abort of a request is one", async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      let held!: () => void;
      const arrived = new Promise<void>((ok) => (held = ok));
      await page.route('**/held.txt', () => held()); // never answered
      await page.evaluate(() => {
        const stop = new AbortController();
        (window as unknown as { stop: AbortController }).stop = stop;
        void fetch('held.txt', { signal: stop.signal }).catch(() => undefined);
      });
      await arrived;
      await page.evaluate(() => (window as unknown as { stop: AbortController }).stop.abort());
      await expect
        .poll(() => opened.problems())
        .toEqual([expect.stringMatching(/held\.txt: net::ERR_ABORTED$/)]);
    } finally {
      await opened.close();
    }
  });
});
