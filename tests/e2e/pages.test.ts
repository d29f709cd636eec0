/**
 * Every page loads cleanly from the server root AND from a deep sub-path of a static host
 * (/some/class/ricochet/): no console error, no uncaught page error, no failed request (network
 * failure or HTTP >= 400), no request to any other origin, and no error notice on screen.
 */
import { readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { frames, launchBrowser, openPage, pageUrl, type Browser, type OpenedPage } from './harness';

export const PAGES = [
  'index.html',
  'pong.html',
  'pool.html',
  'lab.html',
  'findings.html',
  'teacher.html',
] as const;

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser({ audio: true });
});
afterAll(async () => {
  await browser?.close();
});

const bases = [
  ['the server root', () => inject('baseUrl')],
  ['the deep sub-path', () => inject('subpathUrl')],
] as const;

describe.each(bases)('served from %s', (_name, base) => {
  it.each(PAGES)('%s loads with no errors, failed or foreign requests', async (name) => {
    const url = pageUrl(base(), name);
    const opened = await openPage(browser, url, { waitUntil: 'networkidle' });
    try {
      await frames(opened.page, 10); // let the page start its loop, load sounds and workers
      // Same page, no redirect (a page may add its state to the query string).
      expect(new URL(opened.page.url()).pathname).toBe(new URL(url).pathname);
      await expect(opened.page.title()).resolves.toMatch(/Ricochet/);
      const errorNotices = await opened.page
        .locator('.notice[data-kind="error"]')
        .allTextContents();
      expect(errorNotices).toEqual([]);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('Content-Security-Policy', () => {
  it.each(PAGES)('built %s has a strict CSP and no inline script', async (name) => {
    const html = await readFile(join(inject('distDir'), name), 'utf8');
    const meta = /<meta\s+http-equiv="Content-Security-Policy"\s+content="([^"]+)"/i.exec(html);
    expect(meta, 'CSP <meta> tag').not.toBeNull();
    const csp = meta![1]!;
    expect(csp).toMatch(/script-src 'self'(;|$)/);
    expect(csp).toMatch(/default-src 'self'/);
    expect(csp).not.toMatch(/unsafe-eval/);
    expect(csp).toMatch(/object-src 'none'/);
    // Every <script> has a src: no inline code (the CSP would block it anyway).
    for (const tag of html.match(/<script\b[^>]*>/gi) ?? []) expect(tag).toMatch(/\ssrc=/);
  });
});

// One index.html for its page checks: none reads what another leaves (a notice, a refused script,
// the console errors those log), so one load serves them.
describe('index.html', () => {
  let opened: OpenedPage;
  beforeAll(async () => {
    opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
  });
  afterAll(async () => {
    await opened?.close();
  });

  it('CSP blocks what it should: an injected inline script does not run and is reported', async () => {
    const { ran, refused } = await opened.page.evaluate(async () => {
      // The browser's refusal is an event: wait for it, not for a while.
      const violation = new Promise<string>((done) =>
        document.addEventListener('securitypolicyviolation', (e) => done(e.effectiveDirective), {
          once: true,
        }),
      );
      const s = document.createElement('script');
      s.textContent = 'window.__inlineRan = true';
      document.body.append(s);
      const refused = await violation;
      return {
        ran: (window as unknown as { __inlineRan?: boolean }).__inlineRan === true,
        refused,
      };
    });
    expect(refused).toMatch(/^script-src/);
    expect(ran).toBe(false);
    expect(opened.consoleErrors.join('\n')).toMatch(/Content Security Policy/);
  });

  it('shows a notice for an uncaught error and an unhandled rejection', async () => {
    await opened.page.evaluate(() => {
      setTimeout(() => {
        throw new Error('deliberate index error');
      });
      void Promise.reject(new Error('deliberate index rejection'));
    });
    await opened.page.waitForFunction(
      () => document.querySelectorAll('.notice[data-kind="error"]').length >= 2,
    );
    const text = (await opened.page.locator('.notice[data-kind="error"]').allTextContents()).join(
      '\n',
    );
    expect(text).toMatch(/deliberate index error/);
    expect(text).toMatch(/deliberate index rejection/);
  });

  it('says the same worksheet parts on each card as in the worksheet list', async () => {
    // The parts the list sends to each page, e.g. "Part 1" and "Part 2" → pong.html.
    const parts = await opened.page.evaluate(() => {
      const out: Record<string, number[]> = {};
      for (const li of document.querySelectorAll('.mapping li')) {
        const part = /Part (\d)/.exec(li.textContent ?? '');
        if (!part) continue;
        for (const a of li.querySelectorAll('a')) {
          const page = a.getAttribute('href')!;
          (out[page] ??= []).push(Number(part[1]));
        }
      }
      return out;
    });
    for (const [href, nums] of Object.entries(parts)) {
      const tag = await opened.page.textContent(`.card-link[href="${href}"] .card-tag`);
      const lo = Math.min(...nums);
      const hi = Math.max(...nums);
      const want = lo === hi ? `Part ${lo}` : `Parts ${lo}–${hi}`;
      expect(tag, href).toMatch(new RegExp(`${want}(\\b|$)`));
    }
    expect(parts['./pong.html']).toEqual(expect.arrayContaining([1, 2]));
  });
});

describe('the sub-path server', () => {
  it('really is a sub-path: the root of that origin is not the site', async () => {
    const sub = new URL(inject('subpathUrl'));
    const res = await fetch(new URL('/index.html', sub.origin));
    expect(res.status).toBe(404);
  });
});

describe('the harness itself', () => {
  it('notices console errors, page errors, 404s and requests to other origins', async () => {
    // bypassCSP: the site's CSP would refuse the foreign fetch before the network sees it.
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'), {
      bypassCSP: true,
    });
    try {
      await opened.page.evaluate(async () => {
        console.error('deliberate console error');
        setTimeout(() => {
          throw new Error('deliberate page error');
        });
        await fetch('./no-such-file.js').catch(() => undefined);
        await fetch('http://203.0.113.9/tracker.js').catch(() => undefined);
      });
      await frames(opened.page, 3);
      const problems = opened.problems().join('\n');
      expect(problems).toMatch(/console error: deliberate console error/);
      expect(problems).toMatch(/page error: Error: deliberate page error/);
      expect(problems).toMatch(/no-such-file\.js: HTTP 404/);
      expect(problems).toMatch(/another origin: http:\/\/203\.0\.113\.9\/tracker\.js/);
    } finally {
      await opened.close();
    }
  });
});
