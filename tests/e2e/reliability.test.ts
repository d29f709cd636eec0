/**
 * The app shell under hostile conditions, in real Chromium, for every game page (each exposes
 * `window.ricochet`, built with `hookForLoop` so `ticks` shows the fixed-step loop running):
 *
 * - no Web Audio (AudioContext deleted before any page script runs), and no audio at all (Audio
 *   deleted too): the game runs on, and a page with sound controls says sound is off;
 * - localStorage that throws on every access;
 * - a viewport resize, a live devicePixelRatio change, and a page opened at DPR 2: the canvas
 *   stays crisp (backing store = CSS size × DPR) and worldToScreen still lands on the canvas;
 * - the tab hidden and shown again: the game pauses and the gap is not replayed;
 * - corrupt saved settings: defaults plus a visible notice, other saved keys untouched;
 * - an uncaught error: shown as a visible error notice, the game runs on;
 * - prefers-reduced-motion: honoured by the theme, the game runs;
 * - garbage URL parameters (NaN, Infinity, negative dt, broken percent-encoding, markup): a
 *   visible "ignored …" notice and the defaults.
 *
 * Checks of code the pages share run on one page (SHARED_CODE_PAGE says which and why).
 * Time is driven by Playwright's fake clock (`page.clock`), so the loop's frame times are exact
 * and these tests do not depend on how busy the machine is.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
  type Browser,
  type OpenedPage,
  type Page,
} from './harness';
import { dragWorld } from './pool-helpers';

/** Pages that run a game loop and expose window.ricochet (docs/architecture.md: every game page). */
export const GAME_PAGES = ['pong.html', 'pool.html'] as const;

/**
 * The page that alone runs the checks of code every game page shares, where the other page adds
 * nothing: the sound bank without Web Audio (src/audio; Pong has the music and the effects), the
 * first sizing at devicePixelRatio 2 (each page's sizing is also checked on both pages by the
 * live resize and DPR change), the uncaught-error notice (src/app/notice.ts, also checked on the
 * index and the lab) and reduced motion (src/app/theme.css). Each page's own wiring (its loop,
 * canvas, settings, address and sound status) is checked on both.
 */
const SHARED_CODE_PAGE = 'pong.html';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser({ audio: true });
});
afterAll(async () => {
  await browser?.close();
});

type Pt = { x: number; y: number };

/**
 * Opens a game page with Playwright's fake clock and waits for its hook while the clock flows,
 * then pauses the clock: from here on the test moves time itself.
 */
async function openGame(
  name: string,
  options: Parameters<typeof openPage>[2] = {},
  query = '',
): Promise<OpenedPage> {
  const url = pageUrl(inject('baseUrl'), name) + query;
  const opened = await openPage(browser, url, { ...options, fakeClock: true });
  await waitForHook(opened.page);
  const now = await opened.page.evaluate(() => Date.now());
  await opened.page.clock.pauseAt(now + 1000);
  await opened.page.clock.runFor(100); // a few frames: start-up, first resize, first render
  return opened;
}

async function ticks(page: Page): Promise<number> {
  const t = await page.evaluate(() => window.ricochet?.ticks);
  if (typeof t !== 'number') {
    throw new Error('window.ricochet.ticks is missing: build the hook with hookForLoop(loop, …)');
  }
  return t;
}

/** Ticks run while `ms` of (fake) time pass. */
async function ticksDuring(page: Page, ms: number): Promise<number> {
  const before = await ticks(page);
  await page.clock.runFor(ms);
  return (await ticks(page)) - before;
}

/**
 * On Pool, shoots the cue ball with a real cue drag if nothing moves: a pool scene at rest sleeps
 * (its loop takes no steps until something moves), so a loop is seen stepping only in motion.
 * Pong's menu always plays behind itself.
 */
