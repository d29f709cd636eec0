/**
 * pong.html as a class uses it (issue 10): a projector at 1024×768 with the debugger, keys after
 * panel clicks, "Show me" inside a 1-player game, phones upright and on their side, tab order,
 * contrast, reduced motion. Each check failed on main before this work (the item is named).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type Page,
  frames,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';

type Snap = {
  mode: string;
  phase: string;
  paused: boolean;
  score: [number, number];
  steps: number;
  bugs: Record<string, boolean>;
  demo: string | null;
  paddles: [{ min: { y: number }; max: { y: number } }, unknown];
  physics: string;
};
const snap = (page: Page): Promise<Snap> => page.evaluate(() => window.ricochet!.state() as never);
const url = (q = ''): string => pageUrl(inject('baseUrl'), `pong.html${q}`);

/** Steps (paused) until the rally is in play, then resumes. */
async function untilPlay(page: Page): Promise<void> {
  await page.evaluate(() => {
    const r = window.ricochet!;
    for (let i = 0; i < 400 && (r.state() as Snap).phase !== 'play'; i++) r.step(1);
    r.resume();
  });
}

function rect(page: Page, selector: string) {
  return page.locator(selector).evaluate((e) => {
    const r = e.getBoundingClientRect();
    return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, h: r.height, w: r.width };
  });
}

/** The field as drawn: its goal-to-goal and wall-to-wall extent in page pixels. */
async function fieldBox(page: Page) {
  return page.evaluate(() => {
    const r = window.ricochet!;
    const s = r.state() as { field: { width: number; height: number } };
    const a = r.worldToScreen({ x: -s.field.width / 2, y: -s.field.height / 2 });
    const b = r.worldToScreen({ x: s.field.width / 2, y: s.field.height / 2 });
    return {
      top: Math.min(a.y, b.y),
      bottom: Math.max(a.y, b.y),
      left: Math.min(a.x, b.x),
      right: Math.max(a.x, b.x),
    };
  });
}

function luminance(rgb: string): number {
  const [r, g, b] = (rgb.match(/\d+(\.\d+)?/g) ?? []).slice(0, 3).map((v) => {
    const c = Number(v) / 255;
    return c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  }) as [number, number, number];
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}
const contrast = (a: string, b: string): number => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (hi + 0.05) / (lo + 0.05);
};

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

