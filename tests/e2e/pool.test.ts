/**
 * pool.html in real Chromium, driven with the real mouse (page.mouse at points from
 * window.ricochet.worldToScreen): dragging the ball onto the wall and off again toggles
 * `colliding`; a cue drag shoots the ball into the wall and the bounce's vf matches
 * vi + 2·proj(−vi, n); a broken URL shows a message and the default scene; the table tab works.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Browser, type Page, frames, launchBrowser, openPage, waitForHook } from './harness';
import { type V, poolUrl } from './pool-helpers';

type WorksheetSnap = {
  scene: string;
  paused: boolean;
  colliding: boolean;
  ball: { position: V; velocity: V; radius: number };
  wall: { a: V; b: V };
  overlay: {
    wallVec: V;
    normal: V;
    distance: number;
    vi: V | null;
    negVi: V | null;
    projection: V | null;
    vf: V | null;
    bounceNormal: V | null;
  };
  lastBounce: { vi: V; vf: V; normal: V } | null;
};
type PoolSnap = {
  scene: string;
  shots: number;
  phase: string;
  balls: Array<{ id: number; pocketed: boolean; position: V; velocity: V }>;
  walls: Array<{ a: V; b: V }>;
};

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const url = poolUrl;

function snap<T>(page: Page): Promise<T> {
  return page.evaluate(() => window.ricochet!.state()) as Promise<T>;
}

function toScreen(page: Page, p: V): Promise<V> {
  return page.evaluate((q) => window.ricochet!.worldToScreen(q), p);
}

const add = (a: V, b: V): V => ({ x: a.x + b.x, y: a.y + b.y });
const mul = (a: V, s: number): V => ({ x: a.x * s, y: a.y * s });

describe('pool.html: the worksheet scene', () => {
  it('starts in scene "worksheet"; dragging the ball onto the wall and off toggles colliding', async () => {
    const opened = await openPage(browser, url('?paused=1'));
    try {
      const page = opened.page;
      await waitForHook(page);
      await frames(page, 3);
      const s0 = await snap<WorksheetSnap>(page);
      expect(s0.scene).toBe('worksheet');
      expect(s0.colliding).toBe(false);
      const centre = mul(add(s0.wall.a, s0.wall.b), 0.5);
      const n = s0.overlay.normal;
      const onWall = add(centre, mul(n, 0.2)); // 0.2 < radius 0.5
      const offWall = add(centre, mul(n, 2.5));

      const start = await toScreen(page, s0.ball.position);
      await page.mouse.move(start.x, start.y);
      await page.mouse.down();
      const on = await toScreen(page, onWall);
      await page.mouse.move(on.x, on.y, { steps: 12 });
      const s1 = await snap<WorksheetSnap>(page);
      expect(s1.ball.position.x).toBeCloseTo(onWall.x, 1);
      expect(s1.ball.position.y).toBeCloseTo(onWall.y, 1);
      expect(s1.overlay.distance).toBeLessThanOrEqual(s1.ball.radius);
      expect(s1.colliding).toBe(true);
      await expect(page.locator('#status').textContent()).resolves.toBe('collision detected');

      const off = await toScreen(page, offWall);
      await page.mouse.move(off.x, off.y, { steps: 12 });
      const s2 = await snap<WorksheetSnap>(page);
      expect(s2.colliding).toBe(false);
      expect(s2.overlay.distance).toBeGreaterThan(s2.ball.radius);
      await page.mouse.up();
      const s3 = await snap<WorksheetSnap>(page);
      // A drag never gives velocity.
      expect(s3.ball.velocity).toEqual({ x: 0, y: 0 });
      expect(s3.colliding).toBe(false);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('a cue drag shoots the ball into the wall; the bounce obeys vf = vi + 2·proj(−vi, n)', async () => {
    const opened = await openPage(browser, url('?paused=1'));
    try {
      const page = opened.page;
      await waitForHook(page);
      await frames(page, 3);
      const s0 = await snap<WorksheetSnap>(page);
      const ball = s0.ball.position;
      const target = mul(add(s0.wall.a, s0.wall.b), 0.5);
      const len = Math.hypot(target.x - ball.x, target.y - ball.y);
      const d = { x: (target.x - ball.x) / len, y: (target.y - ball.y) / len };
      // Press behind the ball (outside it), pull farther back, release.
      const press = await toScreen(page, add(ball, mul(d, -1.2)));
      const pulled = await toScreen(page, add(ball, mul(d, -3.2)));
      await page.mouse.move(press.x, press.y);
      await page.mouse.down();
      await page.mouse.move(pulled.x, pulled.y, { steps: 10 });
      await page.mouse.up();
      const shot = await snap<WorksheetSnap>(page);
      const speed = Math.hypot(shot.ball.velocity.x, shot.ball.velocity.y);
      expect(speed).toBeGreaterThan(1);
      // The shot goes from the pointer through the ball: along d.
      expect(shot.ball.velocity.x / speed).toBeCloseTo(d.x, 1);
      expect(shot.ball.velocity.y / speed).toBeCloseTo(d.y, 1);

      const after = (await page.evaluate(() => {
        const r = window.ricochet!;
        for (let i = 0; i < 3000; i++) {
          const s = r.state() as { lastBounce: unknown };
          if (s.lastBounce) return s;
          r.step(1);
        }
        return r.state();
      })) as WorksheetSnap;
      const o = after.overlay;
      expect(after.lastBounce).not.toBeNull();
      if (!o.vi || !o.vf || !o.projection || !o.negVi || !o.bounceNormal)
        throw new Error('no bounce');
      expect(o.vi.x).toBeCloseTo(shot.ball.velocity.x, 9);
      expect(o.vi.y).toBeCloseTo(shot.ball.velocity.y, 9);
      expect(o.negVi).toEqual({ x: -o.vi.x, y: -o.vi.y });
      const n = o.bounceNormal;
      const k = (-o.vi.x * n.x - o.vi.y * n.y) / (n.x * n.x + n.y * n.y);
      expect(o.projection.x).toBeCloseTo(k * n.x, 9);
      expect(o.projection.y).toBeCloseTo(k * n.y, 9);
      expect(o.vf.x).toBeCloseTo(o.vi.x + 2 * k * n.x, 9);
      expect(o.vf.y).toBeCloseTo(o.vi.y + 2 * k * n.y, 9);
      expect(Math.hypot(o.vf.x, o.vf.y)).toBeCloseTo(Math.hypot(o.vi.x, o.vi.y), 9);
      // ...and it is what the ball does.
      expect(after.ball.velocity.x).toBeCloseTo(o.vf.x, 9);
      expect(after.ball.velocity.y).toBeCloseTo(o.vf.y, 9);
      // The normal at an interior hit is the wall's normalVec (up to sign).
      const w = o.normal;
      expect(Math.abs(w.x * n.x + w.y * n.y)).toBeCloseTo(1, 9);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('a broken URL shows a message and the default scene', async () => {
    const opened = await openPage(browser, url('?ball=NaN,0&r=-1&wall=1,1,1,1&walls=%3Cb%3E'));
    try {
      const page = opened.page;
      await waitForHook(page);
      await frames(page, 3);
      const notices = await page.locator('.notice').allTextContents();
      const text = notices.join(' ');
      expect(text).toMatch(/ball/);
      expect(text).toMatch(/r=/);
      expect(text).toMatch(/default worksheet scene/);
      const s = await snap<WorksheetSnap>(page);
      expect(s.scene).toBe('worksheet');
      expect(s.ball.position).toEqual({ x: -4, y: -1 });
      expect(s.ball.radius).toBe(0.5);
      expect(s.wall).toEqual({ a: { x: 3, y: -3 }, b: { x: 5, y: 3 } });
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('pool.html: the full table', () => {
  it('the tab opens the table; a cue drag takes a shot and the break stays on the table', async () => {
    const opened = await openPage(browser, url('?paused=1'));
    try {
      const page = opened.page;
      await waitForHook(page);
      await page.click('#tab-pool');
      const s0 = await snap<PoolSnap>(page);
      expect(s0.scene).toBe('pool');
      expect(s0.balls.map((b) => b.id).sort((a, b) => a - b)).toEqual([...Array(16).keys()]);
      expect(s0.balls.every((b) => !b.pocketed)).toBe(true);
      expect(s0.walls).toHaveLength(18);
      expect(s0.shots).toBe(0);
      const cue = s0.balls.find((b) => b.id === 0)!.position;
      const press = await toScreen(page, { x: cue.x - 0.1, y: cue.y });
      const pulled = await toScreen(page, { x: cue.x - 0.9, y: cue.y });
      await page.mouse.move(press.x, press.y);
      await page.mouse.down();
      await page.mouse.move(pulled.x, pulled.y, { steps: 8 });
      await page.mouse.up();
      const s1 = await snap<PoolSnap>(page);
      expect(s1.shots).toBe(1);
      expect(s1.phase).toBe('rolling');
      const s2 = (await page.evaluate(() => {
        window.ricochet!.step(1200);
        return window.ricochet!.state();
      })) as PoolSnap & { escapes: number };
      expect(s2.escapes).toBe(0);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
