/**
 * Engine Pong in Chromium (issue 14, item 1): `?physics=engine` opens it and state().physics
 * says so; a bad value gives a notice and the hand-written physics; planck is downloaded only
 * once the engine is wanted; an AI-vs-AI match on the engine plays to 11 with the ball never
 * leaving the field; the engine "Show me" demos show their effect on the page; the debug
 * overlay's labels stay inside the field and apart (issue 10, item 7), at a phone's width too.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { type Browser, type Page, launchBrowser, openPage, pageUrl, waitForHook } from './harness';

type Vec = { x: number; y: number };
type Snap = {
  mode: string;
  phase: string;
  paused: boolean;
  physics: string;
  demo: string | null;
  score: [number, number];
  hits: number;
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
      await plain.page.evaluate(() => new Promise((r) => setTimeout(r, 300)));
      expect(engineJs).toEqual([]); // the default page never asks for the engine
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

  it('plays a whole AI-vs-AI match to 11 on the engine with no escape from the field', async () => {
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
        let worst = 0;
        let steps = 0;
        let s = r.state();
        const limit = s.field.height / 2 - s.ball.radius + 0.01; // Box2D's slop is 0.005
        let escapes = 0;
        while (s.phase !== 'win' && steps < 250_000) {
          r.step(1);
          steps++;
          s = r.state();
          worst = Math.max(worst, Math.abs(s.ball.position.y));
          if (Math.abs(s.ball.position.y) > limit) escapes++;
        }
        return {
          phase: s.phase,
          score: s.score,
          hits: s.hits,
          steps,
          worst,
          limit,
          escapes,
          physics: s.physics,
        };
      });
      expect(result.physics).toBe('engine');
      expect(result.phase).toBe('win');
      expect(Math.max(...result.score)).toBe(11);
      expect(result.escapes).toBe(0);
      expect(result.worst).toBeLessThanOrEqual(result.limit);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('the engine demos show their effect: speed drift and tunnelling, with the why', async () => {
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
      // Resume brings the menu's game and its physics back.
      await page.click('#resume');
      await expect.poll(async () => (await snap(page)).demo).toBeNull();
      expect((await snap(page)).physics).toBe('hand-written');
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  for (const viewport of [
    { width: 390, height: 844 },
    { width: 1024, height: 768 },
  ]) {
    it(`debug labels stay inside the field and apart at ${viewport.width}×${viewport.height}`, async () => {
      const opened = await openPage(browser, url('?seed=4&debug=1'), { viewport });
      const { page } = opened;
      try {
        await waitForHook(page);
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
      } finally {
        await opened.close();
      }
    });
  }
});