describe('pong.html in a classroom', () => {
  it('item 1: at 1024×768, D mid-rally keeps the field in view, pauses, and the debugger scrolls on its own', async () => {
    const opened = await openPage(browser, url(), { viewport: { width: 1024, height: 768 } });
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.click('#start-1p');
      await untilPlay(page);
      await page.keyboard.press('KeyD');
      await expect.poll(() => page.locator('#side').isVisible()).toBe(true);
      // The game does not run on unseen: opening the debugger paused it, and says so.
      expect((await snap(page)).paused).toBe(true);
      await expect.poll(() => page.locator('#paused-why').textContent()).toMatch(/debugger/);
      const steps = (await snap(page)).steps;
      await frames(page, 10);
      expect((await snap(page)).steps).toBe(steps);
      // The field: inside the viewport, at least half the stage's height or width.
      const stage = await rect(page, '#stage');
      const field = await fieldBox(page);
      expect(field.top).toBeGreaterThanOrEqual(stage.top - 1);
      expect(field.bottom).toBeLessThanOrEqual(Math.min(stage.bottom, 768) + 1);
      expect(
        Math.max((field.bottom - field.top) / stage.h, (field.right - field.left) / stage.w),
      ).toBeGreaterThan(0.5);
      // The first screen holds the whole game (the page scrolls on only to the "Your code"
      // panel below it); the debugger scrolls inside its own panel.
      expect((await rect(page, '#layout')).bottom).toBeLessThanOrEqual(768 + 1);
      expect(await page.evaluate(() => window.scrollY)).toBe(0);
      const side = await page.locator('#side').evaluate((e) => ({
        overflow: getComputedStyle(e).overflowY,
        scrolls: e.scrollHeight > e.clientHeight,
        bottom: e.getBoundingClientRect().bottom,
      }));
      expect(side.overflow).toBe('auto');
      expect(side.scrolls).toBe(true);
      expect(side.bottom).toBeLessThanOrEqual(768 + 1);
      // Projector mode: larger type (full screen when the browser allows it).
      const before = await page.evaluate(() => getComputedStyle(document.documentElement).fontSize);
      await page.click('#btn-projector');
      await expect
        .poll(() => page.evaluate(() => document.documentElement.classList.contains('projector')))
        .toBe(true);
      const after = await page.evaluate(() => getComputedStyle(document.documentElement).fontSize);
      expect(parseFloat(after)).toBeGreaterThan(parseFloat(before));
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('item 2: keys work after lil-gui clicks; Space presses a focused button', async () => {
    const opened = await openPage(browser, url());
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.click('#start-1p');
      await page.click('#btn-debug');
      // (Opening the debugger pauses a rally in play; start from a running game.)
      await page.evaluate(() => window.ricochet!.resume());
      // Tick "Check, then move" (focus stays on the checkbox), then P must still pause.
      await page.locator('#gui .lil-controller.lil-boolean input').first().click();
      await expect.poll(async () => (await snap(page)).bugs.checkBeforeMove).toBe(true);
      const wasPaused = (await snap(page)).paused;
      await page.keyboard.press('KeyP');
      await expect.poll(async () => (await snap(page)).paused).toBe(!wasPaused);
      // Holding W still moves the paddle (it used to move 0.00).
      const y0 = await page.evaluate(() => {
        const p = (window.ricochet!.state() as Snap).paddles[0];
        return (p.min.y + p.max.y) / 2;
      });
      await page.keyboard.down('KeyW');
      await page.evaluate(() => window.ricochet!.step(30));
      await page.keyboard.up('KeyW');
      const y1 = await page.evaluate(() => {
        const p = (window.ricochet!.state() as Snap).paddles[0];
        return (p.min.y + p.max.y) / 2;
      });
      expect(y1 - y0).toBeGreaterThan(2);
      // After a "Show me" click, "." steps (the demo says "Step:").
      await page
        .locator('#gui .lil-controller.lil-function button', { hasText: 'Discrete step' })
        .click();
      await expect.poll(async () => (await snap(page)).demo).toBe('discreteStep');
      const s0 = (await snap(page)).steps;
      await page.keyboard.press('Period');
      await expect.poll(async () => (await snap(page)).steps).toBe(s0 + 1);
      // Space on the focused Resume button presses it (it used to be swallowed by the game).
      await page.focus('#resume');
      await page.keyboard.press('Space');
      await expect.poll(async () => (await snap(page)).paused).toBe(false);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('item 12: a "Show me" demo inside a 1-player game gives the game back on Resume', async () => {
    const opened = await openPage(browser, url('?seed=3'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.click('#start-1p');
      await page.evaluate(() => {
        const r = window.ricochet!;
        for (let i = 0; i < 800; i++) {
          const s = r.state() as Snap;
          if (s.score[0] + s.score[1] > 0) break;
          r.step(10);
        }
      });
      const before = await snap(page);
      expect(before.score[0] + before.score[1]).toBe(1);
      await page.click('#btn-debug');
      await page
        .locator('#gui .lil-controller.lil-function button', { hasText: 'No position correction' })
        .click();
      await expect.poll(async () => (await snap(page)).demo).toBe('noPositionCorrection');
      const during = await snap(page);
      expect(during.mode).toBe('1p');
      expect(during.bugs.noPositionCorrection).toBe(true);
      await page.click('#resume');
      await expect.poll(async () => (await snap(page)).paused).toBe(false);
      const after = await snap(page);
      expect(after.mode).toBe('1p');
      expect(after.demo).toBeNull();
      expect(after.score).toEqual(before.score);
      expect(Object.values(after.bugs).some(Boolean)).toBe(false);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('item 9: a phone upright and on its side: the field fills the screen, the menu fits, touch hints only', async () => {
    const context = await browser.newContext({
      viewport: { width: 390, height: 844 },
      hasTouch: true,
      isMobile: true,
      deviceScaleFactor: 2,
    });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    try {
      await page.goto(url());
      await waitForHook(page);
      // The menu is whole: inside the screen and nothing hidden in a scroll.
      const menu = await page.locator('#menu').evaluate((e) => ({
        top: e.getBoundingClientRect().top,
        bottom: e.getBoundingClientRect().bottom,
        clipped: e.scrollHeight > e.clientHeight + 1,
      }));
      expect(menu.top).toBeGreaterThanOrEqual(0);
      expect(menu.bottom).toBeLessThanOrEqual(844);
      expect(menu.clipped).toBe(false);
      // Touch hints, not key hints or "one keyboard".
      expect(await page.locator('#start-2p').innerText()).not.toMatch(/keyboard/);
      expect(await page.locator('.pong-keys.keys-only').isVisible()).toBe(false);
      expect(await page.locator('.pong-keys.touch-only').isVisible()).toBe(true);
      // The field: turned upright, and most of the stage (it used to be a fifth of the screen).
      await page.tap('#start-1p');
      const stage = await rect(page, '#stage');
      const field = await fieldBox(page);
      expect(
        await page.evaluate(
          () => (window.ricochet as unknown as { view(): { rotated: boolean } }).view().rotated,
        ),
      ).toBe(true);
      expect((field.bottom - field.top) / stage.h).toBeGreaterThan(0.6);
      expect(field.bottom - field.top).toBeGreaterThan(844 / 2);
      expect(await page.locator('#announce').textContent({ timeout: 5000 })).not.toMatch(/W and S/);
      // On its side (844×390): the menu still fits.
      await page.setViewportSize({ width: 844, height: 390 });
      await page.evaluate(() => (window.ricochet as unknown as { menu(): void }).menu());
      await expect
        .poll(() =>
          page
            .locator('#menu')
            .evaluate(
              (e) =>
                e.scrollHeight <= e.clientHeight + 1 && e.getBoundingClientRect().bottom <= 390,
            ),
        )
        .toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });

  it('item 15: Tab reaches the menu first, red text reads on panels, reduced motion stills the attract game', async () => {
    const opened = await openPage(browser, url(), { reducedMotion: 'reduce' });
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.keyboard.press('Tab');
      expect(await page.evaluate(() => document.activeElement?.id)).toBe('start-1p');
      // The attract game behind the menu holds still, and the field sleeps (draws nothing) until
      // something changes: the 20 frames pass with the loop's frame count unmoved.
      await page.waitForFunction(() => window.ricochet?.sleeping === true); // after the Tab's frame
      const steps = (await snap(page)).steps;
      const loopFrames = await page.evaluate(() => window.ricochet?.frames);
      await frames(page, 20);
      expect((await snap(page)).steps).toBe(steps);
      expect(await page.evaluate(() => window.ricochet?.sleeping)).toBe(true);
      expect(await page.evaluate(() => window.ricochet?.frames)).toBe(loopFrames);
      // Red on the debugger's panels: at least 4.5:1.
      await page.evaluate(() =>
        (window.ricochet as unknown as { start(m: string): void }).start('2p'),
      );
      await page.click('#btn-debug');
      await page.locator('#gui .lil-controller.lil-boolean input').first().click();
      const colours = await page
        .locator('#bug-list li.on strong')
        .first()
        .evaluate((e) => ({
          fg: getComputedStyle(e).color,
          bg: getComputedStyle(e.closest('.panel')!).backgroundColor,
        }));
      expect(contrast(colours.fg, colours.bg)).toBeGreaterThanOrEqual(4.5);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  // Review of issue 14: on a 390 px phone the Physics select cut "engine (Box2D via planck.js)"
  // short. A <select> does not report its text overflowing (scrollWidth = clientWidth), so each
  // select is measured against a copy of itself sized to its widest option (`width: auto`, the
  // same parent and rules): the real one must be at least that wide. Buttons: scrollWidth.
  for (const viewport of [
    { width: 390, height: 844 },
    { width: 1024, height: 768 },
  ]) {
    it(`every control reads whole at ${viewport.width}×${viewport.height}, the game's and side by side's`, async () => {
      const phone = viewport.width < 500;
      const context = await browser.newContext({
        viewport,
        hasTouch: phone,
        isMobile: phone,
        serviceWorkers: 'block',
      });
      const page = await context.newPage();
      const errors: string[] = [];
      page.on('pageerror', (e) => errors.push(e.message));
      const cut = () =>
        page.evaluate(() =>
          [...document.querySelectorAll<HTMLElement>('select, button')]
            .filter((e) => e.checkVisibility())
            .flatMap((e) => {
              const r = e.getBoundingClientRect();
              let need = e.scrollWidth;
              let has = e.clientWidth;
              if (e instanceof HTMLSelectElement) {
                const copy = e.cloneNode(true) as HTMLSelectElement;
                copy.style.cssText =
                  'position:absolute;visibility:hidden;width:auto;min-width:0;max-width:none;flex:none';
                e.parentElement!.append(copy);
                need = copy.offsetWidth;
                copy.remove();
                has = e.offsetWidth;
              }
              const name = e.id || e.textContent!.trim().slice(0, 24);
              const out: string[] = [];
              if (need > has + 0.5) out.push(`${name}: needs ${need} px, has ${has}`);
              if (r.left < -0.5 || r.right > innerWidth + 0.5) out.push(`${name}: off screen`);
              // Nor cut by a box that clips (the menu in projector type once cut "Beginner").
              for (let a = e.parentElement; a; a = a.parentElement) {
                if (getComputedStyle(a).overflowX === 'visible') continue;
                const b = a.getBoundingClientRect();
                if (r.left < b.left - 0.5 || r.right > b.right + 0.5)
                  out.push(`${name}: cut by ${a.id || a.className}`);
              }
              return out;
            }),
        );
      try {
        await page.goto(url('?physics=engine'));
        await waitForHook(page);
        // The menu, in the page's type and (not on a phone) in projector type beside the
        // debugger, where the field is narrowest.
        expect(await cut()).toEqual([]);
        if (!phone) {
          await page.click('#btn-debug');
          await expect.poll(() => page.locator('#side').isVisible()).toBe(true);
          await page.click('#btn-projector');
          await expect
            .poll(() =>
              page.evaluate(() => document.documentElement.classList.contains('projector')),
            )
            .toBe(true);
          expect(await cut()).toEqual([]);
          await page.click('#btn-projector');
          await expect
            .poll(() =>
              page.evaluate(() => document.documentElement.classList.contains('projector')),
            )
            .toBe(false);
          await page.click('#btn-debug');
        }
        await expect
          .poll(async () => (await snap(page)).physics, { timeout: 20_000 })
          .toBe('engine');
        expect(await page.locator('#physics option:checked').textContent()).toBe('engine (Box2D)');
        expect(await cut()).toEqual([]);
        // The full name is beside the short option (a phone's header has no room: it stays the
        // select's description for a screen reader).
        const note = page.locator('#physics-note');
        expect(await note.textContent()).toMatch(/Box2D via planck\.js/);
        expect(await note.isVisible()).toBe(!phone);
        expect(await page.getAttribute('#physics', 'aria-describedby')).toBe('physics-note');
        await page.selectOption('#physics', 'hand-written');
        await expect.poll(() => note.textContent()).toMatch(/worksheet’s maths/);
        // The debugger's controls, then the side-by-side bar with its longest serve.
        await page.evaluate(() => window.ricochet!.pause());
        await page.click('#btn-debug');
        await expect.poll(() => page.locator('#side').isVisible()).toBe(true);
        expect(await cut()).toEqual([]);
        await page.click('#btn-compare');
        await expect.poll(() => page.locator('#compare').isVisible()).toBe(true);
        // (The copy is as wide as the widest option, so this covers every serve's name.)
        expect(await cut()).toEqual([]);
        expect(errors).toEqual([]);
      } finally {
        await context.close();
      }
    });
  }

  // Regression (review of issue 14): a guide step's set-up opens the debugger, and it used to do
  // so through the D key's toggle, which also SAVES `debug: true`; the next plain visit then
  // opened in debug mode. A step's set-up is for this visit only: what the user saved stays.
  it('a guide step (by link or from the panel) changes nothing the user saved', async () => {
    const saved = JSON.stringify({
      version: 1,
      value: {
        muted: true,
        volume: 0.35,
        music: false,
        difficulty: 'hard',
        target: 5,
        debug: false,
      },
    });
    const opened = await openPage(browser, url('?guide=q3c'), {
      initScript: `if (!sessionStorage.getItem('seeded')) {
        sessionStorage.setItem('seeded', '1');
        localStorage.setItem('ricochet:pong:settings', ${JSON.stringify(saved)});
      }`,
    });
    const { page } = opened;
    const stored = () => page.evaluate(() => localStorage.getItem('ricochet:pong:settings'));
    try {
      await waitForHook(page);
      // The step is set up: its demo loaded, paused, the debugger open.
      await expect
        .poll(async () => (await snap(page)).demo, { timeout: 15_000 })
        .toBe('checkBeforeMove');
      await expect.poll(() => page.locator('#side').isVisible()).toBe(true);
      expect(await stored()).toBe(saved);
      // A plain visit in the same browser: the user's settings, the debugger closed.
      await page.goto(url());
      await waitForHook(page);
      expect(await stored()).toBe(saved);
      expect(await page.locator('#side').isVisible()).toBe(false);
      expect(await page.locator('[data-difficulty="hard"]').getAttribute('aria-pressed')).toBe(
        'true',
      );
      // From the guide panel (it sits in the debugger; `?debug=1` opens that for this visit
      // only): Open, then a step of this page.
      await page.goto(url('?debug=1'));
      await waitForHook(page);
      await page.locator('#side .guide button.primary', { hasText: 'Open' }).click();
      await expect.poll(() => page.locator('#guide-step').count(), { timeout: 15_000 }).toBe(1);
      await page.selectOption('#guide-step', 'q3b');
      // The step loads its bug demo (a moment: the demo's code is fetched on demand).
      await expect
        .poll(async () => (await snap(page)).demo, { timeout: 15_000 })
        .toBe('noPositionCorrection');
      await expect.poll(() => page.locator('#side').isVisible(), { timeout: 15_000 }).toBe(true);
      expect(await stored()).toBe(saved);
      await page.goto(url());
      await waitForHook(page);
      expect(await stored()).toBe(saved);
      expect(await page.locator('#side').isVisible()).toBe(false);
      // The user's own D still saves (the fix must not turn saving off).
      await page.keyboard.press('KeyD');
      await expect.poll(async () => JSON.parse((await stored()) ?? '{}').value?.debug).toBe(true);
      // Each goto aborts what the last page still had on its way (the favicon, a sound).
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  // The header's buttons sat right-aligned before the sound status, so the status changing as
  // the sound unlocked and loaded ("Sound starts after a click or key", "Loading sound…", then
  // nothing) moved every button sideways; under load that landed between a test's press and
  // release on "Debug" (pong-engine's demos test: the debugger never opened).
  it('the header buttons stay put while the sound status changes', async () => {
    const opened = await openPage(browser, url());
    const { page } = opened;
    const boxes = () =>
      page.evaluate(() =>
        ['btn-pause', 'btn-debug', 'btn-mute', 'btn-music', 'btn-projector', 'volume'].map((id) => {
          const r = document.getElementById(id)!.getBoundingClientRect();
          return `${id} ${r.left.toFixed(1)},${r.top.toFixed(1)}`;
        }),
      );
    try {
      await waitForHook(page);
      const status = page.locator('#sound-status');
      // This browser has no autoplay: the sound waits for a gesture, and says so.
      const first = await status.textContent();
      expect(first).toMatch(/after a click or key/);
      const before = await boxes();
      await page.keyboard.press('KeyX'); // a gesture that does nothing else: sound may start
      await expect.poll(() => status.textContent(), { timeout: 15_000 }).not.toBe(first);
      expect(await boxes()).toEqual(before);
      await expect
        .poll(
          async () =>
            (
              await page.evaluate(() =>
                (window.ricochet as unknown as { sound(): { status: string } }).sound(),
              )
            ).status,
          { timeout: 15_000 },
        )
        .toBe('ready');
      await expect.poll(() => status.textContent()).toBe('');
      expect(await boxes()).toEqual(before);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('items 18 and 19: newer settings kept, URL parameters not saved, target saved, one short notice', async () => {
    const newer = '{"version":2,"value":{"brandNew":true}}';
    const opened = await openPage(browser, url(), {
      initScript: `localStorage.setItem('ricochet:pong:settings', ${JSON.stringify(newer)})`,
    });
    const { page } = opened;
    try {
      await waitForHook(page);
      // (Any notice: under load "Can't keep up" may come too.)
      await expect
        .poll(() => page.locator('.notice').allTextContents())
        .toContainEqual(expect.stringMatching(/newer version/));
      await page.click('[data-difficulty="hard"]');
      await page.keyboard.press('KeyM');
      expect(await page.evaluate(() => localStorage.getItem('ricochet:pong:settings'))).toBe(newer);
    } finally {
      await opened.close();
    }

    const second = await openPage(browser, url('?debug=1&difficulty=easy&target=21'));
    try {
      const p = second.page;
      await waitForHook(p);
      expect(await p.locator('#side').isVisible()).toBe(true);
      expect(await p.locator('[data-difficulty="easy"]').getAttribute('aria-pressed')).toBe('true');
      await p.selectOption('#target', '7'); // a menu choice: saved
      await p.goto(url()); // a plain visit in the same browser
      await waitForHook(p);
      expect(await p.locator('#side').isVisible()).toBe(false);
      expect(await p.locator('[data-difficulty="medium"]').getAttribute('aria-pressed')).toBe(
        'true',
      );
      expect(await p.locator('#target').inputValue()).toBe('7');
      await p.click('#start-1p');
      expect(((await snap(p)) as unknown as { targetScore: number }).targetScore).toBe(7);
      // 500 unknown parameters and a 5000-character name: one notice, short, and the field stays up.
      const junk = Array.from({ length: 500 }, (_, i) => `j${i}=1`).join('&');
      await p.goto(url(`?${'x'.repeat(5000)}=1&${junk}`));
      await waitForHook(p);
      // (A loaded machine may add "can't keep up"; the address's problems are one notice.)
      const notices = (await p.locator('.notice').allTextContents()).filter((n) =>
        /parameter/.test(n),
      );
      expect(notices).toHaveLength(1);
      expect(notices[0]!.length).toBeLessThan(300);
      // The field stays up under the address's notice. Flaky under load 9–18: the loop fell
      // behind and added "Can't keep up", the two filled the notice region to its cap
      // (min(9.5em, 30vh)) and the canvas sat at 300.08 px. That notice is the machine's, not
      // the address's: pausing clears it (src/app/loop.ts: a paused loop is never behind), and
      // any other notice not about the address (a sound that timed out) is dismissed as a user
      // would, until only the address's notice is left. Then the field is measured.
      await p.evaluate(() => window.ricochet!.pause());
      await expect
        .poll(() =>
          p.evaluate(() => {
            const all = () => [...document.querySelectorAll<HTMLElement>('.notice')];
            for (const n of all()) {
              if (!/parameter/.test(n.textContent ?? ''))
                n.querySelector<HTMLButtonElement>('.notice-close')?.click();
            }
            return all().length;
          }),
        )
        .toBe(1);
      expect((await rect(p, '#canvas')).top).toBeLessThan(300);
      // Navigating away mid-load aborts the sound requests still on their way; nothing else.
      expect(second.problems()).toEqual([]);
    } finally {
      await second.close();
    }
  });
});
