/**
 * Rapier and Box2D in the lab, in real Chromium: the page downloads neither until one is
 * ticked; ticked, a run gets rows (and maps) for their methods from the workers, which load
 * the engines from their own chunks with the network forbidden (the worker guard); the gas
 * ("more balls") runs them too, offline as well once visited (the service worker precaches their
 * chunks); `engines=` in the address ticks them, a bad value says so; and
 * an engine whose chunk does not arrive fails its own rows with the reason, the others whole.
 */
import { readdir, readFile } from 'node:fs/promises';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type {} from '../../src/app/lab/hook'; // window.ricochetLab
import { BUILT_IN_METHODS, METHOD_NAMES } from '../../src/lab/names';
import type { Row } from '../../src/lab/run';
import { launchBrowser, openPage, pageUrl, type Browser, type Page } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const lab = (query = ''): string => pageUrl(inject('baseUrl'), `lab.html${query}`);
const ENGINE_CHUNK = /\/assets\/(rapier|Box2D)[\w.-]*\.js$/;
const WASM_METHODS = ['rapier', 'rapier-ccd', 'box2d', 'box2d-bullet'];

async function runToEnd(page: Page): Promise<string | undefined> {
  await page.click('#run');
  await page.waitForFunction(() => document.body.dataset.labState === 'running');
  await page.waitForFunction(
    () => !['running', 'idle'].includes(document.body.dataset.labState ?? ''),
    null,
    { timeout: 170_000 },
  );
  return page.evaluate(() => document.body.dataset.labState);
}

const rowsOf = (page: Page): Promise<Row[]> => page.evaluate(() => window.ricochetLab!.rows());

