/**
 * The lab's time estimates against the runs they promise, in real Chromium: the pointer comes to
 * the experiment's controls (which starts the workers and times the probe in them,
 * src/lab/probe.ts), the estimate shown for the chosen grid is read, the grid is run, and the
 * measured run is compared with it. Try it on the paper wall three times on fresh pages (across
 * them the estimate must move no more than the runs do: it once read 3 s, 21 s, 38 s and 41 s
 * for one 8.7 s run, 0.2 to 4.7 times off), then Quick once. Every wait polls a condition. The
 * figures and the load are printed for docs/lab.md.
 *
 * The lab aims at 70 % to 130 %, and most runs land there (40 of 48 in twelve files at load 12
 * to 39), but on the shared 2-core machine not every one: the probe and the run each see the load
 * of their own seconds, and the load moves between them (a Quick page took 1.51 and one 1.59
 * times its estimate as the load rose under it; with the probe's median run as the unit, one
 * Try-it page took 2.10 times, its probe in a quiet moment). So each run is held to
 * RUN_OVER_ESTIMATE and the geometric mean of the file's four runs to RUNS_OVER_ESTIMATES
 * (those twelve files: runs 0.76 to 1.59, means 0.95 to 1.33; docs/lab.md has every figure): an
 * estimate off in its model, its job work or its unit fails.
 */
import { loadavg } from 'node:os';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type {} from '../../src/app/lab/hook'; // window.ricochetLab
import { launchBrowser, openPage, pageUrl, type Browser, type Page } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
const figures: string[] = [];
afterAll(async () => {
  await browser?.close();
  if (figures.length > 0) console.log(`lab estimates against runs:\n${figures.join('\n')}`);
});

const lab = (query: string): string => pageUrl(inject('baseUrl'), `lab.html${query}`);
const load = (): string => loadavg()[0]!.toFixed(1);

type Shown = { seconds: number; source: string; line: string };

/** A run's time over the estimate shown before it, at least and at most. */
const RUN_OVER_ESTIMATE = [0.5, 2] as const;
/** The geometric mean of the file's runs over their estimates, at least and at most. */
const RUNS_OVER_ESTIMATES = [0.7, 1.4] as const;
/** Every run's time over its estimate, for RUNS_OVER_ESTIMATES. */
const ratios: number[] = [];

/** The chosen grid's estimate as the page shows it (its option's data and the visible line). */
async function shown(page: Page): Promise<Shown> {
  return page.evaluate(() => {
    const grid = document.getElementById('grid') as HTMLSelectElement;
    const opt = grid.selectedOptions[0]!;
    return {
      seconds: Number(opt.dataset.estimate),
      source: opt.dataset.source ?? '',
      line: document.getElementById('estimate')?.textContent ?? '',
    };
  });
}

/** The probe's whole time, each worker's start-up and the timed runs, as a figure. */
async function probeFigure(page: Page): Promise<string> {
  const p = await page.evaluate(() => window.ricochetLab?.probed() ?? null);
  if (!p) return 'no probe';
  const ms = (xs: readonly number[]) => xs.map((t) => Math.round(t)).join(', ');
  return `probe ${(p.readyMs / 1000).toFixed(2)} s (start-up ${ms(p.startupMs)} ms; timed runs ${p.timedMs.map(ms).join(' | ')} ms)`;
}

/** Points at the controls and waits for the probe's estimate; returns it. */
async function probedEstimate(page: Page): Promise<Shown> {
  await page.hover('#grid'); // the pointer at the controls: the page starts its workers' probe
  await expect
    .poll(async () => (await shown(page)).source, { timeout: 150_000, interval: 200 })
    .toBe('probe');
  return shown(page);
}

