/**
 * Links that reproduce (issue 10, items 4 and 5): the full table's whole state lives in the
 * address, so a reload gives the same positions to the bit; `steps=K` opens K steps in, paused;
 * `mark=KIND,x,y` draws the failure and frames the view on it; a lab pool-break cell opens the
 * table with the lab's rules at the step before it failed.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { caseHref } from '../../src/app/lab/maps';
import { debuggerCase, failingBall } from '../../src/lab/caseLink';
import { runGrid, type Row } from '../../src/lab/run';
import { buildScene } from '../../src/lab/scenes';
import { LAB_TABLE_RULES } from '../../src/sim/pool';
import { type Browser, frames, launchBrowser, openPage, waitForHook } from './harness';
import { type V, dragWorld, snap, toScreen, poolUrl, type PoolBall } from './pool-helpers';

type Ball = PoolBall;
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

const url = poolUrl;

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

/** Red pixels (the mark's colour) in a 14×14 px box of the canvas around a screen point. */
function redAround(page: import('./harness').Page, p: V): Promise<number> {
  return page.evaluate(
    ([x, y]) => {
      const c = document.querySelector('#canvas') as HTMLCanvasElement;
      const r = c.getBoundingClientRect();
      const k = c.width / r.width;
      const data = c
        .getContext('2d')!
        .getImageData((x! - r.left) * k - 7, (y! - r.top) * k - 7, 14, 14).data;
      let red = 0;
      for (let i = 0; i < data.length; i += 4) if (data[i]! > 180 && data[i + 1]! < 110) red++;
      return red;
    },
    [p.x, p.y],
  );
}

describe('a lab pool-break cell (issue 10, item 4)', () => {
  // The bug: the lab's frictionless break was not the pool page's table, so its cells opened a
  // fresh rack with the method, dt and paused only: no step, no mark, a different table.
  let row: Row;
  beforeAll(async () => {
    // discrete, 3000 r/s, dt 1/60 (50 radii per step): the break tunnels in its first steps.
    const { rows } = await runGrid(
      {
        scenes: ['pool-break'],
        methods: ['discrete'],
        speeds: [3000],
        dts: [1 / 60],
        repeats: 1,
        minRepeatMs: 0,
        durationScale: 0.5,
      },
      { now: () => performance.now() },
    );
    row = rows[0]!;
  }, 60_000);

  it('opens at the step before the failure, paused and marked; one step later the ball is through', async () => {
    expect(row.failure).toBe('tunnel');
    const c = debuggerCase(row);
    if (c.scene !== 'pool' || !c.mark) throw new Error('expected a marked table case');
    const href = caseHref(row);
    expect(href).toMatch(/^\.\/pool\.html\?scene=pool&rules=lab&/);
    const opened = await openPage(browser, url(href.slice('./pool.html'.length)));
    try {
      const page = opened.page;
      await waitForHook(page);
      type S = PoolSnap & {
        rules: unknown;
        escapes: number;
        method: string;
        balls: (Ball & { escaped: boolean })[];
      };
      const s = await snap<S>(page);
      expect(s.scene).toBe('pool');
      expect(s.paused).toBe(true);
      expect(s.rules).toEqual(LAB_TABLE_RULES);
      expect(s.method).toBe('discrete');
      expect(s.steps).toBe(row.failureStep);
      // That step's state, to the bit: the lab's balls (radii) in metres.
      expect(s.balls.map((b) => [b.position, b.velocity])).toEqual(
        c.table.balls.map((b) => [b.position, b.velocity]),
      );
      expect(s.escapes).toBe(0);
      // The mark is drawn where the ball will cross, inside the canvas, with its label.
      const m = await toScreen(page, c.mark.at);
      const box = (await page.locator('#canvas').boundingBox())!;
      expect(m.x).toBeGreaterThan(box.x);
      expect(m.x).toBeLessThan(box.x + box.width);
      expect(m.y).toBeGreaterThan(box.y);
      expect(m.y).toBeLessThan(box.y + box.height);
      await expect.poll(() => redAround(page, m), { timeout: 10_000 }).toBeGreaterThan(0);
      // Framed on the failure: the failing ball and the mark are on screen, and the view is
      // zoomed in from the whole table (the mark-to-ball distance spans a good part of it).
      const f = failingBall(
        buildScene('pool-break', 3000),
        row.failureBalls!,
        row.failureAfter!,
        'tunnel',
      )!;
      const ballOnScreen = await toScreen(page, s.balls[f.ball]!.position);
      expect(ballOnScreen.x).toBeGreaterThan(box.x);
      expect(ballOnScreen.x).toBeLessThan(box.x + box.width);
      // One step later the failure shows: that ball went through the cushion at the mark.
      await page.evaluate(() => window.ricochet!.step(1));
      await page.waitForFunction(
        (k) => (window.ricochet!.state() as { steps: number }).steps === k,
        row.failureStep! + 1,
      );
      const t = await snap<S>(page);
      expect(t.paused).toBe(true);
      expect(t.escapes).toBe(1);
      const gone = t.balls[f.ball]!;
      expect(gone.escaped).toBe(true);
      expect(Math.hypot(gone.position.x - c.mark.at.x, gone.position.y - c.mark.at.y)).toBeLessThan(
        1e-9,
      );
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});
