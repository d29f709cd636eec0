/**
 * Engine Pong in Chromium (issue 14, item 1): `?physics=engine` opens it and state().physics
 * says so; a bad value gives a notice and the hand-written physics; planck is downloaded only
 * once the engine is wanted; the page's AI-vs-AI match runs on the engine with the ball never
 * leaving the field (the whole match to 11 is a unit test, tests/app/pong/session.test.ts); the
 * engine "Show me" demos show their effect on the page; the debug overlay's labels stay inside
 * the field and apart (issue 10, item 7), at a phone's width too.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  frames,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
  waitForLoopFrames,
} from './harness';

type Vec = { x: number; y: number };
type Snap = {
  mode: string;
  phase: string;
  paused: boolean;
  physics: string;
  demo: string | null;
  score: [number, number];
  hits: number;
  steps: number;
  ball: { position: Vec; velocity: Vec; radius: number };
  field: { width: number; height: number };
  lastContact: { kind: string } | null;
};
type Box = { x: number; y: number; w: number; h: number };
type Labels = {
  labels: { id: string; text: string; box: Box }[];
  canvas: { width: number; height: number };
};

const snap = (page: Page): Promise<Snap> => page.evaluate(() => window.ricochet!.state() as never);
const url = (q = ''): string => pageUrl(inject('baseUrl'), `pong.html${q}`);
const labelsOf = (page: Page): Promise<Labels> =>
  page.evaluate(() => (window.ricochet as unknown as { debugLabels(): Labels }).debugLabels());

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

describe('engine Pong', () => {
  it('?physics=engine opens it; planck loads only then; a bad value falls back with a notice', async () => {
    const plain = await openPage(browser, url('?seed=2'));
    const engineJs: string[] = [];
    plain.page.on('request', (r) => {
      if (/\/assets\/engine-[^/]*\.js$/.test(r.url())) engineJs.push(r.url());
    });
    try {
      await waitForHook(plain.page);
      expect((await snap(plain.page)).physics).toBe('hand-written');
      // The default page never asks for the engine: not while it loads, nor as its game runs.
      await plain.page.waitForLoadState('networkidle');
      const steps = (await snap(plain.page)).steps;
      await waitForLoopFrames(plain.page, 20);
      expect((await snap(plain.page)).steps, 'the game ran meanwhile').toBeGreaterThan(steps);
      expect(engineJs).toEqual([]);
      const fetched = await plain.page.evaluate(() =>
        performance.getEntriesByType('resource').map((e) => e.name),
      );
      expect(fetched.some((u) => /\/assets\/[^/]*\.js$/.test(u))).toBe(true); // the list is real
      expect(fetched.filter((u) => /\/assets\/engine-[^/]*\.js$/.test(u))).toEqual([]);
      await plain.page.selectOption('#physics', 'engine');
      await expect.poll(async () => (await snap(plain.page)).physics).toBe('engine');
      expect(engineJs.length).toBe(1);
      expect(plain.page.url()).toContain('physics=engine'); // the address reproduces it
      expect(plain.problems()).toEqual([]);
    } finally {
      await plain.close();
    }

    const bad = await openPage(browser, url('?physics=box3d'));
    try {
      await waitForHook(bad.page);
      await expect.poll(() => bad.page.locator('#notices').innerText()).toMatch(/physics="box3d"/);
      expect((await snap(bad.page)).physics).toBe('hand-written');
      expect(await bad.page.locator('#physics').inputValue()).toBe('hand-written');
    } finally {
      await bad.close();
    }
  });

  it('a guide step for the hand-written physics wins over ?physics=engine still loading', async () => {
    // `pong.html?guide=q3c&physics=engine`: the address starts the engine's download, the step
    // (about the hand-written physics) is applied while it is still on its way, and the load
    // used to finish last and switch the page to the engine under a hand-written step.
    const opened = await openPage(browser, url('?seed=3'));
    const { page } = opened;
    try {
      let release: () => void = () => undefined;
      const held = new Promise<void>((r) => (release = r));
      await page.route(/\/assets\/engine-[^/]*\.js$/, async (route) => {
        await held;
        await route.continue();
      });
      await page.goto(url('?guide=q3c&physics=engine'));
      await waitForHook(page);
      // The step is set up (its demo loaded) while the engine is held back.
      await expect
        .poll(async () => (await snap(page)).demo, { timeout: 20_000 })
        .toBe('checkBeforeMove');
      const arrived = page.waitForResponse(/\/assets\/engine-[^/]*\.js$/);
      release();
      await arrived;
      // Let the engine's module evaluate and any late switch land.
      await frames(page, 10);
      expect((await snap(page)).physics).toBe('hand-written');
      expect((await snap(page)).demo).toBe('checkBeforeMove');
      expect(await page.locator('#physics').inputValue()).toBe('hand-written');
      expect(await page.locator('#physics').isDisabled()).toBe(false);
      expect(page.url()).not.toContain('physics=engine');
      expect(opened.pageErrors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('an engine that will not load: a notice, and the game stays hand-written and playable', async () => {
    const opened = await openPage(browser, url('?seed=6'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.route(/\/assets\/engine-[^/]*\.js$/, (r) => r.abort('failed'));
      const got = await page.evaluate(() =>
        (window.ricochet as unknown as { setPhysics(p: string): Promise<string> }).setPhysics(
          'engine',
        ),
      );
      expect(got).toBe('hand-written');
      await expect
        .poll(() => page.locator('#notices').innerText())
        .toMatch(/could not load.*stays on the hand-written physics/s);
      expect(await page.locator('#physics').inputValue()).toBe('hand-written');
      expect(await page.locator('#physics').isDisabled()).toBe(false);
      const before = (await snap(page)).steps;
      await expect.poll(async () => (await snap(page)).steps).toBeGreaterThan(before);
      expect(opened.pageErrors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('watch on the engine: the match plays on the engine, a point is won, the ball stays in', async () => {
    // The whole match to 11 is played in node through the page's session on the engine
    // (tests/app/pong/session.test.ts); here, the same wiring in the page, to the first points.
    const opened = await openPage(browser, url('?physics=engine&seed=11'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await expect.poll(async () => (await snap(page)).physics).toBe('engine');
      const result = await page.evaluate(() => {
        const r = window.ricochet! as unknown as {
          start(m: string): void;
          pause(): void;
          step(n: number): void;
          state(): Snap;
        };
        r.start('watch');
        r.pause();
        let s = r.state();
        const limit = s.field.height / 2 - s.ball.radius + 0.01; // Box2D's slop is 0.005
        let worst = 0;
        let steps = 0;
        while (s.score[0] + s.score[1] < 2 && steps < 40_000) {
          r.step(1);
          steps++;
          s = r.state();
          worst = Math.max(worst, Math.abs(s.ball.position.y));
        }
        return { mode: s.mode, score: s.score, hits: s.hits, worst, limit, physics: s.physics };
      });
      expect(result.physics).toBe('engine');
      expect(result.mode).toBe('watch');
      expect(result.score[0] + result.score[1]).toBe(2);
      expect(result.hits).toBeGreaterThan(0);
      expect(result.worst).toBeLessThanOrEqual(result.limit);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('the engine demos show their effect: speed drift, tunnelling, trapped on the wall, the speed cap', async () => {
    const opened = await openPage(browser, url('?seed=4'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.click('#btn-debug');
      const demo = (name: string) =>
        page.locator('#gui .lil-controller.lil-function button', { hasText: name }).click();

      await demo('Speed drift (velocity threshold)');
      await expect.poll(async () => (await snap(page)).demo).toBe('threshold');
      let s = await snap(page);
      expect(s.physics).toBe('engine');
      const speed0 = Math.hypot(s.ball.velocity.x, s.ball.velocity.y);
      await page.evaluate(() => window.ricochet!.step(90));
      s = await snap(page);
      expect(s.lastContact?.kind).toBe('wall');
      expect(s.ball.velocity.y).toBe(0);
      expect(speed0 - Math.hypot(s.ball.velocity.x, s.ball.velocity.y)).toBeCloseTo(0.1, 2);
      await expect.poll(() => page.locator('#bug-list').innerText()).toMatch(/velocityThreshold/);

      await demo('Tunnelling without bullet');
      await expect.poll(async () => (await snap(page)).demo).toBe('tunnel');
      s = await snap(page);
      const before = s.score;
      await page.evaluate(() => window.ricochet!.step(12));
      s = await snap(page);
      expect(s.score[1]).toBe(before[1] + 1); // through the left paddle into its goal
      expect(s.lastContact).toBeNull();
      // Trapped: after its wall contact the ball stays on the wall, flat, step after step.
      await demo('Trapped flat on the wall');
      await expect.poll(async () => (await snap(page)).demo).toBe('trapped');
      await page.evaluate(() => window.ricochet!.step(60)); // reaches the wall (0.3 at 0.6/s)
      const wallY = s.field.height / 2 - s.ball.radius;
      const track = await page.evaluate(() => {
        const out: { y: number; vy: number }[] = [];
        for (let i = 0; i < 120; i++) {
          window.ricochet!.step(1);
          const b = (window.ricochet!.state() as Snap).ball;
          out.push({ y: b.position.y, vy: b.velocity.y });
        }
        return out;
      });
      for (const t of track) {
        expect(Math.abs(t.y - wallY)).toBeLessThan(0.01);
        expect(t.vy).toBe(0);
      }

      // Speed cap: 400 units/s moves 2 units a step (maxTranslation), not 3.33.
      await demo('Speed cap per step (maxTranslation)');
      await expect.poll(async () => (await snap(page)).demo).toBe('speedCap');
      const x0 = (await snap(page)).ball.position.x;
      await page.evaluate(() => window.ricochet!.step(1));
      s = await snap(page);
      expect(s.ball.position.x - x0).toBeCloseTo(2, 6);
      expect(Math.hypot(s.ball.velocity.x, s.ball.velocity.y)).toBeCloseTo(240, 4);

      // Resume brings the menu's game and its physics back.
      await page.click('#resume');
      await expect.poll(async () => (await snap(page)).demo).toBeNull();
      expect((await snap(page)).physics).toBe('hand-written');
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  // One page for both sizes: each check sets its own size (a live resize; the overlay lays its
  // labels out on every frame) and then loads each demo afresh by its "Show me" button.
  describe('debug labels', () => {
    let opened: OpenedPage;
    beforeAll(async () => {
      opened = await openPage(browser, url('?seed=4&debug=1'), {
        viewport: { width: 390, height: 844 },
      });
      await waitForHook(opened.page);
    });
    afterAll(async () => {
      await opened?.close();
    });
    for (const viewport of [
      { width: 390, height: 844 },
      { width: 1024, height: 768 },
    ]) {
      it(`debug labels stay inside the field and apart at ${viewport.width}×${viewport.height}`, async () => {
        const { page } = opened;
        await page.setViewportSize(viewport);
        await frames(page, 3); // drawn at this size: its resize observer ran, then a frame
        for (const name of ['Discrete step, fast ball', 'Speed drift (velocity threshold)']) {
          await page.locator('#gui .lil-controller.lil-function button', { hasText: name }).click();
          await page.evaluate(
            (n) => window.ricochet!.step(n),
            name.startsWith('Discrete') ? 1 : 70,
          );
          let got: Labels = { labels: [], canvas: { width: 0, height: 0 } };
          await expect
            .poll(async () => {
              got = await labelsOf(page);
              return got.labels.some((l) => l.id === 'velocity');
            })
            .toBe(true);
          const field = await page.evaluate(() => {
            const r = window.ricochet!;
            const s = r.state() as Snap;
            const c = document.querySelector('canvas')!.getBoundingClientRect();
            const a = r.worldToScreen({ x: -s.field.width / 2, y: -s.field.height / 2 });
            const b = r.worldToScreen({ x: s.field.width / 2, y: s.field.height / 2 });
            return {
              x: Math.min(a.x, b.x) - c.left,
              y: Math.min(a.y, b.y) - c.top,
              w: Math.abs(b.x - a.x),
              h: Math.abs(b.y - a.y),
            };
          });
          for (const l of got.labels) {
            expect(l.box.x, `${l.id} left`).toBeGreaterThanOrEqual(field.x - 0.5);
            expect(l.box.y, `${l.id} top`).toBeGreaterThanOrEqual(field.y - 0.5);
            expect(l.box.x + l.box.w, `${l.id} right`).toBeLessThanOrEqual(field.x + field.w + 0.5);
            expect(l.box.y + l.box.h, `${l.id} bottom`).toBeLessThanOrEqual(
              field.y + field.h + 0.5,
            );
          }
          for (const a of got.labels) {
            for (const b of got.labels) {
              if (a === b) continue;
              const w = Math.min(a.box.x + a.box.w, b.box.x + b.box.w) - Math.max(a.box.x, b.box.x);
              const h = Math.min(a.box.y + a.box.h, b.box.y + b.box.h) - Math.max(a.box.y, b.box.y);
              expect(w > 0.5 && h > 0.5, `${a.text} overlaps ${b.text}`).toBe(false);
            }
          }
          if (name.startsWith('Discrete')) {
            expect(got.labels.map((l) => l.text)).toContain('n = (1, 0)');
          }
        }
        expect(opened.problems()).toEqual([]);
      });
    }
  });

  it('side by side: the shallow serve diverges measurably, counted and drawn, on a phone and a projector', async () => {
    type Run = {
      physics: string;
      ball: { position: Vec };
      speedDrift: number;
      missedHits: number;
      steps: number;
      pathPoints: number;
    };
    type CompareState = { open: boolean; runs: (Run | null)[] };
    type Compare = {
      open(s: string): Promise<void>;
      hold(on?: boolean): void;
      step(n: number): void;
      state(): CompareState;
      close(): void;
    };
    for (const viewport of [
      { width: 390, height: 844 },
      { width: 1024, height: 768 },
    ]) {
      const opened = await openPage(browser, url('?seed=5'), { viewport });
      const { page } = opened;
      try {
        await waitForHook(page);
        await page.click('#btn-compare');
        await expect.poll(() => page.locator('#compare').isVisible()).toBe(true);
        expect(await page.locator('#layout').isVisible()).toBe(false);
        expect(await page.evaluate(() => window.ricochet!.paused)).toBe(true);
        const cmp = (): Promise<CompareState> =>
          page.evaluate(() => (window.ricochet as unknown as { compare: Compare }).compare.state());
        await page.selectOption('#compare-serve', 'shallow');
        await expect.poll(async () => (await cmp()).runs[1] !== null).toBe(true);
        // Hold it, start again from the serve, and step both runs together.
        const runs = await page.evaluate(async () => {
          const c = (window.ricochet as unknown as { compare: Compare }).compare;
          c.hold(true);
          await c.open('shallow');
          c.step(240);
          return c.state().runs;
        });
        const [hand, engine] = runs as [Run, Run];
        expect(hand.steps).toBe(240);
        expect(engine.steps).toBe(240);
        const apart = Math.hypot(
          hand.ball.position.x - engine.ball.position.x,
          hand.ball.position.y - engine.ball.position.y,
        );
        expect(apart).toBeGreaterThan(0.5);
        expect(Math.abs(hand.speedDrift)).toBeLessThan(1e-9);
        expect(engine.speedDrift).toBeCloseTo(7 - Math.hypot(7, 0.8), 4);
        expect(engine.pathPoints).toBeGreaterThan(100); // the trajectory is kept and drawn
        // The counters read on the page, and both fields are on screen side by side or stacked.
        await expect
          .poll(() => page.locator('#compare-stat-engine').innerText())
          .toMatch(/speed drift -0\.046/);
        await expect
          .poll(() => page.locator('#compare-stat-hand').innerText())
          .toMatch(/speed drift 0\.000.*missed hits 0/);
        const boxes = await page.evaluate(() =>
          ['#compare-hand', '#compare-engine'].map((s) => {
            const r = document.querySelector(s)!.getBoundingClientRect();
            return {
              left: r.left,
              right: r.right,
              top: r.top,
              bottom: r.bottom,
              w: r.width,
              h: r.height,
            };
          }),
        );
        // Both whole in the viewport, side by side, with no scrolling (review of issue 14: on a
        // phone the fields were stacked and the engine's was below the fold). On an upright
        // phone each field is turned a quarter, tall in its column, and the page says so.
        const phone = viewport.width < 500;
        for (const b of boxes) {
          expect(b.left).toBeGreaterThanOrEqual(0);
          expect(b.right).toBeLessThanOrEqual(viewport.width);
          expect(b.top).toBeGreaterThanOrEqual(0);
          expect(b.bottom).toBeLessThanOrEqual(viewport.height);
          expect(b.w).toBeGreaterThan(phone ? 150 : 400);
          if (phone) expect(b.h).toBeGreaterThan(b.w * 1.4);
          else expect(b.h).toBeGreaterThan(b.w * 0.4);
        }
        expect(boxes[1]!.left).toBeGreaterThanOrEqual(boxes[0]!.right);
        expect(Math.abs(boxes[1]!.top - boxes[0]!.top)).toBeLessThan(1); // lined up
        expect(await page.evaluate(() => document.scrollingElement!.scrollTop)).toBe(0);
        expect(await page.locator('#compare').evaluate((e) => e.scrollTop)).toBe(0);
        // The look-for text names the walls as the game has them: turned fields need a note.
        if (phone)
          await expect
            .poll(() => page.locator('#compare-look').innerText())
            .toMatch(/turned a quarter.*top wall is on the left/);
        else expect(await page.locator('#compare-look').innerText()).not.toMatch(/turned/);
        await page.click('#compare-close');
        await expect.poll(() => page.locator('#layout').isVisible()).toBe(true);
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    }
  });
});
