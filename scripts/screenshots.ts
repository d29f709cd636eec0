/**
 * Makes every picture the docs show (scripts/screenshotList.ts) from the built site:
 *
 *   npm run screenshots                      # build into a temporary folder, serve it, shoot
 *   npm run screenshots -- --dist /tmp/d     # shoot an existing build
 *   npm run screenshots -- --only pong-debug.png,pool-break.png
 *
 * Each picture is taken in a fresh browser context of the tests' Chromium (tests/e2e/harness.ts
 * findChromium and its flags) at the shot's window size, after its steps, and written to
 * docs/screenshots/<file>. Nothing else is written there; tests/scripts/screenshots.test.ts
 * checks that the list, the docs' image links and the folder hold the same files.
 */
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium, type Page } from 'playwright-core';
import { CHROMIUM_ARGS, findChromium } from '../tests/e2e/harness';
import { dragWorld, snap, type PoolBall } from '../tests/e2e/pool-helpers';
import { SHOTS, type Shot, type ShotStep } from './screenshotList';
import { serveBuild } from './serveBuild';

const { values: args } = parseArgs({
  options: { dist: { type: 'string' }, only: { type: 'string' } },
  strict: false,
});
const argValue = (name: 'dist' | 'only'): string | undefined =>
  typeof args[name] === 'string' ? args[name] : undefined;

/**
 * Polls `source` in the page until it is true. (Playwright's waitForFunction with text compiles
 * it inside the page, which the pages' Content-Security-Policy forbids; evaluate does not.)
 */
async function until(page: Page, source: string, timeoutMs: number): Promise<void> {
  const end = Date.now() + timeoutMs;
  while (!(await page.evaluate(source))) {
    if (Date.now() > end) throw new Error(`still not true after ${timeoutMs} ms: ${source}`);
    await page.waitForTimeout(200);
  }
}

async function runStep(page: Page, step: ShotStep): Promise<void> {
  switch (step.kind) {
    case 'hook':
      await page.waitForFunction(() => window.ricochet !== undefined, null, { timeout: 30_000 });
      return;
    case 'click':
      await page.locator(step.selector).first().click();
      return;
    case 'select':
      await page.selectOption(step.selector, step.value);
      return;
    case 'run':
      await page.evaluate(step.source);
      return;
    case 'visible':
      await page.locator(step.selector).first().waitFor({ state: 'visible', timeout: 30_000 });
      return;
    case 'until':
      await until(page, step.source, step.timeoutMs ?? 30_000);
      return;
    case 'shootCue': {
      const state = await snap<{ balls: PoolBall[] }>(page);
      const cue = state.balls.find((b) => b.id === 0)!.position;
      // Pressed on the cloth a little behind the cue ball (not on it: that would drag the ball).
      const from = { x: cue.x - 0.5, y: cue.y };
      await dragWorld(page, from, { x: from.x - step.pull, y: cue.y });
      return;
    }
    case 'settle':
      await page.waitForTimeout(step.ms);
      return;
  }
}

async function shoot(
  browser: Awaited<ReturnType<typeof chromium.launch>>,
  base: string,
  shot: Shot,
  outDir: string,
): Promise<void> {
  const context = await browser.newContext({
    viewport: { width: shot.width, height: shot.height },
    reducedMotion: 'no-preference',
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  try {
    await page.goto(new URL(shot.path, base).href, { waitUntil: 'load' });
    for (const step of shot.steps) await runStep(page, step);
    const path = join(outDir, shot.file);
    if (shot.element) await page.locator(shot.element).first().screenshot({ path });
    else await page.screenshot({ path });
    if (errors.length > 0) throw new Error(`the page reported errors: ${errors.join('; ')}`);
    console.log(`  ${shot.file}  ${shot.width}×${shot.height}  ${shot.path}`);
  } finally {
    await context.close();
  }
}

async function main(): Promise<void> {
  const root = resolve(import.meta.dirname, '..');
  const outDir = join(root, 'docs', 'screenshots');
  const only = argValue('only')?.split(',');
  const shots = only ? SHOTS.filter((s) => only.includes(s.file)) : SHOTS;
  if (only && shots.length !== only.length) {
    const known = new Set(SHOTS.map((s) => s.file));
    throw new Error(`no such shot: ${only.filter((f) => !known.has(f)).join(', ')}`);
  }
  const site = await serveBuild(root, argValue('dist'));
  const base = site.base;
  const browser = await chromium.launch({ executablePath: findChromium(), args: CHROMIUM_ARGS });
  let failed = 0;
  try {
    console.log(`Screenshots from ${base} into docs/screenshots`);
    for (const shot of shots) {
      try {
        await shoot(browser, base, shot, outDir);
      } catch (e) {
        failed++;
        console.error(`  ${shot.file}: FAILED: ${e instanceof Error ? e.message : String(e)}`);
      }
    }
  } finally {
    await browser.close();
    await site.close();
  }
  if (failed > 0) {
    console.error(`${failed} of ${shots.length} pictures failed`);
    process.exitCode = 1;
  }
}

await main();
