/**
 * pong.html in real Chromium: start a game from the menu, move a paddle with the keyboard, see
 * the ball move and a point scored (fast, with window.ricochet.step), pause and step, and the
 * sounds load (every audio request answered 200, no console errors). Mute survives a reload.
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
import { POOL_SOUNDS, PONG_SOUNDS, SOUND_FORMAT } from '../../src/audio/soundBank';

type Snap = {
  mode: string;
  phase: string;
  paused: boolean;
  ball: { position: { x: number; y: number }; velocity: { x: number; y: number } };
  paddles: [{ min: { y: number }; max: { y: number } }, { min: { y: number }; max: { y: number } }];
  score: [number, number];
  steps: number;
};
type SoundView = { status: string; reason: string | null; muted: boolean };

const snap = (page: Page): Promise<Snap> => page.evaluate(() => window.ricochet!.state() as never);
const soundOf = (page: Page): Promise<SoundView> =>
  page.evaluate(() => (window.ricochet as unknown as { sound(): SoundView }).sound());
const paddleY = (s: Snap, i: 0 | 1): number => (s.paddles[i].min.y + s.paddles[i].max.y) / 2;

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser({ audio: true });
});
afterAll(async () => {
  await browser?.close();
});

describe('pong.html', () => {
  it('plays: start, keyboard paddle, ball moves, a point, pause and step, sounds load', async () => {
    const audio: { url: string; status: number }[] = [];
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
    const { page } = opened;
    page.on('response', (r) => {
      if (r.url().includes('/audio/')) audio.push({ url: r.url(), status: r.status() });
    });
    try {
      await waitForHook(page);
      expect(await page.evaluate(() => window.ricochet!.scene)).toBe('pong');
      expect((await snap(page)).phase).toBe('menu');
      await expect.poll(() => page.locator('#menu').isVisible()).toBe(true);

      // Start a 1-player game from the menu.
      await page.click('[data-difficulty="hard"]');
      await page.click('#start-1p');
      let s = await snap(page);
      expect(s.mode).toBe('1p');
      expect(['countdown', 'play']).toContain(s.phase);
      expect(await page.locator('#menu').isVisible()).toBe(false);

      // Pause: nothing moves while paused, and step(n) runs exactly n fixed steps.
      await page.keyboard.press('KeyP');
      expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
      await expect.poll(() => page.locator('#paused').isVisible()).toBe(true);
      const frozen = (await snap(page)).steps;
      await frames(page, 20); // 20 rendered frames: a running loop would have stepped
      expect((await snap(page)).steps).toBe(frozen);
      await page.evaluate(() => window.ricochet!.step(1));
      expect((await snap(page)).steps).toBe(frozen + 1);

      // Hold W: the left (player's) paddle rises while we step.
      const before = paddleY(await snap(page), 0);
      await page.keyboard.down('KeyW');
      await page.evaluate(() => window.ricochet!.step(30));
      await page.keyboard.up('KeyW');
      s = await snap(page);
      expect(paddleY(s, 0)).toBeGreaterThan(before + 2); // 30 steps × 11/120 ≈ 2.75
      await page.keyboard.down('KeyS');
      await page.evaluate(() => window.ricochet!.step(10));
      await page.keyboard.up('KeyS');
      expect(paddleY(await snap(page), 0)).toBeLessThan(paddleY(s, 0));

      // Serve and see the ball move.
      await page.evaluate(() => {
        const r = window.ricochet!;
        for (let i = 0; i < 400 && (r.state() as Snap).phase !== 'play'; i++) r.step(1);
      });
      const a = await snap(page);
      expect(a.phase).toBe('play');
      await page.evaluate(() => window.ricochet!.step(20));
      const b = await snap(page);
      const moved = Math.hypot(
        b.ball.position.x - a.ball.position.x,
        b.ball.position.y - a.ball.position.y,
      );
      expect(moved).toBeGreaterThan(0.5);

      // Run fast until a point is scored (our paddle stands still, so one comes soon).
      await page.evaluate(() => {
        const r = window.ricochet!;
        for (let i = 0; i < 600; i++) {
          const st = r.state() as Snap;
          if (st.score[0] + st.score[1] > 0) break;
          r.step(10);
        }
      });
      const scored = await snap(page);
      expect(scored.score[0] + scored.score[1]).toBe(1);
      await expect
        .poll(() => page.locator('#announce').textContent(), { timeout: 5000 })
        .toMatch(/scores?\. \d – \d/);

      // Resume with P: the loop runs again.
      await page.keyboard.press('KeyP');
      expect(await page.evaluate(() => window.ricochet!.paused)).toBe(false);
      const t0 = (await snap(page)).steps;
      // Poll for the condition (issue 9, item 6: this waited a fixed 300 ms).
      await expect
        .poll(async () => (await snap(page)).steps, { timeout: 10_000 })
        .toBeGreaterThan(t0);

      // Sounds: Pong's own effects (and no pool sounds) came back 200, and the bank is not off.
      await expect
        .poll(() => audio.length, { timeout: 10_000 })
        .toBeGreaterThanOrEqual(PONG_SOUNDS.length);
      const names = audio.map((r) => r.url.split('/').pop()?.split('?')[0]);
      for (const n of PONG_SOUNDS) expect(names).toContain(`${n}.${SOUND_FORMAT}`);
      for (const n of POOL_SOUNDS) expect(names).not.toContain(`${n}.${SOUND_FORMAT}`);
      expect(audio.filter((r) => r.status !== 200 && r.status !== 206)).toEqual([]);
      await expect
        .poll(async () => (await soundOf(page)).status, { timeout: 10_000 })
        .toBe('ready');
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('a mouse drag on the field moves the player paddle to the pointer', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.click('#start-1p');
      await page.evaluate(() => window.ricochet!.pause());
      // Under load the layout can move between reading where a world point is on screen and the
      // pointer getting there: a notice ("Can't keep up", a sound that timed out) or the header's
      // sound status moves the field (in CI once 0.36 units off the target). So aim, then read
      // the point again: the move counts only if the layout did not change around it, else aim
      // again (the pointermove handler stores the world point under the pointer at that moment).
      const aim = (w: { x: number; y: number }) =>
        expect
          .poll(async () => {
            const at = await page.evaluate((p) => window.ricochet!.worldToScreen(p), w);
            await page.mouse.move(at.x, at.y);
            const now = await page.evaluate((p) => window.ricochet!.worldToScreen(p), w);
            return Math.hypot(now.x - at.x, now.y - at.y);
          })
          .toBe(0);
      // Press on the field's left half at world y = 2.5 and step: the paddle heads there.
      await aim({ x: -3, y: 2.5 });
      await page.mouse.down();
      await aim({ x: -3, y: 2.5 });
      await page.evaluate(() => window.ricochet!.step(60));
      expect(paddleY(await snap(page), 0)).toBeCloseTo(2.5, 6);
      await aim({ x: -3, y: -1 });
      await page.evaluate(() => window.ricochet!.step(60));
      expect(paddleY(await snap(page), 0)).toBeCloseTo(-1, 6);
      await page.mouse.up();
      await page.evaluate(() => window.ricochet!.step(30));
      expect(paddleY(await snap(page), 0)).toBeCloseTo(-1, 6); // released: it stays
      // And the mapping round-trips.
      const back = await page.evaluate(() =>
        window.ricochet!.screenToWorld(window.ricochet!.worldToScreen({ x: 1.5, y: -2 })),
      );
      expect(back.x).toBeCloseTo(1.5, 9);
      expect(back.y).toBeCloseTo(-2, 9);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('mute with M is saved and still on after a reload', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
    const { page } = opened;
    try {
      await waitForHook(page);
      expect((await soundOf(page)).muted).toBe(false);
      await page.keyboard.press('KeyM');
      expect((await soundOf(page)).muted).toBe(true);
      expect(await page.getAttribute('#btn-mute', 'aria-pressed')).toBe('true');
      await page.reload();
      await waitForHook(page);
      expect((await soundOf(page)).muted).toBe(true);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('shows the win screen and restarts with Enter', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html?target=2&seed=4'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.click('#start-2p');
      await page.evaluate(() => {
        const r = window.ricochet!;
        r.pause();
        for (let i = 0; i < 300 && (r.state() as Snap).phase !== 'win'; i++) r.step(60);
      });
      const won = await snap(page);
      expect(won.phase).toBe('win');
      // target=2 is not a menu choice: the URL's score still applies (regression: it was ignored).
      expect(Math.max(...won.score)).toBe(2);
      await expect.poll(() => page.locator('#win').isVisible()).toBe(true);
      await expect
        .poll(() => page.locator('#announce').textContent())
        .toMatch(/wins 2 – \d|wins \d – 2/);
      await page.evaluate(() => window.ricochet!.resume());
      await page.locator('#canvas').focus();
      await page.keyboard.press('Enter');
      await expect.poll(async () => (await snap(page)).phase).toBe('countdown');
      expect((await snap(page)).score).toEqual([0, 0]);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
