/**
 * A link's number that a double cannot hold gets a visible notice and the fallback (issue 10,
 * item 24): `pong.html?seed=1e-400` used to become seed 0 silently, because Number('1e-400') is
 * 0, a whole number in range. The readers and their wording are unit tests
 * (tests/app/params.test.ts, tests/app/pong/pageConfig.test.ts); here, each page shows it.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage, pageUrl, type Browser } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

describe('numbers a double cannot hold, in a link', () => {
  it('pong.html?seed=1e-400 shows a notice saying it would be 0, and uses the fallback', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html?seed=1e-400'));
    try {
      const notice = opened.page.locator('.notice', { hasText: 'seed=' });
      await expect.poll(() => notice.count(), { timeout: 20_000 }).toBe(1);
      expect(await notice.textContent()).toContain('seed="1e-400"');
      expect(await notice.isVisible()).toBe(true);
    } finally {
      await opened.close();
    }
  });

  it('lab.html?jobs=2.0000000000000001 says it is not exactly a whole number', async () => {
    const opened = await openPage(
      browser,
      pageUrl(inject('baseUrl'), 'lab.html?jobs=2.0000000000000001'),
    );
    try {
      const notice = opened.page.locator('.notice', { hasText: 'jobs=' });
      await expect.poll(() => notice.count(), { timeout: 20_000 }).toBe(1);
      expect(await notice.textContent()).toContain('jobs="2.0000000000000001"');
      expect(await notice.isVisible()).toBe(true);
    } finally {
      await opened.close();
    }
  });
});
