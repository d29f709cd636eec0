/**
 * The guide step in the pool page's address. The page rewrites its address as the scene changes
 * (src/app/pool/links.ts); it used to drop `guide=STEP`, so "Copy link" shared the scene but not
 * the step a teacher was on. Now the open step is kept (and removed when the guide closes), a bad
 * `guide=` value is never written back, and a link copied while the guide is still being fetched
 * (src/app/guide/onDemand.ts) names the step the address asked for.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  launchBrowser,
  openPage,
  pageUrl,
} from './harness';
import { poolUrl, snap } from './pool-helpers';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/**
 * Before any page script: every address the page writes is recorded in `__written`, and the
 * clipboard records what "Copy link" puts on it in `__copied` (headless Chromium has no clipboard
 * a test can read without permissions; this is the same call the page makes).
 */
function recordAddresses(): void {
  const w = window as unknown as { __written: string[]; __copied: string[] };
  w.__written = [];
  w.__copied = [];
  const replace = history.replaceState.bind(history);
  history.replaceState = (data: unknown, unused: string, url?: string | URL | null) => {
    if (url != null) w.__written.push(String(url));
    replace(data, unused, url);
  };
  Object.defineProperty(navigator, 'clipboard', {
    configurable: true,
    value: {
      writeText: (text: string) => {
        w.__copied.push(text);
        return Promise.resolve();
      },
    },
  });
}

const iconUrl = () => pageUrl(inject('baseUrl'), 'favicon.svg');

type Opened = OpenedPage & { release?: () => void };

