/**
 * The harness's `problems()` (harness.ts) tells a page's own failures from the browser leaving
 * the page: a request a navigation cut off is not a problem, the same abort by the page itself is.
 * Each request is held by a route until the test lets it go, so the timing is the test's. And the
 * tests' Chromium keeps Playwright's own feature switches while turning off the browser UI that
 * headless Chromium builds for every window (harness.ts `TEST_FEATURE_ARGS`).
 */
import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type Page,
  UNUSED_BROWSER_FEATURES,
  launchBrowser,
  launchBrowserServer,
  openPage,
  pageUrl,
} from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/** A promise and the function that settles it. */
function deferred(): { promise: Promise<void>; resolve: () => void } {
  let resolve!: () => void;
  const promise = new Promise<void>((ok) => (resolve = ok));
  return { promise, resolve };
}

/**
 * Holds every request to `pattern` unanswered; the promise settles when the first one for which
 * `counts()` holds has arrived.
 */
async function holdRequests(
  page: Page,
  pattern: string,
  counts: () => boolean = () => true,
): Promise<{ arrived: Promise<void> }> {
  const first = deferred();
  await page.route(pattern, () => {
    if (counts()) first.resolve();
  });
  return { arrived: first.promise };
}

describe('problems() and aborted requests', () => {
  it('a request still on its way when the page navigates is not a problem', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      const { arrived } = await holdRequests(page, '**/held.txt');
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
      const release = deferred();
      let documentAsked = false;
      await page.route('**/teacher.html', async (route) => {
        documentAsked = true;
        await release.promise;
        await route.continue();
      });
      // The old page asks for held.txt every few ms until it is gone; none is ever answered.
      let duringNavigation = 0;
      const { arrived: sawOne } = await holdRequests(
        page,
        '**/held.txt*',
        () => documentAsked && ++duringNavigation > 0,
      );
      await page.evaluate(() => {
        let n = 0;
        setInterval(() => void fetch(`held.txt?${n++}`).catch(() => undefined), 5);
      });
      const going = page.goto(pageUrl(inject('baseUrl'), 'teacher.html'));
      await sawOne;
      release.resolve();
      await going;
      expect(duringNavigation).toBeGreaterThan(0);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("the tab icon's fetch dropped is not a problem; a missing icon is one", async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      // Dropped, as Chromium drops the icon's fetch when the tab moves on.
      await page.route('**/favicon.svg', (route) => route.abort('aborted'));
      const dropped = page.waitForEvent('requestfailed', (r) => r.url().includes('favicon'));
      await page.evaluate(() => void fetch('favicon.svg').catch(() => undefined));
      expect((await dropped).failure()?.errorText).toBe('net::ERR_ABORTED');
      expect(opened.problems()).toEqual([]);
      // Missing: a problem.
      await page.unroute('**/favicon.svg');
      await page.route('**/favicon.svg', (route) => route.fulfill({ status: 404, body: '' }));
      await page.evaluate(() => void fetch('favicon.svg').catch(() => undefined));
      // (Chromium's own fetch of the icon may be answered 404 here too.)
      await expect.poll(() => opened.failedRequests.length).toBeGreaterThan(0);
      expect(opened.failedRequests).toEqual(
        opened.failedRequests.map(() => expect.stringMatching(/favicon\.svg: HTTP 404$/)),
      );
    } finally {
      await opened.close();
    }
  });

  it("the page's own abort of a request is one", async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      const { arrived } = await holdRequests(page, '**/held.txt');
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

describe("the tests' Chromium", () => {
  it('keeps every feature Playwright turns off, adds ours, and opens no omnibox popup', async () => {
    // Chromium reads only the last --disable-features: ours must hold Playwright's whole list.
    const server = await launchBrowserServer();
    try {
      const pid = server.process().pid!;
      const args = readFileSync(`/proc/${pid}/cmdline`, 'utf8').split('\0');
      const lists = args
        .filter((a) => a.startsWith('--disable-features='))
        .map((a) => a.slice('--disable-features='.length).split(','));
      expect(lists.length).toBeGreaterThan(1); // Playwright's, then ours
      const last = lists[lists.length - 1]!;
      for (const list of lists) for (const f of list) expect(last, f).toContain(f);
      for (const f of UNUSED_BROWSER_FEATURES) expect(last).toContain(f);
    } finally {
      await server.close();
    }
    // The effect, in the run's shared browser: a page's window has no browser-UI target.
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    try {
      const cdp = await browser.newBrowserCDPSession();
      const { targetInfos } = (await cdp.send('Target.getTargets')) as {
        targetInfos: { type: string; url: string }[];
      };
      await cdp.detach();
      expect(targetInfos.filter((t) => t.type === 'browser_ui').map((t) => t.url)).toEqual([]);
      expect(targetInfos.some((t) => t.type === 'page' && t.url.endsWith('index.html'))).toBe(true);
    } finally {
      await opened.close();
    }
  });
});
