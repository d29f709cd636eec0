/**
 * "Your code" on lab.html in real Chromium: the student's IsCollidingWith and response, saved on
 * the pool page, are measured on the lab's single-ball scenes in the code worker and shown as
 * rows labelled "your code" and as "your code" points on the cost-against-error chart; a NaN
 * response is reported with the function's name, not a crash. One page measures the right
 * answers once and the read-only checks of its rows and chart share it; "see it fail" and the
 * NaN response follow on that page. The starter's frame, a link and a corrupt save follow each
 * other on a second page, in a browser context where none of that code is saved.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  colourPixels,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';
import { IS_COLLIDING, RESPONSE, saveOnPool } from './student-helpers';
import { snap, type V } from './pool-helpers';
import { shareHash } from '../../src/app/student/store';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/** Presses "Measure your code" and waits for the status line to match `status`. */
async function measure(page: Page, status: RegExp): Promise<void> {
  await page.getByRole('button', { name: 'Measure your code' }).click();
  await expect
    .poll(() => page.locator('#your-code-title + p + button + p').textContent(), {
      timeout: 60_000,
    })
    .toMatch(status);
}

/** Saves right answers on Pool, then measures them on the lab page (all six cases). */
async function measureRightAnswers(page: Page): Promise<void> {
  await saveOnPool(page, IS_COLLIDING, RESPONSE);
  await page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
  await measure(page, /Measured 6 cases\./);
}

const yourRows = (page: Page) =>
  page
    .locator('#your-code-table tbody tr.your-code')
    .evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent ?? '')));

