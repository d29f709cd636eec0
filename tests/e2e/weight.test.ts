/**
 * Page weight on a class network: the bytes each page transfers before the player touches
 * anything (every response the page receives, as Chromium counts its encoded body), against
 * the targets of issue 10: each page ≤ 250 KB, Pong with its music switched on ≤ 450 KB. Also
 * checks that each page downloads only its own sounds, and music only once it is wanted.
 * docs/testing.md quotes the printed figures.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { launchBrowser, openPage, pageUrl, type Browser, type Page } from './harness';

const KB = 1024;
const PAGE_BUDGET = 250 * KB;
const PONG_WITH_MUSIC_BUDGET = 450 * KB;

let browser: Browser;
beforeAll(async () => {
  // Chromium's normal autoplay policy, as a student's browser has: audio starts after a gesture.
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

type Transfer = { url: string; bytes: number };

/** Records every finished response of `page` with its transferred body size. */
function recordTransfers(page: Page): Transfer[] {
  const log: Transfer[] = [];
  page.on('requestfinished', (request) => {
    void request.sizes().then(
      (sizes) => log.push({ url: request.url(), bytes: sizes.responseBodySize }),
      () => log.push({ url: request.url(), bytes: Number.NaN }),
    );
  });
  return log;
}

const total = (log: Transfer[]): number => log.reduce((n, t) => n + t.bytes, 0);
const files = (log: Transfer[], dir: string): string[] =>
  log
    .filter((t) => new URL(t.url).pathname.includes(`/${dir}/`))
    .map((t) => new URL(t.url).pathname.split('/').pop() ?? '')
    .sort();

/** Waits until no new response has arrived for `quietMs` (polled; no fixed sleep decides). */
async function settle(log: Transfer[], page: Page, quietMs = 1000): Promise<void> {
  let count = -1;
  let since = Date.now();
  await expect
    .poll(
      async () => {
        await page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));
        if (log.length !== count) {
          count = log.length;
          since = Date.now();
        }
        return Date.now() - since >= quietMs;
      },
      { timeout: 30_000, interval: 100 },
    )
    .toBe(true);
}

const figures: string[] = [];
afterAll(() => {
  if (figures.length > 0)
    console.log(`page weight (transferred, before any input):\n${figures.join('\n')}`);
});

// `vite preview` gzips; the plain static server under the sub-path does not (the worst case a
// class host can be). Both must meet the budget.
const SERVERS = [
  ['vite preview (gzip)', 'baseUrl'],
  ['a plain static server (no compression)', 'subpathUrl'],
] as const;
const PAGES = ['index.html', 'pong.html', 'pool.html', 'lab.html'] as const;
const CASES = SERVERS.flatMap(([server, key]) => PAGES.map((page) => [page, server, key] as const));

describe.each(CASES)('%s from %s', (name, server, key) => {
  it(`transfers at most 250 KB before the player touches anything`, async () => {
    const opened = await openPage(browser, pageUrl(inject(key), name), {
      waitUntil: 'domcontentloaded',
    });
    // Responses that started before the listener are counted from the performance timeline.
    const log = recordTransfers(opened.page);
    try {
      await settle(log, opened.page);
      const timeline = await opened.page.evaluate(() =>
        performance
          .getEntriesByType('resource')
          .concat(performance.getEntriesByType('navigation'))
          .map((e) => ({
            url: e.name,
            bytes: (e as PerformanceResourceTiming).encodedBodySize,
          })),
      );
      const seen = new Set(log.map((t) => t.url));
      const all = [...log, ...timeline.filter((t) => !seen.has(t.url))];
      const bytes = total(all);
      figures.push(
        `${server}: ${name.padEnd(10)} ${(bytes / KB).toFixed(1).padStart(6)} KB in ${all.length} responses` +
          `; sounds: ${files(all, 'audio').join(', ') || 'none'}`,
      );
      expect(Number.isFinite(bytes)).toBe(true);
      // Every page, the lab included: its Chart.js (about 175 KB before compression) loads only
      // when a chart has something to draw (src/app/lab/lazyCharts.ts), so it has the same
      // budget served uncompressed as the others.
      expect(bytes, all.map((t) => `${t.url} ${t.bytes}`).join('\n')).toBeLessThanOrEqual(
        PAGE_BUDGET,
      );
      // Only the page's own sounds, and no music before it is wanted.
      const sounds = files(all, 'audio');
      expect(sounds).not.toContain('music.mp3');
      if (name === 'pong.html')
        for (const s of ['cue', 'ball', 'cushion', 'pocket'])
          expect(sounds).not.toContain(`${s}.mp3`);
      if (name === 'pool.html')
        for (const s of ['paddle', 'wall', 'score', 'win'])
          expect(sounds).not.toContain(`${s}.mp3`);
      if (name === 'index.html' || name === 'lab.html') expect(sounds).toEqual([]);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 60_000);
});

describe('pong.html with music, from a plain static server (no compression)', () => {
  it('transfers at most 450 KB once a game starts with the music on', async () => {
    const opened = await openPage(browser, pageUrl(inject('subpathUrl'), 'pong.html'));
    const log = recordTransfers(opened.page);
    try {
      await settle(log, opened.page);
      const before = await opened.page.evaluate(() =>
        performance
          .getEntriesByType('resource')
          .concat(performance.getEntriesByType('navigation'))
          .reduce((n, e) => n + (e as PerformanceResourceTiming).encodedBodySize, 0),
      );
      await opened.page.click('#start-1p');
      await expect.poll(() => files(log, 'audio'), { timeout: 15_000 }).toContain('music.mp3');
      await settle(log, opened.page);
      const after = await opened.page.evaluate(() =>
        performance
          .getEntriesByType('resource')
          .concat(performance.getEntriesByType('navigation'))
          .reduce((n, e) => n + (e as PerformanceResourceTiming).encodedBodySize, 0),
      );
      figures.push(
        `pong.html + music ${(after / KB).toFixed(1).padStart(6)} KB (before: ${(before / KB).toFixed(1)} KB)`,
      );
      expect(after).toBeLessThanOrEqual(PONG_WITH_MUSIC_BUDGET);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 60_000);
});
