/**
 * A calm screen for a class: nothing moves under the student's hands.
 *
 * - The game canvas keeps its box (position and size, CSS px) from 0.5 s after the load event
 *   through the first 6 s, and while notices appear and go: the page opens with a bad address
 *   parameter (a warning at once), the offline cache says "available offline" a few seconds in
 *   (service workers allowed here), and the test then closes every notice with its ×. The box is
 *   read in the page on every animation frame, so a shift that lasts one frame is caught.
 * - The guide's Back and Next are inside the window and on top (nothing covers their centre) on
 *   both pages at the three sizes a class uses (each step opened once, the window then resized).
 * - Nothing else on the page moves while it is built: the browser's own layout-shift entries
 *   (the Layout Instability API, what Lighthouse's "cumulative layout shift" adds up), summed from
 *   navigation to 6 s after the load event, stay within 0.02 on every page a class opens, at
 *   1280×720 and 390×844. A side column or a control row filled in by script after the first
 *   paint (the guide's header, the live numbers, the lab's scene line) scores 0.1 to 0.6 here.
 *   Pong and Pool (worksheet and table) are summed in the canvas watch above, at its three
 *   sizes and with its notices up: the same build, and a notice must not shift anything either.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type Page,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
  waitForLoopFrames,
} from './harness';

const SIZES = [
  { width: 1280, height: 720 },
  { width: 1024, height: 768 },
  { width: 390, height: 844 },
] as const;

/** Each page with one bad parameter, so a warning notice is up from the start. */
const SCENES = [
  { name: 'Pong', path: 'pong.html?seed=oops' },
  { name: 'Pool, worksheet wall', path: 'pool.html?scene=worksheet&r=oops' },
  { name: 'Pool, full table', path: 'pool.html?scene=pool&method=oops' },
] as const;

type Sample = { t: number; box: string; notices: number };

