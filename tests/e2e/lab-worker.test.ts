/**
 * The lab's workers in real Chromium. A page's CSP <meta> does not reach a worker, so the worker
 * guards itself (src/lab/workerGuard.ts): inside it, code from strings and the network are off.
 * And the page runs a grid on a pool of workers, every case once (that the rows are a single
 * worker's, whatever the job order, is tests/app/lab/jobs.test.ts).
 */
import { readdir } from 'node:fs/promises';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type {} from '../../src/app/lab/hook'; // window.ricochetLab
import type { Row } from '../../src/lab/run';
import { launchBrowser, openPage, pageUrl, type Browser, type Page } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const lab = (query: string): string => pageUrl(inject('baseUrl'), `lab.html${query}`);

async function runToEnd(page: Page): Promise<void> {
  await page.click('#run');
  await page.waitForFunction(() => document.body.dataset.labState === 'running');
  await page.waitForFunction(() => document.body.dataset.labState !== 'running', null, {
    timeout: 150_000,
  });
  expect(await page.evaluate(() => document.body.dataset.labState)).toBe('done');
}

describe("the lab's worker", () => {
  it('refuses eval, Function, string timers, importScripts and the network', async () => {
    // The real worker bundle, started in a module worker of our own whose code runs after the
    // bundle's imports: the same guard, plus the probes. bypassCSP: so that only the guard (not
    // the page's CSP, which a blob worker inherits) can refuse them.
    const assets = await readdir(join(inject('distDir'), 'assets'));
    const bundle = assets.find((f) => /^worker-[\w-]+\.js$/.test(f));
    expect(bundle, 'the built worker').toBeDefined();
    const opened = await openPage(browser, lab('?jobs=1'), { bypassCSP: true });
    const { page } = opened;
    try {
      const src = `import ${JSON.stringify(pageUrl(inject('baseUrl'), `assets/${bundle}`))};
        const attempt = async (f) => {
          try { return 'ran: ' + String(await f()); } catch (e) { return 'refused: ' + e.name; }
        };
        const g = globalThis;
        const indirect = g.eval;
        postMessage({ probe: {
          eval: await attempt(() => indirect('6*7')),
          directEval: await attempt(() => eval('6*7')),
          Function: await attempt(() => new Function('return 6*7')()),
          viaConstructor: await attempt(() => (function () {}).constructor('return 6*7')()),
          asyncConstructor: await attempt(() =>
            Object.getPrototypeOf(async function () {}).constructor('return 6*7')()),
          timerString: await attempt(() => g.setTimeout('self.__ran = 1', 0)),
          fetch: await attempt(() => fetch('http://203.0.113.9/steal?x=1')),
          xhr: await attempt(() => new XMLHttpRequest()),
          socket: await attempt(() => new WebSocket('ws://203.0.113.9/')),
          importScripts: await attempt(() => g.importScripts('http://203.0.113.9/x.js')),
          overwrite: await attempt(() => { g.fetch = () => 'mine'; return g.fetch(); }),
          timerFunction: await attempt(() => typeof g.setTimeout(() => undefined, 0)),
          instanceofStillWorks: (() => {}) instanceof Function,
        } });`;
      const result = await page.evaluate(
        (code) =>
          new Promise<Record<string, string | boolean>>((resolve, reject) => {
            const url = URL.createObjectURL(new Blob([code], { type: 'text/javascript' }));
            const w = new Worker(url, { type: 'module' });
            w.addEventListener('message', (e: MessageEvent<{ probe?: Record<string, string> }>) => {
              if (e.data.probe) resolve(e.data.probe);
            });
            w.addEventListener('error', (e) => reject(new Error(e.message || 'worker error')));
          }),
        src,
      );
      for (const key of [
        'eval',
        'directEval',
        'Function',
        'viaConstructor',
        'asyncConstructor',
        'timerString',
        'fetch',
        'xhr',
        'socket',
        'importScripts',
      ]) {
        expect(result[key], key).toBe('refused: BlockedInWorker');
      }
      // The stubs are frozen: putting fetch back is a TypeError (a read-only property).
      expect(result.overwrite).toBe('refused: TypeError');
      expect(result.timerFunction).toBe('ran: number');
      expect(result.instanceofStillWorks).toBe(true);
      // Nothing left the machine (the harness records requests to other origins).
      expect(opened.otherOrigins).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("is guarded in the page's own worker too: even a debugger's eval is refused", async () => {
    const opened = await openPage(browser, lab('?scene=pong&grid=scene&jobs=1'));
    const { page } = opened;
    try {
      await page.click('#run');
      await page.waitForFunction(
        () => (document.getElementById('progress') as HTMLProgressElement).value >= 1,
        null,
        { timeout: 60_000 },
      );
      const [worker] = page.workers();
      expect(worker).toBeDefined();
      // Playwright evaluates through the worker's global eval, which the guard has replaced.
      await expect(worker!.evaluate(() => 6 * 7)).rejects.toThrow(
        /BlockedInWorker: eval\(\) is disabled/,
      );
      await page.click('#cancel');
      await page.waitForFunction(() => document.body.dataset.labState === 'cancelled');
    } finally {
      await opened.close();
    }
  });

  it('runs a grid on a pool of two workers: every case once, as rows, with no error', async () => {
    // That a pool gives exactly the rows of one worker, whatever the job order, is checked in
    // node with the page's own job split (tests/app/lab/jobs.test.ts); here, the page's pool.
    const opened = await openPage(browser, lab('?scene=paper-wall&grid=scene&jobs=2'));
    try {
      await runToEnd(opened.page);
      expect(await opened.page.evaluate(() => window.ricochetLab!.workers)).toBe(2);
      const rows: Row[] = await opened.page.evaluate(() => window.ricochetLab!.rows());
      const cases = new Set(rows.map((r) => `${r.scene}|${r.method}|${r.speed}|${r.dt}`));
      expect(rows).toHaveLength(24);
      expect(cases.size).toBe(24);
      expect(rows.every((r) => r.scene === 'paper-wall')).toBe(true);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
