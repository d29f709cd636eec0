/**
 * pool.html under hostile timing: opened in a background tab, and opened with a link whose dt
 * or method makes every frame ask for far more steps than a frame can run.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Browser, type Page, frames, launchBrowser, openPage, waitForHook } from './harness';
import { dragWorld, poolUrl } from './pool-helpers';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const url = poolUrl;

/** Makes the document report itself hidden from the first script on (a background tab). */
function hiddenTab(): void {
  Object.defineProperty(Document.prototype, 'hidden', { configurable: true, get: () => true });
  Object.defineProperty(Document.prototype, 'visibilityState', {
    configurable: true,
    get: () => 'hidden',
  });
}

/** Fixed steps the page ran in each of `n` animation frames. */
function stepsPerFrame(page: Page, n: number): Promise<number[]> {
  return page.evaluate(
    (count) =>
      new Promise<number[]>((done) => {
        const out: number[] = [];
        let last = window.ricochet!.ticks ?? 0;
        const tick = (): void => {
          const now = window.ricochet!.ticks ?? 0;
          out.push(now - last);
          last = now;
          if (out.length < count) requestAnimationFrame(tick);
          else done(out);
        };
        requestAnimationFrame(tick);
      }),
    n,
  );
}

describe('pool.html in a background tab', () => {
  // The bug: pauseWhenHidden paused the loop during start-up, and the pause callback wrote
  // `controls.playing` before `controls` existed: TypeError, no panel, no loop, no hook.
  for (const search of ['', '?scene=pool']) {
    it(`starts paused with its panel and hook (${search || 'worksheet'})`, async () => {
      const opened = await openPage(browser, url(search), { initScript: hiddenTab });
      try {
        const page = opened.page;
        await waitForHook(page);
        await frames(page, 2);
        expect(opened.problems()).toEqual([]);
        expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
        await expect(page.locator('#gui .lil-gui').count()).resolves.toBeGreaterThan(0);
        // The panel's play box agrees with the loop.
        const play = page.locator('#gui input[type=checkbox]').first();
        await expect(play.isChecked()).resolves.toBe(false);
      } finally {
        await opened.close();
      }
    });
  }
});

describe('pool.html with a link that asks for too many steps', () => {
  it('refuses a step below 1e-5 s with a notice naming dt', async () => {
    const opened = await openPage(browser, url('?scene=pool&dt=0.000001'));
    try {
      const page = opened.page;
      await waitForHook(page);
      const text = (await page.locator('.notice').allTextContents()).join(' ');
      expect(text).toMatch(/dt=/);
      const s = (await page.evaluate(() => window.ricochet!.state())) as { dt: number };
      expect(s.dt).toBe(1 / 120);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  // The bug: ?scene=pool&dt=0.000001 ran at 4.9 fps and ?dt=0.0001&method=substep&substeps=64
  // at 1.2 fps (Space took 922 ms): each frame ran every step its clamped time asked for.
  for (const search of [
    '?scene=pool&dt=0.00001',
    '?scene=pool&dt=0.0001&method=substep&substeps=64',
  ]) {
    it(`stays interactive and says it runs slower: ${search}`, async () => {
      const opened = await openPage(browser, url(search));
      try {
        const page = opened.page;
        await waitForHook(page);
        // Break, so every ball moves and each step costs the most.
        const cue = (await page.evaluate(() => {
          const s = window.ricochet!.state() as {
            balls: Array<{ id: number; position: { x: number; y: number } }>;
          };
          return s.balls.find((b) => b.id === 0)!.position;
        })) as { x: number; y: number };
        const press = await page.evaluate((p) => window.ricochet!.worldToScreen(p), {
          x: cue.x - 0.1,
          y: cue.y,
        });
        const pulled = await page.evaluate((p) => window.ricochet!.worldToScreen(p), {
          x: cue.x - 1.2,
          y: cue.y,
        });
        await page.mouse.move(press.x, press.y);
        await page.mouse.down();
        await page.mouse.move(pulled.x, pulled.y, { steps: 4 });
        await page.mouse.up();
        // The notice strip over the header says so (never a box over the table).
        const behind = page.locator('.notice', { hasText: /can't keep up/i });
        await behind.waitFor({ state: 'visible', timeout: 10_000 });
        // No frame runs more steps than the cap (a frame used to run every step it was owed).
        const perFrame = await stepsPerFrame(page, 30);
        expect(Math.max(...perFrame)).toBeLessThanOrEqual(64);
        expect(Math.max(...perFrame)).toBeGreaterThan(0);
        // Space pauses within a few frames.
        await page.locator('#canvas').focus();
        await page.keyboard.press('Space');
        await page.waitForFunction(() => window.ricochet!.paused, undefined, { timeout: 5000 });
        await behind.waitFor({ state: 'detached', timeout: 5000 });
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    });
  }
});

describe('pool.html at rest', () => {
  // Drawn every frame, a running table between shots costs a third of a core per open page for
  // the same picture: its loop sleeps while nothing moves, and a shot wakes it.
  it('the running table sleeps while nothing moves, a shot wakes it, rest puts it to sleep', async () => {
    const opened = await openPage(browser, url('?scene=pool'));
    const page = opened.page;
    try {
      await waitForHook(page);
      const hook = () =>
        page.evaluate(() => {
          const r = window.ricochet!;
          return { paused: r.paused, sleeping: r.sleeping, frames: r.frames, ticks: r.ticks ?? 0 };
        });
      await expect.poll(async () => (await hook()).sleeping).toBe(true);
      const asleep = await hook();
      expect(asleep.paused).toBe(false);
      await frames(page, 20); // twenty animation frames of the page: the loop ran none of them
      expect((await hook()).frames).toBe(asleep.frames);
      // A cue drag (press behind the cue ball, pull back, release) shoots and wakes the loop.
      type Ball = { id: number; position: { x: number; y: number } };
      const s = (await page.evaluate(() => window.ricochet!.state())) as { balls: Ball[] };
      const cue = s.balls.find((b) => b.id === 0)!.position;
      await dragWorld(page, { x: cue.x - 0.1, y: cue.y }, { x: cue.x - 0.9, y: cue.y });
      await expect.poll(async () => (await hook()).ticks).toBeGreaterThan(asleep.ticks + 60);
      // The break comes to rest (friction) and the loop sleeps again, described at rest.
      await expect.poll(async () => (await hook()).sleeping, { timeout: 60_000 }).toBe(true);
      await expect
        .poll(() =>
          page.evaluate(() => {
            const ids = document.getElementById('canvas')!.getAttribute('aria-describedby') ?? '';
            return ids
              .split(/\s+/)
              .map((id) => document.getElementById(id))
              .find((e) => e?.ariaLive)?.textContent;
          }),
        )
        .toMatch(/, 0 moving;/);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 120_000);
});