/** Runs before the page's scripts: logs the canvas's box and the notice count when either changes. */
function recordBoxes(): void {
  const log: Sample[] = [];
  (window as unknown as { __calm: Sample[] }).__calm = log;
  const tick = (): void => {
    const c = document.getElementById('canvas');
    if (c) {
      const r = c.getBoundingClientRect();
      const box = [r.x, r.y, r.width, r.height].map((v) => v.toFixed(1)).join(',');
      const notices = document.querySelectorAll('.notice').length;
      const last = log[log.length - 1];
      if (!last || last.box !== box || last.notices !== notices) {
        log.push({ t: performance.now(), box, notices });
      }
    }
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

const loadEnd = (page: Page): Promise<number> =>
  page.evaluate(() => {
    const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming;
    return nav.loadEventEnd;
  });

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

// Each case mostly watches a page for 6 s: up to `maxConcurrency` (vitest.config.ts) at once.
describe.concurrent('the game canvas does not move or resize', () => {
  for (const scene of SCENES) {
    for (const size of SIZES) {
      it(`${scene.name} at ${size.width}×${size.height}`, async ({ expect }) => {
        const opened = await openPage(browser, pageUrl(inject('baseUrl'), scene.path), {
          viewport: size,
          initScript: `(${recordBoxes.toString()})(); (${recordShifts.toString()})();`,
          serviceWorkers: 'allow',
        });
        const { page } = opened;
        try {
          await waitForHook(page);
          const loaded = await loadEnd(page);
          // The offline notice arrives once the cache is full; the first 6 s are watched whatever.
          await page.waitForFunction(
            ({ until }) =>
              performance.now() > until &&
              document.documentElement.dataset.offline === 'ready' &&
              document.querySelectorAll('.notice').length >= 2,
            { until: loaded + 6000 },
            { timeout: 40_000, polling: 100 },
          );
          // Close every notice with its ×, as a student would, and let a few frames pass.
          await page.evaluate(() => {
            for (const b of document.querySelectorAll<HTMLButtonElement>('.notice-close'))
              b.click();
          });
          await waitForLoopFrames(page, 20);
          const log = await page.evaluate(() => (window as unknown as { __calm: Sample[] }).__calm);
          const from = loaded + 500;
          const settled = log.filter((s) => s.t <= from).pop() ?? log[0]!;
          const after = log.filter((s) => s.t > from);
          // The notices really came and went while the box was watched.
          expect(after.some((s, i, a) => s.notices > (a[i - 1] ?? settled).notices)).toBe(true);
          expect(after[after.length - 1]?.notices ?? settled.notices).toBe(0);
          const [, , w, h] = settled.box.split(',').map(Number);
          expect(w).toBeGreaterThan(150);
          expect(h).toBeGreaterThan(150);
          const moves = after.filter((s) => s.box !== settled.box);
          expect(
            moves.map((s) => `${Math.round(s.t - loaded)} ms: ${s.box}`),
            `canvas box at 0.5 s: ${settled.box}`,
          ).toEqual([]);
          const shift = await layoutShift(page, loaded + 6000);
          expect(shift.total, shift.detail).toBeLessThanOrEqual(SHIFT_BUDGET);
          expect(opened.problems()).toEqual([]);
        } finally {
          await opened.close();
        }
      });
    }
  }
});

/** The guide steps whose Back / Next must be on screen, one per kind of step. */
const GUIDE_LINKS = [
  'pong.html?physics=engine&guide=part1',
  'pong.html?guide=q3b',
  'pool.html?guide=q4d',
  'pool.html?guide=q5-4',
  'pool.html?guide=predict',
] as const;

// Each step is opened once, at 1280×720, and checked there, then at the projector's 1024×768 and
// the phone's 390×844 by resizing the window: the guide's place on the page follows CSS media
// queries and the pages' resize observers, which a live resize runs as an opened page does.
describe("the guide's Back and Next are on screen and not covered", () => {
  for (const path of GUIDE_LINKS) {
    const sizes = SIZES.map((s) => `${s.width}×${s.height}`).join(', ');
    it(`${path} at ${sizes}`, async () => {
      const opened = await openPage(browser, pageUrl(inject('baseUrl'), path), {
        viewport: SIZES[0],
      });
      const { page } = opened;
      try {
        await waitForHook(page);
        await page.waitForFunction(
          () =>
            (window.ricochet as unknown as { guide?: { step(): string | null } }).guide?.step() !=
            null,
        );
        const nav = page.locator('.guide[data-open="true"] .guide-nav');
        for (const size of SIZES) {
          if (size !== SIZES[0]) await page.setViewportSize(size);
          for (const name of ['◀ Back', 'Next ▶']) {
            const button = nav.getByRole('button', { name });
            await expect
              .poll(
                () =>
                  button.evaluate((b, vp) => {
                    const r = b.getBoundingClientRect();
                    const inside =
                      r.width > 0 &&
                      r.top >= 0 &&
                      r.left >= 0 &&
                      r.bottom <= vp.height &&
                      r.right <= vp.width;
                    const top = document.elementFromPoint(
                      r.left + r.width / 2,
                      r.top + r.height / 2,
                    );
                    return inside && top !== null && b.contains(top)
                      ? 'on screen'
                      : `${JSON.stringify(r)} under ${top?.outerHTML.slice(0, 80)}`;
                  }, size),
                { message: `${name} at ${size.width}×${size.height}` },
              )
              .toBe('on screen');
          }
        }
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    });
  }
});

/** Lighthouse's target for cumulative layout shift (docs/testing.md). */
const SHIFT_BUDGET = 0.02;

/** The pages watched for layout shift alone (Pong and Pool's two scenes are in the canvas watch). */
const SHIFT_PAGES = [
  'index.html',
  'pong.html?physics=engine&guide=part1',
  'pool.html?guide=q4d',
  'lab.html',
  'findings.html',
  'teacher.html',
] as const;

type Shift = { t: number; value: number; input: boolean; sources: string[] };

/** Runs before the page's scripts: keeps every layout-shift entry with what moved. */
function recordShifts(): void {
  const log: Shift[] = [];
  (window as unknown as { __shifts: Shift[] }).__shifts = log;
  type Entry = PerformanceEntry & {
    value: number;
    hadRecentInput: boolean;
    sources: { node: Node | null; previousRect: DOMRectReadOnly; currentRect: DOMRectReadOnly }[];
  };
  new PerformanceObserver((list) => {
    for (const e of list.getEntries() as Entry[]) {
      log.push({
        t: e.startTime,
        value: e.value,
        input: e.hadRecentInput,
        sources: e.sources.map((s) => {
          const n = s.node as Element | null;
          const name = n?.id ? `#${n.id}` : `${n?.nodeName ?? '?'}.${n?.className ?? ''}`;
          const [a, b] = [s.previousRect, s.currentRect];
          return `${name} (${a.x},${a.y} ${a.width}×${a.height}) → (${b.x},${b.y} ${b.width}×${b.height})`;
        }),
      });
    }
  }).observe({ type: 'layout-shift', buffered: true });
}

/**
 * The layout shift recordShifts logged from navigation to `until` (page time, ms), bar shifts
 * right after an input (the browser marks those): the sum, and each shift with what moved.
 */
async function layoutShift(page: Page, until: number): Promise<{ total: number; detail: string }> {
  const shifts = await page.evaluate(() => (window as unknown as { __shifts: Shift[] }).__shifts);
  const counted = shifts.filter((s) => !s.input && s.t <= until);
  return {
    total: counted.reduce((sum, s) => sum + s.value, 0),
    detail: counted
      .map((s) => `${Math.round(s.t)} ms, ${s.value.toFixed(3)}: ${s.sources.join('; ')}`)
      .join('\n'),
  };
}

describe.concurrent(`layout shift from load to 6 s stays within ${SHIFT_BUDGET}`, () => {
  for (const path of SHIFT_PAGES) {
    for (const size of [SIZES[0], SIZES[2]]) {
      it(`${path} at ${size.width}×${size.height}`, async ({ expect }) => {
        const opened = await openPage(browser, pageUrl(inject('baseUrl'), path), {
          viewport: size,
          initScript: recordShifts,
          waitUntil: 'load',
        });
        const { page } = opened;
        try {
          const loaded = await loadEnd(page);
          await page.waitForFunction((until) => performance.now() > until, loaded + 6000, {
            timeout: 30_000,
            polling: 100,
          });
          const shift = await layoutShift(page, loaded + 6000);
          expect(shift.total, shift.detail).toBeLessThanOrEqual(SHIFT_BUDGET);
          expect(opened.problems()).toEqual([]);
        } finally {
          await opened.close();
        }
      });
    }
  }
});
