/**
 * lab.html in real Chromium: an experiment runs on the worker pool to completion, the chart
 * draws its points (inside the plot, each with a tooltip saying its speed, step and failure),
 * the maps their cells, the goals in plain words; a map cell opens that case in pool.html at the
 * step before it failed, with the failure marked; Cancel stops a long run part-way; the page
 * explains its methods (glossary with pseudo-code) and links a findings page that is part of the
 * build; at 390×844 nothing is wider than the screen; an uncaught error shows a notice.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import type {} from '../../src/app/lab/hook'; // window.ricochetLab
import { parseWorksheetUrl } from '../../src/app/poolUrl';
import { GLOSSARY } from '../../src/app/lab/glossary';
import { BUILT_IN_METHODS } from '../../src/lab/names';
import { buildScene } from '../../src/lab/scenes';
import {
  colourPixels,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
  type Browser,
  type OpenedPage,
  type Page,
} from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const lab = (query = ''): string => pageUrl(inject('baseUrl'), `lab.html${query}`);
const CHART_CHUNK = /\/assets\/(costChart|scalingChart)-[^/]*\.js$/;

/** Clicks Run and waits for the run to end; returns the final state. */
async function runToEnd(page: Page, timeout = 150_000): Promise<string | undefined> {
  await page.click('#run');
  await page.waitForFunction(() => document.body.dataset.labState === 'running');
  await page.waitForFunction(
    () => !['running', 'idle'].includes(document.body.dataset.labState ?? ''),
    null,
    { timeout },
  );
  return page.evaluate(() => document.body.dataset.labState);
}