async function setInMotion(page: Page): Promise<void> {
  type Snap = {
    ball?: { position: Pt; velocity: Pt };
    balls?: { id: number; position: Pt; velocity: Pt }[];
  };
  const s = (await page.evaluate(() => window.ricochet!.state())) as Snap;
  const ball = s.ball ?? s.balls?.find((b) => b.id === 0);
  if (!ball || ball.velocity.x !== 0 || ball.velocity.y !== 0) return;
  // Press just behind the ball (outside it), pull back along −x, release: a shot along +x.
  const gap = s.ball ? 1.2 : 0.1;
  await dragWorld(
    page,
    { x: ball.position.x - gap, y: ball.position.y },
    { x: ball.position.x - gap - 2 * (gap + 0.3), y: ball.position.y },
    6,
  );
}

/** Makes sure the game loop is running and advancing; returns ticks per second. */
async function expectRunning(page: Page): Promise<number> {
  await page.evaluate(() => window.ricochet!.resume());
  await setInMotion(page);
  const n = await ticksDuring(page, 1000);
  expect(n, 'fixed steps in one second of running').toBeGreaterThan(20);
  return n;
}

/** Every number in a state snapshot is finite (no NaN sneaking out of a fallback). */
async function expectFiniteState(page: Page): Promise<void> {
  const bad = await page.evaluate(() => {
    const found: string[] = [];
    const walk = (v: unknown, path: string): void => {
      if (typeof v === 'number' && !Number.isFinite(v)) found.push(`${path}=${v}`);
      else if (Array.isArray(v)) v.forEach((x, i) => walk(x, `${path}[${i}]`));
      else if (v && typeof v === 'object') {
        for (const [k, x] of Object.entries(v)) walk(x, `${path}.${k}`);
      }
    };
    walk(JSON.parse(JSON.stringify(window.ricochet!.state())), 'state');
    return found;
  });
  expect(bad).toEqual([]);
}

/** A world point to look at: the (first) ball's position. */
async function ballPoint(page: Page): Promise<Pt> {
  const p = await page.evaluate(() => {
    const s = window.ricochet!.state() as Record<string, unknown>;
    const pick = (b: unknown): Pt | undefined => {
      const o = b as { position?: Pt; center?: Pt; x?: number; y?: number } | undefined;
      if (!o) return undefined;
      if (o.position) return o.position;
      if (o.center) return o.center;
      if (typeof o.x === 'number' && typeof o.y === 'number') return { x: o.x, y: o.y };
      return undefined;
    };
    const balls = s.balls as unknown[] | undefined;
    return pick(s.ball) ?? (Array.isArray(balls) ? pick(balls[0]) : undefined) ?? null;
  });
  if (!p) throw new Error('state() has no ball or balls[0] with a position');
  return p;
}

type CanvasInfo = { cssW: number; cssH: number; w: number; h: number; dpr: number; rect: DOMRect };

/** The largest canvas on the page (the game's). */
async function mainCanvas(page: Page): Promise<CanvasInfo> {
  return page.evaluate(() => {
    const all = Array.from(document.querySelectorAll('canvas'));
    if (all.length === 0) throw new Error('no canvas on the page');
    const c = all.reduce((a, b) =>
      b.clientWidth * b.clientHeight > a.clientWidth * a.clientHeight ? b : a,
    );
    const r = c.getBoundingClientRect();
    return {
      cssW: r.width,
      cssH: r.height,
      w: c.width,
      h: c.height,
      dpr: window.devicePixelRatio,
      rect: JSON.parse(JSON.stringify(r)) as DOMRect,
    };
  });
}

