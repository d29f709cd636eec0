/**
 * The Pool page's layout with the Worksheet guide, read from bounding boxes.
 *
 * - 1280×720 with the guide open: the construction inset used to be partly below the fold (the
 *   guide's box, the status and the inset were taller than the side column). Now the table, the
 *   guide (with its Back / Next row) and the inset all lie inside the screen and apart.
 * - 1024×768: the small table left a large empty space under it. Now the side column is
 *   narrower (a wider table) and the inset fills the room under the table (on the full table,
 *   which has no inset, the Contacts log does).
 * - 390×844: one column, nothing wider than the phone, the guide's row of buttons on one line.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Browser, type OpenedPage, type Page, launchBrowser, openPage } from './harness';
import { poolUrl } from './pool-helpers';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

type Box = { x: number; y: number; width: number; height: number };
type Boxes = {
  stage: Box;
  status: Box;
  guide: Box;
  nav: Box;
  next: Box;
  inset: Box;
  main: Box;
  viewport: { width: number; height: number };
  scrollWidth: number;
};

async function open(search: string, width: number, height: number): Promise<OpenedPage> {
  const o = await openPage(browser, poolUrl(search), { viewport: { width, height } });
  await o.page.waitForFunction(() => window.ricochet !== undefined);
  return o;
}

/** The boxes once the guide shows `step` and the layout has settled (two equal readings). */
async function boxes(page: Page, step: string): Promise<Boxes> {
  await expect
    .poll(() =>
      page.evaluate(
        () =>
          (window.ricochet as unknown as { guide?: { step(): string | null } }).guide?.step() ??
          null,
      ),
    )
    .toBe(step);
  const read = () =>
    page.evaluate(() => {
      const box = (sel: string): Box => {
        const el = document.querySelector(sel);
        if (!el) throw new Error(`no ${sel}`);
        const r = el.getBoundingClientRect();
        return { x: r.x, y: r.y, width: r.width, height: r.height };
      };
      const next = [...document.querySelectorAll('.guide-nav button')].find((b) =>
        b.textContent?.includes('Next'),
      );
      if (!next) throw new Error('no Next button');
      const n = next.getBoundingClientRect();
      return {
        stage: box('#stage'),
        status: box('#status'),
        guide: box('.guide'),
        nav: box('.guide-nav'),
        next: { x: n.x, y: n.y, width: n.width, height: n.height },
        inset: box('#inset-stage'),
        main: box('#pool-main'),
        viewport: { width: innerWidth, height: innerHeight },
        scrollWidth: document.documentElement.scrollWidth,
      };
    });
  let last = await read();
  await expect
    .poll(async () => {
      const now = await read();
      const same = JSON.stringify(now) === JSON.stringify(last);
      last = now;
      return same;
    })
    .toBe(true);
  return last;
}

const inside = (b: Box, v: { width: number; height: number }) => {
  expect(b.x).toBeGreaterThanOrEqual(0);
  expect(b.y).toBeGreaterThanOrEqual(0);
  expect(b.x + b.width).toBeLessThanOrEqual(v.width + 0.5);
  expect(b.y + b.height).toBeLessThanOrEqual(v.height + 0.5);
};
const apart = (a: Box, b: Box) => {
  const overlapX = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
  const overlapY = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
  expect(overlapX <= 0.5 || overlapY <= 0.5, JSON.stringify({ a, b })).toBe(true);
};
const within = (inner: Box, outer: Box) => {
  expect(inner.x).toBeGreaterThanOrEqual(outer.x - 0.5);
  expect(inner.y).toBeGreaterThanOrEqual(outer.y - 0.5);
  expect(inner.x + inner.width).toBeLessThanOrEqual(outer.x + outer.width + 0.5);
  expect(inner.y + inner.height).toBeLessThanOrEqual(outer.y + outer.height + 0.5);
};