describe('your code on the lab page', () => {
  /** The lab page with the right answers measured (all six cases), for the first checks. */
  let measured: OpenedPage;
  let rightAnswers: Promise<void> | undefined;
  /** Measures the right answers on `measured`, once for the checks that read those rows. */
  const rightAnswersMeasured = (): Promise<void> =>
    (rightAnswers ??= measureRightAnswers(measured.page));
  beforeAll(async () => {
    measured = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
  });
  /** The page where nothing is saved (the starter's frame, a link, a corrupt save). */
  let unsaved: OpenedPage | undefined;
  /** `path` on that page (opened on the first call): no code is saved there until a check says. */
  async function openUnsaved(path: string): Promise<OpenedPage> {
    const url = pageUrl(inject('baseUrl'), path);
    if (!unsaved) unsaved = await openPage(browser, url);
    else await unsaved.page.goto(url);
    return unsaved;
  }
  afterAll(async () => {
    await measured?.close();
    await unsaved?.close();
  });

  it('measures the saved functions on the single-ball scenes, as rows labelled "your code" and as points on the chart', async () => {
    const opened = measured;
    const { page } = opened;
    await rightAnswersMeasured();
    const rows = await yourRows(page);
    expect(rows).toHaveLength(6);
    for (const r of rows) expect(r[2]).toBe('your code');
    // The worksheet's check is discrete: fine in the bounce house at 30 r/s, tunnels through
    // the paper wall at 3000 r/s (50 radii per step).
    const cell = (scene: RegExp, speed: string) =>
      rows.find((r) => scene.test(r[0]!) && r[1] === speed)!;
    expect(cell(/bounce/i, '30')[3]).toBe('none');
    expect(cell(/paper/i, '3000')[3]).toBe('tunnel');

    // Item 4: on the cost-against-error chart. The page opened on Pong, which your code does
    // not run: no "your code" point there, and the chart stays empty (the lab has not run).
    const yourPoints = () =>
      page.evaluate(
        () =>
          window.ricochetLab!.chart.layout()?.points.filter((p) => p.method === 'your code')
            .length ?? 0,
      );
    expect(await page.inputValue('#scene')).toBe('pong');
    expect(await yourPoints()).toBe(0);
    // A scene's name in the table shows that scene on the chart: its two cases, as ▼ points
    // (Chart.js loads on demand for them, with no lab rows at all).
    await page
      .locator('#your-code-table tr.your-code td button', { hasText: /paper/i })
      .first()
      .click();
    expect(await page.inputValue('#scene')).toBe('paper-wall');
    await expect.poll(yourPoints, { timeout: 20_000 }).toBe(2);
    expect(
      await page
        .locator('#chart-legend button', { hasText: 'your code' })
        .getAttribute('aria-pressed'),
    ).toBe('true');
    // The points table (for keyboard and screen-reader users) holds them too.
    expect(
      await page
        .locator('#chart-table tbody tr')
        .evaluateAll(
          (trs) => trs.filter((tr) => tr.children[0]?.textContent === 'your code').length,
        ),
    ).toBe(2);
    // The chart's ▼ colour (#ff5cd6) is on the canvas, inside the plot.
    await expect
      .poll(() => colourPixels(page, 'chart', [255, 92, 214]), { timeout: 10_000 })
      .toBeGreaterThan(20);
    const layout = (await page.evaluate(() => window.ricochetLab!.chart.layout()))!;
    for (const p of layout.points) {
      expect(p.x).toBeGreaterThan(layout.area.left);
      expect(p.x).toBeLessThan(layout.area.right);
      expect(p.y).toBeGreaterThan(layout.area.top);
      expect(p.y).toBeLessThan(layout.area.bottom);
    }
    // The tooltip of the tunnelling case names the method and its failure.
    const tips: string[] = [];
    for (let i = 0; i < layout.points.length; i++) {
      await page.evaluate((k) => window.ricochetLab!.chart.hoverPoint(k), i);
      await page.waitForSelector('#chart-tip:not([hidden])');
      tips.push((await page.textContent('#chart-tip')) ?? '');
    }
    expect(tips.some((t) => /^your code/.test(t) && /went through a wall/.test(t))).toBe(true);
    // Hiding the series takes its points off the chart; choosing Pong again, too.
    await page.locator('#chart-legend button', { hasText: 'your code' }).click();
    await expect.poll(yourPoints).toBe(0);
    await page.locator('#chart-legend button', { hasText: 'your code' }).click();
    await expect.poll(yourPoints).toBe(2);
    await page.selectOption('#scene', 'pong');
    await expect.poll(yourPoints).toBe(0);
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it('"see it fail" opens the tunnelling case on Pool, paused before the step, and your code plays it through the wall', async () => {
    type Ws = {
      scene: string;
      steps: number;
      paused: boolean;
      code: string[] | null;
      ball: { position: V; velocity: V };
      wall: { a: V; b: V };
    };
    const opened = measured;
    const { page } = opened;
    // The rows the check before read (measured once for both).
    await rightAnswersMeasured();
    const link = page
      .locator('#your-code-table tr.your-code', { hasText: /paper/i })
      .filter({ hasText: '3000' })
      .getByRole('link', { name: 'see it fail' });
    const href = await link.getAttribute('href');
    expect(href).toMatch(/^\.\/pool\.html\?scene=worksheet&.*paused=1.*#use=mine$/);
    await page.goto(new URL(href!, page.url()).href);
    await waitForHook(page);
    // The page plays the student's code as "Use my code" does: the two functions the lab
    // measured, which make the step, and the starters' wallVector and normalVector (they
    // return zero vectors, which only the overlay draws).
    await expect
      .poll(() => snap<Ws>(page).then((s) => s.code), { timeout: 30_000 })
      .toEqual(['wallVector', 'normalVector', 'isColliding', 'response']);
    const before = await snap<Ws>(page);
    expect(before.scene).toBe('worksheet');
    expect(before.paused).toBe(true);
    // The ball's side of the marked wall: one step of your code later it is on the other side.
    const side = (s: Ws) => {
      const { a, b } = s.wall;
      const p = s.ball.position;
      return Math.sign((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x));
    };
    expect(side(before)).not.toBe(0);
    await page.evaluate(() => window.ricochet!.step(1));
    await expect.poll(() => snap<Ws>(page).then((s) => s.steps)).toBe(before.steps + 1);
    const after = await snap<Ws>(page);
    expect(side(after)).toBe(-side(before));
    expect(after.ball.velocity).toEqual(before.ball.velocity);
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it('a NaN response is reported with the function and the case, and the page carries on', async () => {
    const opened = measured;
    const { page } = opened;
    await saveOnPool(
      page,
      IS_COLLIDING,
      'function collisionResponse(vi, wall) {\n  return { x: NaN, y: 0 };\n}',
    );
    await page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
    // Every cell fails on its own row (a NaN on one cell never stops the others).
    await measure(
      page,
      /Measured \d of 6 cases; [1-6] could not be measured \(their rows say why\)/,
    );
    await expect
      .poll(() => page.locator('#your-code-table').textContent())
      .toMatch(/collisionResponse returned \{"x":"NaN","y":0\} at step \d+, not a finite vector/);
    expect(await page.getByRole('button', { name: 'Measure your code' }).isEnabled()).toBe(true);
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it("the opened case draws no text over another, even with the starter's zero wallVec", async () => {
    // The frame "see it fail" opened for the starter code (paper wall, 3000 r/s): its wallVec
    // (0, 0) and missing normal put the wallVec label in the bottom-right corner, and it was
    // drawn across the cloth edge's hint there (src/render/pool/worksheetRender.ts edgeHint).
    const url =
      'pool.html?scene=worksheet&ball=-0.4172191328381061,16.445761512731046' +
      '&v=2974.9668520297137,386.7456907638628&r=1&wall=0,-60,0,60' +
      '&walls=-100,-100,100,-100;100,-100,100,100;100,100,-100,100;-100,100,-100,-100' +
      '&method=discrete&dt=0.016666666666666666&paused=1&table=-102,-102,102,102' +
      '&mark=tunnel,0,16.5#use=mine';
    const opened = await openUnsaved(url);
    const { page } = opened;
    await waitForHook(page);
    await expect
      .poll(() => snap<{ code: string[] | null }>(page).then((s) => s.code), {
        timeout: 30_000,
      })
      .not.toBeNull();
    // The starter's wallVec (0, 0) is what the scene draws once the worker's probe is in.
    const frameTexts = () =>
      page.evaluate(
        () =>
          new Promise<{ text: string; x: number; y: number; w: number; h: number }[]>((done) => {
            const out: { text: string; x: number; y: number; w: number; h: number }[] = [];
            const proto = CanvasRenderingContext2D.prototype;
            const original = proto.fillText;
            proto.fillText = function (text: string, x: number, y: number) {
              if (this.canvas.id === 'canvas') {
                const w = this.measureText(text).width;
                const h = Number(/(\d+)px/.exec(this.font)?.[1] ?? 16) * 1.3;
                const left =
                  this.textAlign === 'right' ? x - w : this.textAlign === 'center' ? x - w / 2 : x;
                out.push({ text, x: left, y: y - h / 2, w, h });
              }
              original.call(this, text, x, y);
            };
            // One whole frame: from the start of one animation frame to the next. A paused
            // scene's loop sleeps; an input (here a pointer move on the document, off the
            // canvas) wakes it for that next frame, as a student's mouse would.
            requestAnimationFrame(() => {
              out.length = 0;
              document.dispatchEvent(new Event('pointermove'));
              requestAnimationFrame(() => {
                proto.fillText = original;
                done(out);
              });
            });
          }),
      );
    await expect
      .poll(async () => (await frameTexts()).some((t) => t.text.includes('(0.00, 0.00)')), {
        timeout: 20_000,
      })
      .toBe(true);
    const texts = await frameTexts();
    const unique = texts.filter(
      (t, i) => texts.findIndex((u) => u.text === t.text && u.x === t.x && u.y === t.y) === i,
    );
    expect(unique.length).toBeGreaterThan(3);
    for (let i = 0; i < unique.length; i++)
      for (let j = i + 1; j < unique.length; j++) {
        const [p, q] = [unique[i]!, unique[j]!];
        const overlap = p.x < q.x + q.w && q.x < p.x + p.w && p.y < q.y + q.h && q.y < p.y + p.h;
        expect(overlap, `"${p.text}" over "${q.text}"`).toBe(false);
      }
    expect(opened.problems()).toEqual([]);
  }, 120_000);

  it('a link that carries code and asks for "your code" shows the code and never plays it before Run', async () => {
    const hostile = 'function collisionResponse(vi, wall) {\n  return { x: NaN, y: NaN };\n}';
    const opened = await openUnsaved(
      `pool.html?scene=worksheet&paused=1${shareHash({ response: hostile })}&use=mine`,
    );
    const { page } = opened;
    await waitForHook(page);
    await expect
      .poll(() => page.locator('.notice').allTextContents(), { timeout: 20_000 })
      .toContainEqual(
        expect.stringMatching(/This link carries code: .* runs only when you press Run/),
      );
    // The panel is open with the link's code in it (the pool page's own address rewrite used
    // to drop the hash before the panel read it: a shared link's code never reached Pool), and
    // the scene still plays the built-in code.
    await expect
      .poll(() => page.locator('.code-panel').textContent(), { timeout: 20_000 })
      .toMatch(/came from a link.*runs only when you press Run/);
    await page.getByRole('tab', { name: /response/i }).click();
    await expect
      .poll(() => page.locator('.code-editor:visible .cm-content').textContent())
      .toContain('return { x: NaN, y: NaN };');
    expect((await snap<{ code: string[] | null }>(page)).code).toBeNull();
    expect(opened.problems()).toEqual([]);
  }, 120_000);

  it('corrupt saved code: the starter is measured and the status says the saved text was unreadable and is kept', async () => {
    // The corrupt text is saved (from the small index page) before the lab page opens.
    const opened = await openUnsaved('index.html');
    await opened.page.evaluate(() =>
      localStorage.setItem('ricochet:code:isColliding', '{"version": 1, "source": 4'),
    );
    await opened.page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
    const { page } = opened;
    await measure(
      page,
      /Measured \d+ cases\. No saved code for IsCollidingWith or the response: the starter was used .* Some saved code could not be read/,
    );
    // The unreadable text is kept aside, not lost.
    expect(
      await page.evaluate(() => localStorage.getItem('ricochet:code:isColliding:unreadable')),
    ).toBe('{"version": 1, "source": 4');
    expect(opened.problems()).toEqual([]);
  }, 120_000);
});