describe('lab.html', () => {
  it('runs an experiment on the workers and draws a chart, maps and goals a student can read', async () => {
    const opened = await openPage(browser, lab('?scene=paper-wall&grid=scene'));
    const { page } = opened;
    try {
      // Before a run the chart says so instead of showing an empty grid.
      expect(await page.isVisible('#chart-empty')).toBe(true);
      // Each grid says how many cases it has, and how long it should take once the probe has
      // timed this machine's workers: they start when a pointer comes to the controls.
      expect(await page.textContent('#grid option[value="scene"]')).toMatch(
        /\(24 cases, timed when you use the controls\)/,
      );
      await page.hover('#grid');
      await expect
        .poll(() => page.textContent('#grid option[value="scene"]'), { timeout: 20_000 })
        .toMatch(/\(24 cases, (\d+ s|under a second|about \d+ min), from a test run here\)/);
      await page.click('#run');
      // While running, the time left comes from the measured rate.
      await page.waitForFunction(
        () => / left$/.test(document.getElementById('progress-text')!.textContent ?? ''),
        null,
        { timeout: 60_000 },
      );
      await page.waitForFunction(() => document.body.dataset.labState !== 'running', null, {
        timeout: 150_000,
      });
      expect(await page.evaluate(() => document.body.dataset.labState)).toBe('done');
      const bar = await page.evaluate(() => {
        const p = document.getElementById('progress') as HTMLProgressElement;
        return { value: p.value, max: p.max };
      });
      expect(bar.max).toBe(12 * 2); // 12 methods × 2 speeds × 1 dt
      expect(bar.value).toBe(bar.max);
      expect(await page.textContent('#grid option[value="scene"]')).toMatch(
        /, as last time here\)/,
      );
      expect(await page.isVisible('#chart-empty')).toBe(false);

      // The chart: the swept series' colour (#06d6a0) is on the canvas (polled: it redraws).
      await page.waitForFunction(() => window.ricochetLab!.chart.pointCount > 0);
      await expect
        .poll(() => colourPixels(page, 'chart', [6, 214, 160]), { timeout: 10_000 })
        .toBeGreaterThan(20);

      // No point is clipped or drawn outside the plot (the legend is outside the canvas).
      const layout = (await page.evaluate(() => window.ricochetLab!.chart.layout()))!;
      expect(layout.points.length).toBeGreaterThan(0);
      for (const p of layout.points) {
        expect(p.x - layout.radius, p.method).toBeGreaterThanOrEqual(layout.area.left);
        expect(p.x + layout.radius, p.method).toBeLessThanOrEqual(layout.area.right);
        expect(p.y - layout.radius, p.method).toBeGreaterThanOrEqual(layout.area.top);
        expect(p.y + layout.radius, p.method).toBeLessThanOrEqual(layout.area.bottom);
      }
      await page.locator('#chart').scrollIntoViewIfNeeded();
      const legend = await page.locator('#chart-legend').boundingBox();
      const canvas = await page.locator('#chart').boundingBox();
      expect(legend!.y + legend!.height).toBeLessThanOrEqual(canvas!.y + 1);

      // Hovering a point shows its speed, step and failure.
      const first = layout.points[0]!;
      await page.mouse.move(canvas!.x + first.x, canvas!.y + first.y);
      await page.waitForSelector('#chart-tip:not([hidden])');
      const tip = await page.textContent('#chart-tip');
      expect(tip).toMatch(/speed [\d.e+]+ r\/s/);
      expect(tip).toMatch(/step 1\/60 s \([\d.e+]+ radii per step\)/);
      expect(tip).toMatch(/failure: (none|went through a wall|left the table|stuck|gained)/);
      // The same points as a table, for keyboard and screen-reader users.
      expect(await page.locator('#chart-table tbody tr').count()).toBe(layout.points.length);

      // The maps: one per method, two cells each; discrete tunnels at speed, swept never fails.
      expect(await page.locator('table.map').count()).toBe(12);
      expect(await page.locator('table.map a.cell').count()).toBe(24);
      const failures = (m: string) =>
        page
          .locator(`table.map[data-method="${m}"] a.cell`)
          .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.failure));
      expect(await failures('discrete')).toContain('tunnel');
      expect(await failures('swept')).toEqual(['fine', 'fine']);

      // The goals in plain words: "Met" / "Not met here", each miss explained, no "✗ fails".
      const goals = await page.locator('#targets li.target').allTextContents();
      expect(goals.length).toBeGreaterThanOrEqual(4);
      const text = goals.join('\n');
      expect(text).not.toMatch(/✗|fails/);
      for (const g of goals) expect(g).toMatch(/^(Met|Not met here)/);
      const misses = page.locator('#targets li.target[data-holds="false"]');
      for (let i = 0; i < (await misses.count()); i++) {
        expect(await misses.nth(i).locator('.target-why').count()).toBe(1);
      }

      // A cell's link opens that case, paused, with the failure marked on the wall it crossed.
      const href = await page
        .locator('table.map[data-method="discrete"] a.cell[data-failure="tunnel"]')
        .first()
        .getAttribute('href');
      expect(href).toMatch(/^\.\/pool\.html\?scene=worksheet&/);
      expect(href).toMatch(/&mark=tunnel,-?[\d.e-]+,-?[\d.e-]+$/);
      const target = new URL(href!, page.url());
      const parsed = parseWorksheetUrl(target.search);
      expect(parsed.problems.filter((p) => !/"mark"/.test(p))).toEqual([]);
      expect(parsed.spec.method).toBe('discrete');
      expect(parsed.spec.paused).toBe(true);
      expect(parsed.spec.walls.length + 1).toBe(buildScene('paper-wall', 0).walls.length);

      await page.goto(target.href);
      await waitForHook(page);
      const state = (await page.evaluate(() => window.ricochet!.state())) as {
        ball: { position: { x: number; y: number } };
      };
      expect(state.ball.position.x).toBeCloseTo(parsed.spec.ball.x, 9);
      expect(state.ball.position.y).toBeCloseTo(parsed.spec.ball.y, 9);
      expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('cancels a long run part-way and keeps the cases done so far', async () => {
    const opened = await openPage(browser, lab());
    const { page } = opened;
    try {
      await page.selectOption('#grid', 'full');
      await page.click('#run');
      await page.waitForFunction(
        () => (document.getElementById('progress') as HTMLProgressElement).value >= 5,
        null,
        { timeout: 60_000 },
      );
      await page.click('#cancel');
      await page.waitForFunction(() => document.body.dataset.labState === 'cancelled', null, {
        timeout: 10_000,
      });
      const bar = await page.evaluate(() => {
        const p = document.getElementById('progress') as HTMLProgressElement;
        return { value: p.value, max: p.max };
      });
      expect(bar.value).toBeGreaterThanOrEqual(5);
      expect(bar.value).toBeLessThan(bar.max);
      // Nothing more can arrive: no worker holds a job (late messages are dropped).
      expect(await page.evaluate(() => window.ricochetLab!.busyWorkers())).toBe(0);
      expect(await page.textContent('#progress-text')).toMatch(/Cancelled/);
      expect(await page.isEnabled('#run')).toBe(true);
      expect(await page.locator('table.map a.cell').count()).toBeGreaterThan(0);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('fits a 390×844 phone: nothing is wider than the screen, before or after a run', async () => {
    const opened = await openPage(browser, lab('?scene=pong&grid=scene'), {
      viewport: { width: 390, height: 844 },
    });
    const { page } = opened;
    const tooWide = () =>
      page.evaluate(() => {
        const w = document.documentElement.clientWidth;
        const out: string[] = [];
        if (document.documentElement.scrollWidth > w)
          out.push(`page ${document.documentElement.scrollWidth}`);
        for (const e of document.querySelectorAll<HTMLElement>('main > *, main > * > *')) {
          const r = e.getBoundingClientRect();
          if (r.right > w + 0.5 || r.left < -0.5)
            out.push(`${e.tagName}.${e.className} ${Math.round(r.left)}–${Math.round(r.right)}`);
        }
        return out;
      });
    try {
      expect(await tooWide()).toEqual([]);
      expect(await runToEnd(page)).toBe('done');
      await page.waitForSelector('table.map a.cell');
      expect(await tooWide()).toEqual([]);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('runs a small scaling experiment on the workers and charts cost against n per method', async () => {
    // Issue 12 item 5: the chart existed and was tested only on fed rows; nothing ran the gas.
    const opened = await openPage(browser, lab('?scaling=8,16'));
    const { page } = opened;
    try {
      await page.waitForFunction(() => window.ricochetLab);
      expect(await page.isVisible('#scaling')).toBe(true);
      expect(await page.textContent('#scaling-sizes option:checked')).toMatch(/n = 8, 16/);
      expect(await page.isVisible('#scaling-status')).toBe(true); // "No results yet"
      await page.click('#scaling-run');
      await page.waitForFunction(() => document.body.dataset.scalingState === 'running');
      expect(await page.isEnabled('#scaling-cancel')).toBe(true);
      expect(await page.isDisabled('#run')).toBe(true); // one experiment at a time
      await page.waitForFunction(() => document.body.dataset.scalingState !== 'running', null, {
        timeout: 150_000,
      });
      expect(await page.evaluate(() => document.body.dataset.scalingState)).toBe('done');
      expect(await page.isEnabled('#run')).toBe(true);
      const rows = await page.evaluate(() => window.ricochetLab!.scaling());
      expect(rows).toHaveLength(2 * BUILT_IN_METHODS.length);
      for (const m of BUILT_IN_METHODS) {
        const mine = rows.filter((r) => r.method === m);
        expect(
          mine.map((r) => r.n).sort((a, b) => a - b),
          m,
        ).toEqual([8, 16]);
        for (const r of mine) {
          expect(r.error, m).toBeUndefined();
          expect(r.nsPerSimSecond, m).toBeGreaterThan(0);
          expect(r.escapes, m).toBe(0);
        }
      }
      // The chart draws two points for every method, and says each method's growth.
      await expect
        .poll(() => page.evaluate(() => window.ricochetLab!.scalingChart()), { timeout: 20_000 })
        .toEqual(Object.fromEntries(BUILT_IN_METHODS.map((m) => [m, 2])));
      await expect
        .poll(() => colourPixels(page, 'scaling-chart', [6, 214, 160]), { timeout: 10_000 })
        .toBeGreaterThan(20);
      expect(await page.isVisible('#scaling-status')).toBe(false);
      expect(await page.textContent('#scaling-caption')).toMatch(/swept -?\d/);
      expect(await page.locator('#scaling-table tbody tr').count()).toBe(
        2 * BUILT_IN_METHODS.length,
      );
      expect(await page.textContent('#scaling-progress-text')).toMatch(/^Done: 24 cases/);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('cancels a scaling run part-way', async () => {
    const opened = await openPage(browser, lab('?scaling=1000'));
    const { page } = opened;
    try {
      await page.waitForFunction(() => window.ricochetLab);
      await page.click('#scaling-run');
      await page.waitForFunction(() => document.body.dataset.scalingState === 'running');
      await page.click('#scaling-cancel');
      await page.waitForFunction(() => document.body.dataset.scalingState === 'cancelled', null, {
        timeout: 30_000,
      });
      expect(await page.textContent('#scaling-progress-text')).toMatch(
        /^Cancelled after \d+ cases/,
      );
      expect(await page.evaluate(() => window.ricochetLab!.busyWorkers())).toBe(0);
      expect(await page.isEnabled('#scaling-run')).toBe(true);
    } finally {
      await opened.close();
    }
  });

  it('a chart chunk that fails to load says so, and every result is still in the tables and maps', async () => {
    // The chart chunks blocked (a class proxy, a first visit offline): a clear message, and
    // every result still in the tables and the maps.
    const opened = await openPage(browser, lab('?scene=wedge-30&grid=scene'));
    const { page } = opened;
    try {
      await opened.context.route(CHART_CHUNK, (route) => route.abort('blockedbyclient'));
      await page.waitForFunction(() => window.ricochetLab);
      const row = {
        n: 16,
        method: 'swept',
        steps: 300,
        simSeconds: 5,
        ms: 20,
        nsPerSimSecond: 4e6,
        contacts: 120,
        contactsPerSecond: 6000,
        maxOverlap: -0.1,
        escapes: 0,
        energyDrift: 1e-16,
        energyDriftPerContact: 1e-18,
        cappedSteps: 0,
      } as const;
      await page.evaluate((r) => window.ricochetLab!.showScaling([r, { ...r, n: 100 }]), row);
      await expect
        .poll(() => page.textContent('#scaling-status'), { timeout: 20_000 })
        .toMatch(
          /^The chart could not be loaded \(.+\)\. Every result is still in the table below/,
        );
      expect(await page.locator('#scaling-table tbody tr').count()).toBe(2);

      expect(await runToEnd(page)).toBe('done');
      await expect
        .poll(() => page.textContent('#chart-empty'), { timeout: 20_000 })
        .toMatch(/^The chart could not be loaded .*in the table below and in the maps/);
      expect(await page.isVisible('#chart-empty')).toBe(true);
      expect(
        await page.evaluate(
          () => (document.querySelector('.chart-points') as HTMLDetailsElement).open,
        ),
      ).toBe(true);
      expect(await page.locator('#chart-table tbody tr').count()).toBeGreaterThan(0);
      expect(await page.locator('table.map a.cell').count()).toBe(24);
      expect(opened.pageErrors).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

// The page as it loads, before any run: one page for its read-only checks. The glossary check
// follows the findings link away and the notice check adds notices: `atRest` reloads the page
// (same context) when a check before left it elsewhere or with a notice, and each check reads
// only the problems that came after it started.
describe('lab.html at rest', () => {
  let opened: OpenedPage;
  const fetched: string[] = [];
  beforeAll(async () => {
    opened = await openPage(browser, lab());
    opened.page.on('request', (r) => fetched.push(r.url()));
  });
  afterAll(async () => {
    await opened?.close();
  });
  async function atRest(): Promise<Page> {
    const { page } = opened;
    const notices = await page.evaluate(
      () => document.querySelectorAll('.notice[data-kind="error"]').length,
    );
    if (page.url() !== lab() || notices > 0) {
      fetched.length = 0;
      await page.goto(lab());
    }
    return page;
  }
  const problemsFrom = (n: number) => opened.problems().slice(n);

  it('loads no chart code while there is nothing to draw (the page stays inside its weight)', async () => {
    const page = await atRest();
    const from = opened.problems().length;
    await expect
      .poll(() => page.evaluate(() => window.ricochetLab?.calibration() ?? null), {
        timeout: 20_000,
      })
      .not.toBeNull();
    const all = await page.evaluate(() =>
      performance.getEntriesByType('resource').map((e) => e.name),
    );
    expect([...all, ...fetched].filter((u) => CHART_CHUNK.test(u))).toEqual([]);
    expect(await page.textContent('#chart-empty')).toMatch(/No results yet/);
    expect(problemsFrom(from)).toEqual([]);
  });

  it('explains every method with pseudo-code, and links findings rendered into the build', async () => {
    const page = await atRest();
    const from = opened.problems().length;
    // The glossary's content is checked as data (tests/app/lab/glossary.test.ts); here, that
    // the page shows every entry, each with its methods and its pseudo-code.
    const shown = await page
      .locator('#glossary .glossary-entry')
      .evaluateAll((els) => els.map((e) => (e as HTMLElement).dataset.methods));
    expect(shown).toEqual(GLOSSARY.map((e) => e.methods.join(' ')));
    const codes = await page.locator('#glossary pre.pseudo').allTextContents();
    expect(codes.map((c) => c.split('\n').length)).toEqual(GLOSSARY.map((e) => e.code.length));
    // The plain-language findings are on the page, and the full findings are a built page.
    expect(await page.textContent('main')).toMatch(/What we found, in plain words/);
    const link = page.locator('a[href="./findings.html"]').first();
    await link.click();
    await page.waitForURL(/findings\.html$/);
    expect(await page.locator('h1').textContent()).toMatch(/findings/i);
    expect(await page.locator('#what-we-found-in-plain-words').count()).toBe(1);
    // docs/lab.md rendered: its headings and tables, no Markdown left over.
    expect(await page.locator('#where-each-method-fails').count()).toBe(1);
    expect(await page.locator('.prose table').count()).toBeGreaterThan(2);
    const html = await page.content();
    expect(html).not.toMatch(/<!--\s*markdown:|^\| ?method ?\|/m);
    expect(problemsFrom(from)).toEqual([]);
  });

  it('shows a notice for an uncaught error and an unhandled rejection', async () => {
    const page = await atRest();
    await page.evaluate(() => {
      setTimeout(() => {
        throw new Error('deliberate lab error');
      });
      void Promise.reject(new Error('deliberate lab rejection'));
    });
    await page.waitForFunction(
      () => document.querySelectorAll('.notice[data-kind="error"]').length >= 2,
    );
    const notices = (await page.locator('.notice[data-kind="error"]').allTextContents()).join('\n');
    expect(notices).toMatch(/deliberate lab error/);
    expect(notices).toMatch(/deliberate lab rejection/);
  });
});