/** Backing store matches CSS size × DPR (within a pixel) and the ball is drawn on the canvas. */
async function expectCrispAndMapped(page: Page, dpr: number): Promise<void> {
  // Resize events and ResizeObserver callbacks come with the browser's real rendering frames,
  // which the fake clock does not drive: poll until the canvas has followed (each poll also
  // runs a frame of the page's loop). The wait ends as soon as it has; the long timeout is for
  // a loaded machine, where one poll (a frame and a read of the canvas) can take a second.
  const crisp = (c: CanvasInfo): boolean =>
    c.dpr === dpr && Math.abs(c.w - c.cssW * dpr) <= 1.5 && Math.abs(c.h - c.cssH * dpr) <= 1.5;
  await expect
    .poll(
      async () => {
        await page.clock.runFor(16);
        return mainCanvas(page);
      },
      { timeout: 30_000, message: `the canvas's backing store follows its CSS size × DPR ${dpr}` },
    )
    .toSatisfy(crisp);
  await page.clock.runFor(16); // one more frame so the page redraws with the new view
  const c = await mainCanvas(page);
  expect(c.dpr).toBe(dpr);
  expect(c.cssW).toBeGreaterThan(100);
  expect(c.cssH).toBeGreaterThan(100);
  expect(
    Math.abs(c.w - c.cssW * dpr),
    `canvas width ${c.w} for ${c.cssW} CSS px at DPR ${dpr}`,
  ).toBeLessThanOrEqual(1.5);
  expect(
    Math.abs(c.h - c.cssH * dpr),
    `canvas height ${c.h} for ${c.cssH} CSS px at DPR ${dpr}`,
  ).toBeLessThanOrEqual(1.5);
  const world = await ballPoint(page);
  const screen = await page.evaluate((p) => window.ricochet!.worldToScreen(p), world);
  expect(screen.x).toBeGreaterThanOrEqual(c.rect.left - 1);
  expect(screen.x).toBeLessThanOrEqual(c.rect.right + 1);
  expect(screen.y).toBeGreaterThanOrEqual(c.rect.top - 1);
  expect(screen.y).toBeLessThanOrEqual(c.rect.bottom + 1);
  const back = await page.evaluate((p) => window.ricochet!.screenToWorld(p), screen);
  expect(back.x).toBeCloseTo(world.x, 6);
  expect(back.y).toBeCloseTo(world.y, 6);
}

async function visibleNotices(page: Page): Promise<string[]> {
  return page.locator('.notice:visible').allInnerTexts();
}

