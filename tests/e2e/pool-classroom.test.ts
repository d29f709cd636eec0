/**
 * The classroom pass on pool.html (issue 10): the potted count (6), the worksheet's edge (10),
 * both distances (16), short walls and a second button (24), projector mode and layouts that fit.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  frames,
  launchBrowser,
  openPage,
  waitForHook,
} from './harness';
import { type V, snap, toScreen, poolUrl, type PoolBall } from './pool-helpers';

type Ball = PoolBall;
type Pocket = { index: number; center: V };
type PoolSnap = { phase: string; potted: number; balls: Ball[]; pockets: Pocket[] };
type WsSnap = {
  ball: { position: V; velocity: V; radius: number };
  wall: { a: V; b: V };
  table: { min: V; max: V };
  colliding: boolean;
};

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const url = poolUrl;

describe('the contact log', () => {
  // The bug: "potted 0 this shot" after a shot that potted two balls in earlier steps.
  it('counts every ball potted since the shot on the settle line', async () => {
    const fresh = await openPage(browser, url('?scene=pool&paused=1'));
    let search: string;
    try {
      await waitForHook(fresh.page);
      const s = await snap<PoolSnap>(fresh.page);
      // Balls 1 and 2 sent into the two left corner pockets from 0.2 and 0.45 m away (so they
      // drop in different steps); every other ball where the rack put it.
      const send = (b: Ball, pocket: Pocket, d: number, speed: number): string => {
        const len = Math.hypot(pocket.center.x, pocket.center.y);
        const inward = { x: -pocket.center.x / len, y: -pocket.center.y / len };
        const p = { x: pocket.center.x + inward.x * d, y: pocket.center.y + inward.y * d };
        return `${b.id}:${p.x},${p.y}:${-inward.x * speed},${-inward.y * speed}`;
      };
      const left = s.pockets.filter((p) => p.center.x < -0.5);
      const items = s.balls.map((b) =>
        b.id === 1
          ? send(b, left[0]!, 0.2, 1.5)
          : b.id === 2
            ? send(b, left[1]!, 0.45, 1.2)
            : `${b.id}:${b.position.x},${b.position.y}`,
      );
      search = `?scene=pool&paused=1&balls=${items.join(';')}&tally=1,0,1,0,0&phase=rolling`;
    } finally {
      await fresh.close();
    }
    const opened = await openPage(browser, url(search));
    try {
      const page = opened.page;
      await waitForHook(page);
      const end = (await page.evaluate(() => {
        const r = window.ricochet!;
        for (let i = 0; i < 6000 && (r.state() as { phase: string }).phase === 'rolling'; i++)
          r.step(1);
        return r.state();
      })) as PoolSnap;
      expect(end.potted).toBe(2);
      await frames(page, 2);
      const log = (await page.locator('#log li').allTextContents()).join('\n');
      expect(log).toMatch(/potted 2 this shot/);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('the worksheet scene', () => {
  // One page for the scene's checks. A check that moves the ball or the wall starts from the
  // scene as loaded: `atStart` reloads (same context) only when the scene is not as it loaded.
  const search = '?paused=1';
  let opened: OpenedPage;
  let loaded: string;
  const scene = async (page: Page) => {
    const s = await snap<WsSnap>(page);
    return JSON.stringify({ ball: s.ball, wall: s.wall });
  };
  async function atStart(): Promise<Page> {
    const { page } = opened;
    if ((await scene(page)) !== loaded) {
      await page.goto(url(search));
      await waitForHook(page);
      expect(await scene(page), 'the reloaded scene is the one first loaded').toBe(loaded);
    }
    return page;
  }
  beforeAll(async () => {
    opened = await openPage(browser, url(search));
    await waitForHook(opened.page);
    loaded = await scene(opened.page);
  });
  afterAll(async () => {
    await opened?.close();
  });

  // The bug: a wooden rail was drawn round the worksheet's table, and the ball rolled over it
  // and went home, which looked like tunnelling. The edge is now a dashed line, no rail.
  it('draws no rail outside the cloth', async () => {
    const page = await atStart();
    await frames(page, 2);
    const s = await snap<WsSnap>(page);
    const edge = await toScreen(page, { x: s.table.max.x, y: 0 });
    const rgb = await page.evaluate(
      ([x, y]) => {
        const c = document.querySelector('#canvas') as HTMLCanvasElement;
        const r = c.getBoundingClientRect();
        const k = c.width / r.width;
        return Array.from(
          c.getContext('2d')!.getImageData((x! - r.left + 7) * k, (y! - r.top) * k, 1, 1).data,
        );
      },
      [edge.x, edge.y],
    );
    // The stage background (#0a111c), not the old rail brown (#5b3a1e).
    expect(rgb[0]).toBeLessThan(40);
    expect(opened.problems()).toEqual([]);
  });

  it('shows both distances, named, and which one IsCollidingWith uses', async () => {
    const page = await atStart();
    const s = await snap<WsSnap>(page);
    // Past the top end b, on the wall's line: n·(p − centre) ≈ 0 but the segment is 1.5 away.
    const a = s.wall.a;
    const b = s.wall.b;
    const len = Math.hypot(b.x - a.x, b.y - a.y);
    const beyond = { x: b.x + ((b.x - a.x) / len) * 1.5, y: b.y + ((b.y - a.y) / len) * 1.5 };
    const from = await toScreen(page, s.ball.position);
    const to = await toScreen(page, beyond);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 10 });
    await page.mouse.up();
    await frames(page, 2);
    const rows = await page.locator('#numbers dt').allTextContents();
    const values = await page.locator('#numbers dd').allTextContents();
    const seg = values[rows.indexOf('distance to segment')]!;
    const line = values[rows.indexOf('|n·(p − centre)|')]!;
    expect(seg).toMatch(/^1\.\d\d > r/);
    expect(line).toMatch(/≤ r$/);
    // On the far side of the wall n·(p − centre) is negative: the distance shown is its size
    // (a lab case read "n·(p − centre) −48.33 > r").
    const far = await toScreen(page, { x: b.x + 6, y: (a.y + b.y) / 2 });
    await page.mouse.move(to.x, to.y);
    await page.mouse.down();
    await page.mouse.move(far.x, far.y, { steps: 10 });
    await page.mouse.up();
    await frames(page, 2);
    const farLine = (await page.locator('#numbers dd').allTextContents())[
      rows.indexOf('|n·(p − centre)|')
    ]!;
    expect(farLine).toMatch(/^\d+(\.\d+)? > r$/);
    await expect(page.locator('#numbers-note').textContent()).resolves.toMatch(
      /IsCollidingWith tests the distance to the wall segment/,
    );
    await expect(page.locator('#status').textContent()).resolves.toBe('no collision');
    expect(opened.problems()).toEqual([]);
  });

  it('refuses a wall in the link shorter than half the radius, as a drag does', async () => {
    const opened = await openPage(browser, url('?ball=-3,0&wall=0,0,0.0000000001,0'));
    try {
      const page = opened.page;
      await waitForHook(page);
      const text = (await page.locator('.notice').allTextContents()).join(' ');
      expect(text).toMatch(/half the radius/);
      const s = await snap<WsSnap>(page);
      expect(s.wall).toEqual({ a: { x: 3, y: -3 }, b: { x: 5, y: 3 } });
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  // The bug: Chromium sends no second pointerdown for a chord, so "a second button cancels"
  // never happened; the drag went on.
  it('a second mouse button during a drag puts the ball back', async () => {
    const page = await atStart();
    const s0 = await snap<WsSnap>(page);
    const from = await toScreen(page, s0.ball.position);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(from.x + 120, from.y + 40, { steps: 6 });
    const moved = await snap<WsSnap>(page);
    expect(moved.ball.position.x).toBeGreaterThan(s0.ball.position.x + 0.5);
    await page.mouse.down({ button: 'right' });
    await page.mouse.move(from.x + 130, from.y + 40, { steps: 2 });
    const back = await snap<WsSnap>(page);
    expect(back.ball.position).toEqual(s0.ball.position);
    await page.mouse.up({ button: 'right' });
    await page.mouse.up();
    expect((await snap<WsSnap>(page)).ball.position).toEqual(s0.ball.position);
    expect(opened.problems()).toEqual([]);
  });
});

describe('projector mode and layouts', () => {
  it('the Projector button enlarges the type, is remembered, and the view can zoom on the contact', async () => {
    const opened = await openPage(browser, url('?paused=1'), {
      viewport: { width: 1024, height: 768 },
    });
    try {
      const page = opened.page;
      await waitForHook(page);
      const size = () =>
        page.evaluate(() =>
          parseFloat(getComputedStyle(document.querySelector('#numbers dd')!).fontSize),
        );
      const before = await size();
      await page.click('#projector');
      expect(await size()).toBeGreaterThan(before * 1.15);
      await expect(page.locator('#projector').getAttribute('aria-pressed')).resolves.toBe('true');
      await expect(page.locator('#fullscreen').isVisible()).resolves.toBe(true);
      // Shoot at the wall, run to the bounce, then zoom on it.
      const s = await snap<WsSnap>(page);
      await page.evaluate(() => window.ricochet!.pause());
      const c = { x: (s.wall.a.x + s.wall.b.x) / 2, y: (s.wall.a.y + s.wall.b.y) / 2 };
      const d = { x: c.x - s.ball.position.x, y: c.y - s.ball.position.y };
      const L = Math.hypot(d.x, d.y);
      const p1 = await toScreen(page, {
        x: s.ball.position.x - (d.x / L) * 1.2,
        y: s.ball.position.y - (d.y / L) * 1.2,
      });
      const p2 = await toScreen(page, {
        x: s.ball.position.x - (d.x / L) * 3,
        y: s.ball.position.y - (d.y / L) * 3,
      });
      await page.mouse.move(p1.x, p1.y);
      await page.mouse.down();
      await page.mouse.move(p2.x, p2.y, { steps: 5 });
      await page.mouse.up();
      const hit = (await page.evaluate(() => {
        const r = window.ricochet!;
        for (let i = 0; i < 3000 && !(r.state() as { lastBounce: unknown }).lastBounce; i++)
          r.step(1);
        return (r.state() as { lastBounce: { point: V } }).lastBounce.point;
      })) as V;
      const a0 = await toScreen(page, hit);
      const b0 = await toScreen(page, { x: hit.x + 1, y: hit.y });
      await page
        .locator('.lil-controller', { hasText: 'view' })
        .locator('select')
        .selectOption({ label: 'last contact (zoom)' });
      await frames(page, 2);
      const a1 = await toScreen(page, hit);
      const b1 = await toScreen(page, { x: hit.x + 1, y: hit.y });
      expect(b1.x - a1.x).toBeGreaterThan((b0.x - a0.x) * 1.3);
      const box = (await page.locator('#canvas').boundingBox())!;
      expect(Math.abs(a1.x - (box.x + box.width / 2))).toBeLessThan(5);
      void a0;
      await page.reload();
      await waitForHook(page);
      expect(await page.evaluate(() => document.body.classList.contains('projector'))).toBe(true);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  // Each scene is loaded once, on a phone held upright (390×844); each check resizes the window
  // to its own size live (the page fits its view to a resize observer): upright, turned on its
  // side, a projector. A load at each size cost a page open apiece.
  for (const scene of ['worksheet', 'pool'] as const) {
    describe(`${scene}, loaded at 390×844`, () => {
      let opened: OpenedPage;
      beforeAll(async () => {
        opened = await openPage(browser, url(`?scene=${scene}&paused=1`), {
          viewport: { width: 390, height: 844 },
        });
        await waitForHook(opened.page);
      });
      afterAll(async () => {
        await opened?.close();
      });

      for (const [w, h] of [
        [390, 844],
        [844, 390],
        [1024, 768],
      ] as const) {
        it(`${scene} at ${w}×${h}: the field fills at least half the stage, nothing spills sideways, the debugger is reachable`, async () => {
          const page = opened.page;
          await page.setViewportSize({ width: w, height: h });
          await page.evaluate(() => window.scrollTo(0, 0));
          await frames(page, 2);
          const stage = (await page.locator('#stage').boundingBox())!;
          const world = (await page.evaluate(() => {
            const s = window.ricochet!.state() as {
              table: { min: V; max: V } | { length: number; width: number };
            };
            return s.table;
          })) as { min: V; max: V } | { length: number; width: number };
          const rect =
            'min' in world
              ? world
              : {
                  min: { x: -world.length / 2, y: -world.width / 2 },
                  max: { x: world.length / 2, y: world.width / 2 },
                };
          const p = await toScreen(page, rect.min);
          const q = await toScreen(page, rect.max);
          const fw = Math.abs(q.x - p.x);
          const fh = Math.abs(q.y - p.y);
          expect(Math.max(fw / stage.width, fh / stage.height)).toBeGreaterThan(0.75); // fitted one way
          expect((fw * fh) / (stage.width * stage.height)).toBeGreaterThan(0.5);
          const spill = await page.evaluate(
            () => document.documentElement.scrollWidth - window.innerWidth,
          );
          expect(spill).toBeLessThanOrEqual(0);
          const header = (await page.locator('.page-header').boundingBox())!;
          expect(header.height).toBeLessThan(h < 600 || w < 600 ? 64 : 100);
          const gui = page.locator('#gui .lil-title').first();
          await gui.scrollIntoViewIfNeeded();
          await expect(gui.isVisible()).resolves.toBe(true);
          expect(opened.problems()).toEqual([]);
        });
      }
    });
  }
});