describe('pool layout with the guide open', () => {
  it.each(['q5-4', 'q4a', 'predict'])(
    '1280×720, %s: the table, the guide with Next, and the inset all on screen and apart',
    async (step) => {
      const o = await open(`?guide=${step}`, 1280, 720);
      try {
        const b = await boxes(o.page, step);
        for (const k of ['stage', 'status', 'guide', 'inset'] as const) inside(b[k], b.viewport);
        apart(b.stage, b.guide);
        apart(b.stage, b.inset);
        apart(b.guide, b.inset);
        apart(b.status, b.guide);
        // The table keeps its size: the scene column is the screen less a 390 px side column.
        expect(b.stage.width).toBeGreaterThan(800);
        // Back / Next stay in sight inside the guide's box, however long the step.
        within(b.next, b.guide);
        // The inset: big enough to read once there is a bounce (Q5), one short box before.
        if (step === 'q5-4') expect(b.inset.height).toBeGreaterThanOrEqual(200);
        else expect(b.inset.height).toBeLessThan(130);
        // The guide's box gets what the inset leaves: more than half the screen's height.
        expect(b.guide.height).toBeGreaterThan(300);
        expect(b.scrollWidth).toBeLessThanOrEqual(1280);
        expect(o.problems()).toEqual([]);
      } finally {
        await o.close();
      }
    },
  );

  it('the inset grows back to full size when the prediction is revealed (the bounce appears)', async () => {
    const o = await open('?guide=predict', 1280, 720);
    try {
      const before = await boxes(o.page, 'predict');
      await o.page.click('[data-predict-action="reveal"]');
      await expect
        .poll(() =>
          o.page.locator('#inset-stage').evaluate((e) => e.getBoundingClientRect().height),
        )
        .toBeGreaterThanOrEqual(200);
      const after = await boxes(o.page, 'predict');
      expect(after.inset.height).toBeGreaterThan(before.inset.height + 80);
      inside(after.inset, after.viewport);
      inside(after.guide, after.viewport);
      apart(after.guide, after.inset);
    } finally {
      await o.close();
    }
  });

  it('1024×768: a wider table, the inset filling the room under it, the guide beside', async () => {
    for (const step of ['q5-4', 'q4a']) {
      const o = await open(`?guide=${step}`, 1024, 768);
      try {
        const b = await boxes(o.page, step);
        // The old layout: a 588 px table in a column beside a 390 px side column.
        expect(b.stage.width).toBeGreaterThan(620);
        // The inset is under the table, as wide, and reaches the foot of the screen.
        expect(b.inset.y).toBeGreaterThan(b.status.y + b.status.height - 0.5);
        expect(Math.abs(b.inset.width - b.stage.width)).toBeLessThan(1);
        expect(b.inset.height).toBeGreaterThan(180);
        expect(b.viewport.height - (b.inset.y + b.inset.height)).toBeLessThan(30);
        for (const k of ['stage', 'status', 'guide', 'inset'] as const) inside(b[k], b.viewport);
        apart(b.guide, b.inset);
        apart(b.guide, b.stage);
        within(b.next, b.guide);
        expect(b.scrollWidth).toBeLessThanOrEqual(1024);
      } finally {
        await o.close();
      }
    }
  });

  it('1024×768 without the guide: the same, no empty space under the table', async () => {
    const o = await open('?paused=1', 1024, 768);
    try {
      await o.page.locator('.guide .guide-head button', { hasText: 'Open' }).waitFor();
      const b = await o.page.evaluate(() => {
        const r = (s: string) => document.querySelector(s)!.getBoundingClientRect().toJSON() as Box;
        return { stage: r('#stage'), inset: r('#inset-stage'), h: innerHeight };
      });
      expect(b.stage.width).toBeGreaterThan(620);
      expect(b.inset.y).toBeGreaterThan(b.stage.y + b.stage.height);
      expect(b.h - (b.inset.y + b.inset.height)).toBeLessThan(30);
    } finally {
      await o.close();
    }
  });

  it('1024×768, the full table (no inset): the Contacts log fills the room; back on the wall, the inset', async () => {
    const o = await open('?scene=pool&paused=1', 1024, 768);
    try {
      const { page } = o;
      const read = () =>
        page.evaluate(() => {
          const r = (s: string) => document.querySelector(s)!.getBoundingClientRect();
          const stage = r('#stage');
          const log = r('#log-panel');
          return {
            logParent: document.getElementById('log-panel')!.parentElement!.id,
            insetParent: document.getElementById('inset-stage')!.parentElement!.id,
            logBelowStage: log.y > stage.y + stage.height,
            gapUnder: innerHeight - (log.y + log.height),
            logHeight: log.height,
          };
        });
      await expect.poll(read).toMatchObject({ logParent: 'pool-main', logBelowStage: true });
      const t = await read();
      expect(t.gapUnder).toBeLessThan(30);
      expect(t.logHeight).toBeGreaterThan(140);
      await page.locator('#tab-worksheet').click();
      await expect.poll(read).toMatchObject({ logParent: 'pool-side', insetParent: 'pool-main' });
      await page.locator('#tab-pool').click();
      await expect.poll(read).toMatchObject({ logParent: 'pool-main', insetParent: 'pool-side' });
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('390×844: one column, nothing wider than the phone, Back and Next on one row', async () => {
    const o = await open('?guide=q5-4', 390, 844);
    try {
      const b = await boxes(o.page, 'q5-4');
      expect(b.scrollWidth).toBeLessThanOrEqual(390);
      expect(b.stage.width).toBeGreaterThan(360);
      // Scene, status, guide, inset, top to bottom.
      expect(b.status.y).toBeGreaterThanOrEqual(b.stage.y + b.stage.height);
      expect(b.guide.y).toBeGreaterThanOrEqual(b.status.y + b.status.height);
      expect(b.inset.y).toBeGreaterThanOrEqual(b.guide.y + b.guide.height);
      expect(b.inset.height).toBeGreaterThanOrEqual(200);
      within(b.next, b.guide);
      const rows = await o.page
        .locator('.guide-nav button:visible')
        .evaluateAll((bs) => new Set(bs.map((x) => Math.round(x.getBoundingClientRect().y))).size);
      expect(rows).toBe(1);
    } finally {
      await o.close();
    }
  });
});
