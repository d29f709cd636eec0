/**
 * Determinism across engines: the scenes' final-state hashes computed in Chromium equal the ones
 * computed in node for the same seeds. The scene code is bundled with Vite (as the site is) and
 * evaluated in a blank page.
 */
import { resolve } from 'node:path';
import { build } from 'vite';
import { afterAll, beforeAll, expect, it } from 'vitest';
import { poolDeterminism, pongDeterminism, trigDigest } from '../../src/sim/determinism';
import { launchBrowser, type Browser } from './harness';

let browser: Browser;
let bundle = '';

beforeAll(async () => {
  browser = await launchBrowser();
  const out = await build({
    configFile: false,
    logLevel: 'silent',
    build: {
      write: false,
      minify: false,
      lib: {
        entry: resolve(import.meta.dirname, '../../src/sim/determinism.ts'),
        formats: ['iife'],
        name: 'RicochetDeterminism',
      },
    },
  });
  const outputs = Array.isArray(out) ? out : [out];
  for (const o of outputs) {
    if ('output' in o)
      for (const chunk of o.output) if (chunk.type === 'chunk') bundle += chunk.code;
  }
  expect(bundle).toContain('RicochetDeterminism');
});

afterAll(async () => {
  await browser?.close();
});

it('deterministic trig gives the same bits in Chromium as in node (Math.sin does not)', async () => {
  const page = await browser.newPage();
  try {
    await page.evaluate(bundle);
    const inBrowser = await page.evaluate(() => {
      const d = (
        globalThis as unknown as Record<string, Record<string, (...a: number[]) => string>>
      ).RicochetDeterminism!;
      return d.trigDigest!(20000);
    });
    expect(inBrowser).toBe(trigDigest(20000));
  } finally {
    await page.close();
  }
});

it('Pong and pool hashes in Chromium equal the ones in node', async () => {
  const page = await browser.newPage();
  try {
    await page.evaluate(bundle);
    const inBrowser = await page.evaluate(() => {
      const d = (
        globalThis as unknown as Record<string, Record<string, (...a: number[]) => string>>
      ).RicochetDeterminism!;
      return [d.pongDeterminism!(7, 6000), d.pongDeterminism!(11, 20000), d.poolDeterminism!(3, 2)];
    });
    expect(inBrowser).toEqual([
      pongDeterminism(7, 6000),
      pongDeterminism(11, 20000),
      poolDeterminism(3, 2),
    ]);
  } finally {
    await page.close();
  }
});