/** Opens pool.html`search`; with `holdGuide`, the guide's chunk is held until `release()`. */
async function open(search: string, holdGuide = false): Promise<Opened> {
  if (!holdGuide) {
    const o = await openPage(browser, poolUrl(search), { initScript: recordAddresses });
    await o.page.waitForFunction(() => window.ricochet !== undefined);
    return o;
  }
  let release: (() => void) | undefined;
  const held = new Promise<void>((r) => (release = r));
  // A first page with no scripts (the site's icon), then the route, then the address under
  // test: its request for the guide's chunk waits until release().
  const o = await openPage(browser, iconUrl(), { initScript: recordAddresses });
  await o.page.route(/\/assets\/mount-[^/]*\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  await o.page.goto(poolUrl(search), { waitUntil: 'domcontentloaded' });
  await o.page.waitForFunction(() => window.ricochet !== undefined);
  return Object.assign(o, { release });
}

const step = (page: Page) =>
  page.evaluate(
    () =>
      (window.ricochet as unknown as { guide?: { step(): string | null } }).guide?.step() ?? null,
  );
/** `guide=` in the page's address now ('' when absent). */
const addressGuide = (page: Page) =>
  page.evaluate(() => new URLSearchParams(location.search).getAll('guide').join('|'));
const written = (page: Page) =>
  page.evaluate(() => (window as unknown as { __written: string[] }).__written);
const copied = (page: Page) =>
  page.evaluate(() => (window as unknown as { __copied: string[] }).__copied);
const copyLink = (page: Page) =>
  page.locator('.pool-gui button', { hasText: 'copy link to this scene' }).click();
const next = (page: Page) => page.locator('.guide-nav button', { hasText: 'Next' });
/** Waits until the page has written its scene into the address (its first replaceState). */
const sceneWritten = (page: Page) =>
  expect.poll(() => page.evaluate(() => location.search)).toMatch(/scene=worksheet/);

describe('the guide step in the pool address', () => {
  it('follows Next, the step list and Close; a copied link reopens the same step and scene', async () => {
    const o = await open('?guide=q5-1');
    try {
      const { page } = o;
      await expect.poll(() => step(page)).toBe('q5-1');
      await sceneWritten(page);
      expect(await addressGuide(page)).toBe('q5-1');
      await next(page).click();
      await expect.poll(() => addressGuide(page)).toBe('q5-2');
      await page.selectOption('#guide-step', 'q4c');
      await expect.poll(() => addressGuide(page)).toBe('q4c');
      // Another page's step shown here (Q3a is on Pong): still the step the teacher is on.
      await page.selectOption('#guide-step', 'q3a');
      await expect.poll(() => addressGuide(page)).toBe('q3a');
      await page.selectOption('#guide-step', 'q5-3');
      await expect.poll(() => addressGuide(page)).toBe('q5-3');
      // The address is still a whole scene: the bounce the step ran to, paused.
      expect(await page.evaluate(() => location.search)).toMatch(/paused=1/);

      await copyLink(page);
      await expect.poll(() => copied(page)).toHaveLength(1);
      const link = new URL((await copied(page))[0]!);
      expect(link.pathname).toMatch(/\/pool\.html$/);
      expect(link.searchParams.getAll('guide')).toEqual(['q5-3']);
      type S = { overlay: { vi: unknown; vf: unknown; projection: unknown } };
      const here = await snap<S>(page);

      const again = await open(link.search);
      try {
        await expect.poll(() => step(again.page)).toBe('q5-3');
        expect((await snap<S>(again.page)).overlay).toEqual(here.overlay);
        expect(again.problems()).toEqual([]);
      } finally {
        await again.close();
      }

      await page.locator('.guide .guide-head button', { hasText: 'Close' }).click();
      await expect.poll(() => addressGuide(page)).toBe('');
      await expect.poll(() => step(page)).toBeNull();
      // Moving the scene after Close rewrites the address without the guide.
      await page.keyboard.press('.');
      await copyLink(page);
      await expect.poll(() => copied(page)).toHaveLength(2);
      expect(new URL((await copied(page))[1]!).searchParams.has('guide')).toBe(false);
      // Open again: this page's first step, back in the address.
      await page.locator('.guide .guide-head button', { hasText: 'Open' }).click();
      await expect.poll(() => addressGuide(page)).toBe('q4a');
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('switching steps quickly: the address ends on the step shown, never a stale one', async () => {
    const o = await open('?guide=q4a');
    try {
      const { page } = o;
      await expect.poll(() => step(page)).toBe('q4a');
      // Seven presses in one task (faster than any frame or the address's rate limit), then
      // three more through the real mouse; q4a + 10 steps stops at Pool's last step, `reflection`.
      await page.evaluate(() => {
        const b = [...document.querySelectorAll<HTMLButtonElement>('.guide-nav button')].find((x) =>
          x.textContent?.includes('Next'),
        );
        for (let i = 0; i < 7; i++) b!.click();
      });
      for (let i = 0; i < 3; i++) await next(page).click({ force: true });
      await expect.poll(() => step(page)).toBe('reflection');
      await expect.poll(() => addressGuide(page)).toBe('reflection');
      // Quick Back presses, then the step list: the last choice wins.
      await page.evaluate(() => {
        const b = [...document.querySelectorAll<HTMLButtonElement>('.guide-nav button')].find((x) =>
          x.textContent?.includes('Back'),
        );
        for (let i = 0; i < 4; i++) b!.click();
      });
      await page.selectOption('#guide-step', 'q4d');
      await expect.poll(() => addressGuide(page)).toBe('q4d');
      // Nothing rewrites it afterwards (frames run; the scene is paused on the step).
      await page.waitForFunction(
        () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
      );
      expect(await addressGuide(page)).toBe('q4d');
      await copyLink(page);
      await expect.poll(() => copied(page)).toHaveLength(1);
      expect(new URL((await copied(page))[0]!).searchParams.get('guide')).toBe('q4d');
    } finally {
      await o.close();
    }
  });

  it.each([
    ['?guide=q99', 'q99'],
    ['?guide=', null],
    ['?guide=%3Cb%3Eq4a%3C%2Fb%3E', '<b>q4a</b>'],
  ])(
    'a bad value %s: a notice, the first step, and the bad value never written back',
    async (search, bad) => {
      const o = await open(search);
      try {
        const { page } = o;
        await expect.poll(() => step(page)).toBe('part1');
        await expect
          .poll(() => page.locator('.notice').allTextContents())
          .toContainEqual(expect.stringMatching(/There is no guide step/));
        await sceneWritten(page);
        expect(await addressGuide(page)).toBe('part1');
        const all = await written(page);
        expect(all.length).toBeGreaterThan(0);
        for (const u of all) {
          const g = new URL(u, 'http://x/').searchParams.getAll('guide');
          expect(g, u).toEqual(['part1']);
          if (bad) expect(decodeURIComponent(u), u).not.toContain(bad);
        }
        expect(o.problems()).toEqual([]);
      } finally {
        await o.close();
      }
    },
  );

  it('Copy link while the guide is still being fetched names the step the address asked for', async () => {
    for (const [search, want] of [
      ['?guide=q4c', 'q4c'],
      ['?guide=nope', 'part1'],
    ] as const) {
      const o = await open(search, true);
      try {
        const { page } = o;
        // The guide has not arrived: its stub says Loading…, step() is not there yet.
        await expect
          .poll(() => page.locator('.guide .guide-head button').textContent())
          .toBe('Loading…');
        expect(await step(page)).toBeNull();
        await sceneWritten(page);
        expect(await addressGuide(page)).toBe(want);
        await copyLink(page);
        await expect.poll(() => copied(page)).toHaveLength(1);
        expect(new URL((await copied(page))[0]!).searchParams.getAll('guide')).toEqual([want]);
        o.release!();
        await expect.poll(() => step(page)).toBe(want);
        await expect.poll(() => addressGuide(page)).toBe(want);
        expect(o.problems()).toEqual([]);
      } finally {
        await o.close();
      }
    }
  });

  it('a guide that fails to load leaves no step in the address (none is shown)', async () => {
    const o = await openPage(browser, iconUrl(), { initScript: recordAddresses });
    try {
      const { page } = o;
      await page.route(/\/assets\/mount-[^/]*\.js$/, (route) => route.abort('failed'));
      await page.goto(poolUrl('?guide=q4b'), { waitUntil: 'domcontentloaded' });
      await expect
        .poll(() => page.locator('.notice').allTextContents())
        .toContainEqual(expect.stringMatching(/guide could not be loaded/));
      await expect.poll(() => addressGuide(page)).toBe('');
      // The page says so, and Open is there to try again.
      await expect
        .poll(() => page.locator('.guide .guide-head button', { hasText: 'Open' }).isEnabled())
        .toBe(true);
      expect(await step(page)).toBeNull();
    } finally {
      await o.close();
    }
  });
});
