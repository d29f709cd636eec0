/**
 * Links that reproduce (issue 10, items 4 and 5): the full table's whole state lives in the
 * address, so a reload gives the same positions to the bit; `steps=K` opens K steps in, paused;
 * `mark=KIND,x,y` draws the failure and frames the view on it.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { type Browser, frames, launchBrowser, openPage, pageUrl, waitForHook } from './harness';
import { type V, dragWorld, snap, toScreen } from './pool-helpers';

type Ball = { id: number; position: V; velocity: V; pocketed: boolean };
type PoolSnap = {
  scene: string;
  paused: boolean;
  time: number;
  steps: number;
  shots: number;
  phase: string;
  balls: Ball[];
};

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const url = (search = '') => pageUrl(inject('baseUrl'), `pool.html${search}`);

describe('the full table link', () => {
  // The bug: the address held only scene, method and substeps, so a reload gave a new rack.
  it('reloads mid-break, paused, with every ball where it was, to the bit', async () => {
    const first = await openPage(browser, url('?scene=pool&paused=1'));
    let href: string;
    let before: PoolSnap;
    try {
      const page = first.page;
      await waitForHook(page);
      const cue = (await snap<PoolSnap>(page)).balls.find((b) => b.id === 0)!.position;
      await dragWorld(page, { x: cue.x - 0.1, y: cue.y }, { x: cue.x - 1.0, y: cue.y });
      await page.evaluate(() => window.ricochet!.step(97));
      await frames(page, 3);
      before = await snap<PoolSnap>(page);
      expect(before.phase).toBe('rolling');
      expect(before.steps).toBe(97);
      await page.waitForFunction(
        (n) => new RegExp(`clock=[^&]*,${n}(,|&)`).test(location.search),
        97,
      );
      href = await page.evaluate(() => location.href);
      expect(first.problems()).toEqual([]);
    } finally {
      await first.close();
    }
    const again = await openPage(browser, href);
    try {
      const page = again.page;
      await waitForHook(page);
      const after = await snap<PoolSnap>(page);
      expect(after.paused).toBe(true);
      expect(after.balls).toEqual(before.balls);
      expect([after.time, after.steps, after.shots, after.phase]).toEqual([
        before.time,
        before.steps,
        before.shots,
        before.phase,
      ]);
      // ...and they go on the same way.
      const next = await page.evaluate(() => {
        window.ricochet!.step(50);
        return window.ricochet!.state();
      });
      expect((next as PoolSnap).steps).toBe(147);
      expect(again.problems()).toEqual([]);
    } finally {
      await again.close();
    }
  });

  it('a broken table in the link says so and opens a fresh rack', async () => {
    const opened = await openPage(browser, url('?scene=pool&balls=0:0,0;1:0,0&paused=1'));
    try {
      const page = opened.page;
      await waitForHook(page);
      const text = (await page.locator('.notice').allTextContents()).join(' ');
      expect(text).toMatch(/table in the link/);
      const s = await snap<PoolSnap>(page);
      expect(s.balls.filter((b) => !b.pocketed)).toHaveLength(16);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('steps= and mark= (the lab opens a failing case)', () => {
  const tunnel =
    '?scene=worksheet&ball=-2,0&v=300,0&r=0.1&wall=0,-2,0,2&method=discrete&dt=0.01&paused=1';

  it('opens K steps in, paused, with the failure marked and the view framed on it', async () => {
    const plain = await openPage(browser, url(tunnel));
    let plainScale: number;
    try {
      await waitForHook(plain.page);
      const a = await toScreen(plain.page, { x: 0, y: 0 });
      const b = await toScreen(plain.page, { x: 1, y: 0 });
      plainScale = b.x - a.x;
    } finally {
      await plain.close();
    }
    const opened = await openPage(browser, url(`${tunnel}&steps=1&mark=tunnel,0.5,0`));
    try {
      const page = opened.page;
      await waitForHook(page);
      await page.waitForFunction(() => (window.ricochet!.state() as { steps: number }).steps === 1);
      const s = await snap<{ paused: boolean; steps: number; ball: { position: V } }>(page);
      expect(s.paused).toBe(true);
      expect(s.ball.position.x).toBeCloseTo(1, 9); // −2 + 300 × 0.01: one step, through the wall
      const box = (await page.locator('#canvas').boundingBox())!;
      const m = await toScreen(page, { x: 0.5, y: 0 });
      // Framed: the mark is near the middle and drawn much larger than the fitted view.
      expect(Math.abs(m.x - (box.x + box.width / 2))).toBeLessThan(box.width * 0.25);
      expect(Math.abs(m.y - (box.y + box.height / 2))).toBeLessThan(box.height * 0.25);
      const one = await toScreen(page, { x: 1.5, y: 0 });
      expect(one.x - m.x).toBeGreaterThan(plainScale * 2);
      // The marker is drawn: red pixels on its ring (radius 2r = 0.2 around the mark).
      const ring = await toScreen(page, { x: 0.5, y: 0.2 });
      const px = await page.evaluate(
        ([x, y]) => {
          const c = document.querySelector('#canvas') as HTMLCanvasElement;
          const r = c.getBoundingClientRect();
          const k = c.width / r.width;
          let red = 0;
          const data = c
            .getContext('2d')!
            .getImageData((x! - r.left) * k - 6, (y! - r.top) * k - 6, 12, 12).data;
          for (let i = 0; i < data.length; i += 4) if (data[i]! > 180 && data[i + 1]! < 110) red++;
          return red;
        },
        [ring.x, ring.y],
      );
      expect(px).toBeGreaterThan(0);
      // The address keeps the mark, so a copied link shows it too.
      expect(await page.evaluate(() => location.search)).toMatch(/mark=tunnel/);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('steps= on the table advances that many fixed steps after loading', async () => {
    const opened = await openPage(browser, url('?scene=pool&steps=240'));
    try {
      const page = opened.page;
      await waitForHook(page);
      await page.waitForFunction(
        () => (window.ricochet!.state() as { steps: number }).steps === 240,
        undefined,
        {
          timeout: 20_000,
        },
      );
      expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