/** Runs the chosen grid; the run's time in seconds on the page's clock, click to end. */
async function timedRun(page: Page, timeout: number): Promise<number> {
  await page.evaluate(() => {
    const w = window as unknown as { runStart?: number; runEnd?: number };
    new MutationObserver(() => {
      const state = document.body.dataset.labState;
      if (state !== 'running' && state !== 'idle') w.runEnd ??= performance.now();
    }).observe(document.body, { attributes: true, attributeFilter: ['data-lab-state'] });
    w.runStart = performance.now();
    document.getElementById('run')!.click();
  });
  await page.waitForFunction(() => 'runEnd' in window, null, { timeout, polling: 50 });
  expect(await page.evaluate(() => document.body.dataset.labState)).toBe('done');
  return page.evaluate(() => {
    const w = window as unknown as { runStart: number; runEnd: number };
    return (w.runEnd - w.runStart) / 1000;
  });
}

describe('lab.html time estimates', () => {
  it('Try it takes about its estimate, and the estimate holds across reloads', async () => {
    const estimates: number[] = [];
    const runs: number[] = [];
    for (let k = 0; k < 3; k++) {
      const opened = await openPage(browser, lab('?scene=paper-wall&grid=scene'));
      try {
        const { page } = opened;
        // Before the touch: a figure from the page-thread calibration, or none yet.
        expect((await shown(page)).source).toMatch(/^(calibration|none)$/);
        const est = await probedEstimate(page);
        expect(est.seconds).toBeGreaterThan(0);
        // The visible line says the same figure a student reads in the option.
        expect(est.line).toMatch(
          /^This experiment: 24 cases, (\d+ s|under a second|about \d+ min), from a test run here\.$/,
        );
        const ran = await timedRun(page, 150_000);
        const ratio = ran / est.seconds;
        ratios.push(ratio);
        figures.push(
          `Try it (paper wall) #${k + 1}: estimate ${est.seconds.toFixed(2)} s, run ${ran.toFixed(2)} s, ratio ${ratio.toFixed(2)}, ${await probeFigure(page)} (load ${load()})`,
        );
        expect(ratio, figures.at(-1)).toBeGreaterThanOrEqual(RUN_OVER_ESTIMATE[0]);
        expect(ratio, figures.at(-1)).toBeLessThanOrEqual(RUN_OVER_ESTIMATE[1]);
        expect(opened.problems()).toEqual([]);
        estimates.push(est.seconds);
        runs.push(ran);
      } finally {
        await opened.close();
      }
    }
    // Across reloads the estimate moves no more than the runs themselves do (the load moves
    // between pages; once the estimates read 3 s and 41 s for runs of one length).
    const spread = (xs: number[]) => Math.max(...xs) / Math.min(...xs);
    expect(
      spread(estimates) / spread(runs),
      `${estimates.join(', ')} / ${runs.join(', ')}`,
    ).toBeLessThan(1.5);
  }, 480_000);

  it('Quick (168 cases, every scene) takes about its estimate', async () => {
    const opened = await openPage(browser, lab('?grid=quick'));
    try {
      const { page } = opened;
      const est = await probedEstimate(page);
      expect(est.line).toMatch(/^This experiment: 168 cases, /);
      const ran = await timedRun(page, 300_000);
      const ratio = ran / est.seconds;
      ratios.push(ratio);
      figures.push(
        `Quick: estimate ${est.seconds.toFixed(2)} s, run ${ran.toFixed(2)} s, ratio ${ratio.toFixed(2)}, ${await probeFigure(page)} (load ${load()})`,
      );
      expect(ratio, figures.at(-1)).toBeGreaterThanOrEqual(RUN_OVER_ESTIMATE[0]);
      expect(ratio, figures.at(-1)).toBeLessThanOrEqual(RUN_OVER_ESTIMATE[1]);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 420_000);

  it('the runs take about their estimates, as a geometric mean', () => {
    expect(ratios.length, 'no run finished').toBeGreaterThan(0);
    const mean = Math.exp(ratios.reduce((sum, r) => sum + Math.log(r), 0) / ratios.length);
    const said = `mean ${mean.toFixed(2)} of ${ratios.map((r) => r.toFixed(2)).join(', ')}`;
    figures.push(`runs over estimates: ${said}`);
    expect(mean, said).toBeGreaterThanOrEqual(RUNS_OVER_ESTIMATES[0]);
    expect(mean, said).toBeLessThanOrEqual(RUNS_OVER_ESTIMATES[1]);
  });
});