describe.each(GAME_PAGES)('%s', (name) => {
  /** `it` on SHARED_CODE_PAGE, nothing on the other page. */
  const itOnSharedCodePage = (title: string, fn: () => Promise<void>): void => {
    if (name === SHARED_CODE_PAGE) it(title, fn);
  };

  it('starts cleanly, runs its fixed-step loop and owns touch on its canvas', async () => {
    const opened = await openGame(name);
    try {
      await expectRunning(opened.page);
      await expectFiniteState(opened.page);
      // touch-action: none, so dragging on the canvas never scrolls or zooms the page.
      const touchAction = await opened.page.evaluate(() => {
        const all = Array.from(document.querySelectorAll('canvas'));
        const c = all.reduce((a, b) =>
          b.clientWidth * b.clientHeight > a.clientWidth * a.clientHeight ? b : a,
        );
        return getComputedStyle(c).touchAction;
      });
      expect(touchAction).toBe('none');
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  itOnSharedCodePage('keeps working with no Web Audio (HTML5 audio only)', async () => {
    const opened = await openGame(name, {
      initScript: () => {
        const w = window as unknown as Record<string, unknown>;
        delete w.AudioContext;
        delete w.webkitAudioContext;
        delete w.OfflineAudioContext;
      },
    });
    try {
      expect(await opened.page.evaluate(() => 'AudioContext' in window)).toBe(false);
      await expectRunning(opened.page);
      await opened.page.evaluate(() => window.ricochet!.step(30));
      await expectFiniteState(opened.page);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('keeps working with no audio at all, and a page with sound says it is off', async () => {
    const opened = await openGame(name, {
      initScript: () => {
        const w = window as unknown as Record<string, unknown>;
        for (const k of ['AudioContext', 'webkitAudioContext', 'OfflineAudioContext', 'Audio']) {
          delete w[k];
        }
      },
    });
    try {
      await expectRunning(opened.page);
      await opened.page.evaluate(() => window.ricochet!.step(30));
      await expectFiniteState(opened.page);
      const text = await opened.page.evaluate(() => document.body.innerText);
      if (/\b(sound|music|mute)\b/i.test(text)) {
        expect(text, 'a page with sound controls says sound is off').toMatch(/sound (is )?off/i);
      }
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('keeps working when localStorage throws on every access', async () => {
    const opened = await openGame(name, {
      initScript: () => {
        const deny = (): never => {
          throw new DOMException('The operation is insecure.', 'SecurityError');
        };
        for (const m of ['getItem', 'setItem', 'removeItem', 'clear', 'key'] as const) {
          Object.defineProperty(Storage.prototype, m, { value: deny, configurable: true });
        }
        Object.defineProperty(window, 'localStorage', { get: deny, configurable: true });
      },
    });
    try {
      await expectRunning(opened.page);
      await expectFiniteState(opened.page);
      expect(opened.problems()).toEqual([]);
      // If the page saves settings it must say that saving is off rather than fail silently.
      const key = await opened.page.evaluate(() => window.ricochet!.settingsKey);
      if (key !== undefined) {
        expect((await visibleNotices(opened.page)).join('\n')).toMatch(/sav|storage/i);
      }
    } finally {
      await opened.close();
    }
  });

  it('stays crisp and correctly mapped after a resize and a live DPR change', async () => {
    const opened = await openGame(name, { viewport: { width: 1280, height: 720 } });
    try {
      await expectCrispAndMapped(opened.page, 1);
      await opened.page.setViewportSize({ width: 900, height: 640 });
      await opened.page.clock.runFor(200);
      await expectCrispAndMapped(opened.page, 1);
      // Change devicePixelRatio in place, as moving the window to another monitor does.
      const cdp = await opened.context.newCDPSession(opened.page);
      await cdp.send('Emulation.setDeviceMetricsOverride', {
        width: 1100,
        height: 700,
        deviceScaleFactor: 2,
        mobile: false,
      });
      await opened.page.clock.runFor(200);
      await expectCrispAndMapped(opened.page, 2);
      await expectRunning(opened.page);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  itOnSharedCodePage('opens crisp at devicePixelRatio 2 and at a projector size', async () => {
    const opened = await openGame(name, {
      viewport: { width: 1920, height: 1080 },
      deviceScaleFactor: 2,
    });
    try {
      await expectCrispAndMapped(opened.page, 2);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('pauses when the tab is hidden and does not replay the gap when shown again', async () => {
    const opened = await openGame(name);
    const { page } = opened;
    try {
      const perSecond = await expectRunning(page);
      // Emulate the tab going to the background: document.hidden + visibilitychange.
      await page.evaluate(() => {
        Object.defineProperty(document, 'hidden', { get: () => true, configurable: true });
        Object.defineProperty(document, 'visibilityState', {
          get: () => 'hidden',
          configurable: true,
        });
        document.dispatchEvent(new Event('visibilitychange'));
      });
      expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
      const hiddenState = await page.evaluate(() => JSON.stringify(window.ricochet!.state()));
      expect(await ticksDuring(page, 5000), 'steps while hidden').toBe(0);
      await page.evaluate(() => {
        Object.defineProperty(document, 'hidden', { get: () => false, configurable: true });
        Object.defineProperty(document, 'visibilityState', {
          get: () => 'visible',
          configurable: true,
        });
        document.dispatchEvent(new Event('visibilitychange'));
      });
      // Shown again: either still paused (the user resumes) or resumed without replaying the gap.
      const afterShow = await ticksDuring(page, 100);
      expect(afterShow).toBeLessThanOrEqual(Math.ceil(perSecond * 0.1) + 2);
      if (await page.evaluate(() => window.ricochet!.paused)) {
        expect(afterShow).toBe(0);
        expect(await page.evaluate(() => JSON.stringify(window.ricochet!.state()))).toBe(
          hiddenState,
        );
      }
      await page.evaluate(() => window.ricochet!.resume());
      const afterResume = await ticksDuring(page, 100);
      // 100 ms of play is ~perSecond/10 steps; replaying even a clamped 250 ms gap would be 2.5×.
      expect(afterResume).toBeGreaterThan(0);
      expect(afterResume).toBeLessThanOrEqual(Math.ceil(perSecond * 0.1) + 2);
      await expectFiniteState(page);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('shrugs off garbage URL parameters: says what it ignored, runs on the defaults', async () => {
    const garbage =
      '?%E0%A4%A=1&scene=%3Cscript%3E&mode=cheat&target=-5&speed=NaN&dt=-1&ball=1,NaN' +
      '&wall=x&method=warp&substeps=0&seed=1e999&case=%7B';
    const opened = await openGame(name, {}, garbage);
    try {
      expect((await visibleNotices(opened.page)).join('\n')).toMatch(/ignored/i);
      await expectRunning(opened.page);
      await expectFiniteState(opened.page);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  itOnSharedCodePage(
    'shows an unexpected error as a visible message and keeps running',
    async () => {
      const opened = await openGame(name);
      try {
        // An exception in an event listener is reported to window 'error' like any uncaught
        // error (a timer would be rethrown by the fake clock instead).
        await opened.page.evaluate(() => {
          const target = new EventTarget();
          target.addEventListener('boom', () => {
            throw new Error('deliberate failure from the test');
          });
          target.dispatchEvent(new Event('boom'));
        });
        await opened.page.clock.runFor(50);
        const errors = await opened.page
          .locator('.notice[data-kind="error"]:visible')
          .allInnerTexts();
        expect(errors.join('\n')).toMatch(/deliberate failure from the test/);
        await expectRunning(opened.page);
        // The one page error is the deliberate one; nothing else went wrong.
        expect(opened.pageErrors).toEqual(['Error: deliberate failure from the test']);
        expect(opened.consoleErrors).toEqual([]);
        expect(opened.failedRequests).toEqual([]);
      } finally {
        await opened.close();
      }
    },
  );

  itOnSharedCodePage('honours prefers-reduced-motion and still runs', async () => {
    const opened = await openGame(name, { reducedMotion: 'reduce' });
    try {
      const { reduce, transition } = await opened.page.evaluate(() => {
        const b = document.querySelector('button');
        return {
          reduce: matchMedia('(prefers-reduced-motion: reduce)').matches,
          transition: b ? parseFloat(getComputedStyle(b).transitionDuration) : 0,
        };
      });
      expect(reduce).toBe(true);
      expect(transition).toBeLessThan(0.001); // theme.css cuts transitions
      // Reduced motion holds Pong's attract game still and its menu sleeps
      // (e2e/pong-classroom item 15): a game started from the menu runs.
      if (name === 'pong.html')
        await opened.page.evaluate(() =>
          (window.ricochet as unknown as { start(m: string): void }).start('watch'),
        );
      await expectRunning(opened.page);
      await expectFiniteState(opened.page);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('replaces corrupt saved settings by defaults with a visible notice, losing nothing else', async (ctx) => {
    // Learn the page's settings key first.
    const probe = await openPage(browser, pageUrl(inject('baseUrl'), name));
    await waitForHook(probe.page);
    const key = await probe.page.evaluate(() => window.ricochet!.settingsKey);
    await probe.close();
    if (key === undefined) {
      ctx.skip(`${name} saves no settings (window.ricochet.settingsKey is undefined)`);
      return;
    }
    const opened = await openGame(name, {
      initScript: `(() => {
        if (sessionStorage.getItem('seeded')) return;
        sessionStorage.setItem('seeded', '1');
        localStorage.setItem(${JSON.stringify(key)}, '{"version": 1, "value": {oops');
        localStorage.setItem('ricochet:unrelated', 'keep me');
      })()`,
    });
    try {
      const notices = (await visibleNotices(opened.page)).join('\n');
      expect(notices).toMatch(/settings/i);
      expect(notices).toMatch(/default/i);
      expect(await opened.page.evaluate(() => localStorage.getItem('ricochet:unrelated'))).toBe(
        'keep me',
      );
      await expectRunning(opened.page);
      await expectFiniteState(opened.page);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('keyboard focus', () => {
  it.each(['index.html', ...GAME_PAGES, 'lab.html'])(
    '%s: Tab reaches a control and the focus is visible',
    async (name) => {
      const opened = await openPage(browser, pageUrl(inject('baseUrl'), name));
      try {
        await opened.page.keyboard.press('Tab');
        const focus = await opened.page.evaluate(() => {
          const el = document.activeElement as HTMLElement | null;
          if (!el || el === document.body) return null;
          const cs = getComputedStyle(el);
          return {
            tag: el.tagName,
            ring:
              (cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) > 0) ||
              cs.boxShadow !== 'none',
          };
        });
        expect(focus, 'something has focus after Tab').not.toBeNull();
        expect(focus!.ring, `${focus!.tag} shows a focus ring`).toBe(true);
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    },
  );
});