describe('the engines compiled to WebAssembly in the lab', () => {
  it('downloads none until ticked; ticked, every method of both gets rows and a map', async () => {
    const opened = await openPage(browser, lab('?grid=scene&scene=pong&jobs=2'));
    const { page } = opened;
    const chunks: string[] = [];
    opened.context.on('request', (r) => {
      if (ENGINE_CHUNK.test(r.url())) chunks.push(new URL(r.url()).pathname);
    });
    try {
      expect(await page.isChecked('#engines input[value="rapier"]')).toBe(false);
      expect(await page.isChecked('#engines input[value="box2d"]')).toBe(false);
      await page.check('#engines input[value="rapier"]');
      await page.check('#engines input[value="box2d"]');
      // The option's case count follows the choice: 16 methods × 2 speeds.
      expect(await page.textContent('#grid option[value="scene"]')).toMatch(/32 cases/);
      expect(chunks).toEqual([]); // ticking downloads nothing: the run's workers do
      expect(await runToEnd(page)).toBe('done');
      const rows = await rowsOf(page);
      expect(rows).toHaveLength(METHOD_NAMES.length * 2);
      for (const m of WASM_METHODS) {
        const mine = rows.filter((r) => r.method === m);
        expect(mine, m).toHaveLength(2);
        for (const r of mine) {
          expect(r.error, m).toBeUndefined();
          expect(r.nsPerSimSecond, m).toBeGreaterThan(0);
          expect(Number.isFinite(r.positionError), m).toBe(true);
        }
        // 30 r/s in Pong: every engine bounces correctly (no tunnel, energy kept).
        expect(mine.find((r) => r.speed === 30)!.failure, m).toBe('fine');
        expect(await page.locator(`#maps table[data-method="${m}"] td`).count(), m).toBe(2);
      }
      expect(chunks.some((c) => c.includes('/rapier'))).toBe(true);
      expect(chunks.some((c) => c.includes('/Box2D'))).toBe(true);
      expect(await page.locator('#chart-legend li').allTextContents()).toEqual(
        expect.arrayContaining(WASM_METHODS.map((m) => expect.stringContaining(m) as string)),
      );
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 200_000);

  it('runs the gas with Box2D from engines=box2d, and no Rapier', async () => {
    const opened = await openPage(browser, lab('?engines=box2d&scaling=8&jobs=2'));
    const { page } = opened;
    const chunks: string[] = [];
    opened.context.on('request', (r) => {
      if (ENGINE_CHUNK.test(r.url())) chunks.push(new URL(r.url()).pathname);
    });
    try {
      expect(await page.isChecked('#engines input[value="box2d"]')).toBe(true);
      expect(await page.isChecked('#engines input[value="rapier"]')).toBe(false);
      await page.click('#scaling-run');
      await page.waitForFunction(() => document.body.dataset.scalingState === 'running');
      expect(await page.isDisabled('#engines input[value="box2d"]')).toBe(true);
      await page.waitForFunction(() => document.body.dataset.scalingState !== 'running', null, {
        timeout: 150_000,
      });
      expect(await page.evaluate(() => document.body.dataset.scalingState)).toBe('done');
      const rows = await page.evaluate(() => window.ricochetLab!.scaling());
      expect(rows.map((r) => r.method).sort()).toEqual(
        [...BUILT_IN_METHODS, 'box2d', 'box2d-bullet'].sort(),
      );
      for (const r of rows.filter((x) => x.method.startsWith('box2d'))) {
        expect(r.error).toBeUndefined();
        expect(r.nsPerSimSecond).toBeGreaterThan(0);
        expect(r.escapes).toBe(0);
      }
      expect(await page.locator('#scaling-table tbody tr', { hasText: 'box2d' }).count()).toBe(2);
      expect(chunks.some((c) => c.includes('/rapier'))).toBe(false);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 200_000);

  it('runs Box2D and Rapier offline after one visit (the service worker precaches them)', async () => {
    const assets = await readdir(join(inject('distDir'), 'assets'));
    const engineChunks = assets.filter((f) => /^(rapier|Box2D)[\w.-]*\.js$/.test(f));
    expect(engineChunks.length).toBeGreaterThanOrEqual(3); // rapier, Box2D glue, its inlined wasm
    const sw = await readFile(join(inject('distDir'), 'sw.js'), 'utf8');
    for (const f of engineChunks) expect(sw, f).toContain(`assets/${f}`);

    const opened = await openPage(browser, lab('?engines=rapier,box2d&scaling=8&jobs=1'), {
      serviceWorkers: 'allow',
    });
    const { page, context } = opened;
    try {
      await expect
        .poll(() => page.evaluate(() => document.documentElement.dataset.offline), {
          timeout: 60_000,
        })
        .toBe('ready');
      await context.setOffline(true);
      await page.reload();
      expect(await page.isChecked('#engines input[value="rapier"]')).toBe(true);
      await page.click('#scaling-run');
      await page.waitForFunction(() => document.body.dataset.scalingState === 'running');
      await page.waitForFunction(() => document.body.dataset.scalingState !== 'running', null, {
        timeout: 150_000,
      });
      const rows = await page.evaluate(() => window.ricochetLab!.scaling());
      for (const m of WASM_METHODS) {
        const r = rows.find((x) => x.method === m);
        expect(r?.error, m).toBeUndefined();
        expect(r?.nsPerSimSecond, m).toBeGreaterThan(0);
      }
    } finally {
      await opened.close();
    }
  }, 200_000);

  it('says so when engines= names no engine, and ticks none', async () => {
    const opened = await openPage(browser, lab('?engines=havok'));
    try {
      await expect
        .poll(() => opened.page.textContent('#notices'), { timeout: 10_000 })
        .toMatch(/engines.*havok/);
      expect(await opened.page.isChecked('#engines input[value="rapier"]')).toBe(false);
      expect(await opened.page.isChecked('#engines input[value="box2d"]')).toBe(false);
    } finally {
      await opened.close();
    }
  });

  it('fails only Rapier’s rows, saying why, when its chunk does not arrive', async () => {
    const opened = await openPage(browser, lab('?grid=scene&scene=bounce-house&jobs=1'));
    const { page } = opened;
    await opened.context.route(/\/assets\/rapier[\w.-]*\.js$/, (route) =>
      route.abort('connectionrefused'),
    );
    try {
      await page.check('#engines input[value="rapier"]');
      expect(await runToEnd(page)).toBe('done');
      const rows = await rowsOf(page);
      const rapier = rows.filter((r) => r.method.startsWith('rapier'));
      expect(rapier).toHaveLength(4);
      for (const r of rapier) {
        expect(r.failure).toBe('error');
        expect(r.error).toMatch(/^Rapier could not be loaded: /);
      }
      const others = rows.filter((r) => !r.method.startsWith('rapier'));
      expect(others).toHaveLength(BUILT_IN_METHODS.length * 2);
      for (const r of others) expect(r.error, r.method).toBeUndefined();
      // The refused chunk is the only problem the page saw.
      expect(opened.problems().every((p) => /rapier/.test(p))).toBe(true);
    } finally {
      await opened.close();
    }
  }, 200_000);
});
