/**
 * The Worksheet guide (issue 14, items 3–6) in the built site: each step's link opens its scene
 * set up as the step says; Q4d's drag test; predict-then-reveal accepts the right answer and
 * rejects four wrong ones with their hints; typed values move the ball and the wall (and bad
 * ones change nothing); the PNG; the "Your code" link; teacher.html's links.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  frames,
  type Browser,
  type OpenedPage,
  type Page,
  downloadedBytes,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';
import { type V, dragWorld, snap } from './pool-helpers';

type WsSnap = {
  paused: boolean;
  ball: { position: V; velocity: V; radius: number };
  wall: { a: V; b: V };
  colliding: boolean;
  overlay: { vi: V | null; vf: V | null; projection: V | null };
};
type Setup = { layers: string[] | null; concealed: boolean };

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const url = (path: string) => pageUrl(inject('baseUrl'), path);

async function open(path: string, viewport = { width: 1280, height: 720 }): Promise<OpenedPage> {
  const o = await openPage(browser, url(path), { viewport });
  await waitForHook(o.page);
  await expect
    .poll(() =>
      o.page.evaluate(
        () => (window.ricochet as unknown as { guide?: unknown })?.guide !== undefined,
      ),
    )
    .toBe(true);
  return o;
}
const guideStep = (page: Page) =>
  page.evaluate(() =>
    (window.ricochet as unknown as { guide: { step(): string | null } }).guide.step(),
  );
const guideSetup = (page: Page) =>
  page.evaluate(
    () => (window.ricochet as unknown as { guide: { setup(): unknown } }).guide.setup() as Setup,
  );

describe('guide links on pool.html', () => {
  // The worksheet's scene: wall a = (3, −3), b = (5, 3); Q4 puts the ball at rest at (−4, −1);
  // Q5 shoots it from (−2, 1.5) at (6, −1), which meets the wall near its middle.
  it.each([
    ['q4a', ['wallVec', 'wallCentre']],
    ['q4b', ['wallVec', 'perp', 'wallCentre', 'normal']],
    ['q4c', ['wallVec', 'normal', 'distance']],
    ['q4d', ['normal', 'distance']],
  ])('%s: the ball at rest, paused, only its overlays', async (id, layers) => {
    const o = await open(`pool.html?guide=${id}`);
    try {
      expect(await guideStep(o.page)).toBe(id);
      const s = await snap<WsSnap>(o.page);
      expect(s.paused).toBe(true);
      expect(s.ball.position).toEqual({ x: -4, y: -1 });
      expect(s.ball.velocity).toEqual({ x: 0, y: 0 });
      expect((await guideSetup(o.page)).layers?.sort()).toEqual([...layers].sort());
      await expect.poll(() => o.page.locator('.guide-title').textContent()).not.toBe('');
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('q4d: the ball does not move; dragged onto the wall it reads "collision detected"', async () => {
    const o = await open('pool.html?guide=q4d');
    try {
      const before = await snap<WsSnap>(o.page);
      const ticks = await o.page.evaluate(() => window.ricochet!.ticks);
      // A third of a second of animation frames passes (the paused loop sleeps through them)…
      await frames(o.page, 20);
      const after = await snap<WsSnap>(o.page);
      expect(after.ball.position).toEqual(before.ball.position); // …and the ball stays put,
      expect(after.paused).toBe(true);
      expect(await o.page.evaluate(() => window.ricochet!.ticks)).toBe(ticks); // nothing stepped
      expect(await o.page.locator('#status').textContent()).toMatch(/no collision/);
      // The wall's middle is (4, 0): drag the ball's centre there.
      await dragWorld(o.page, before.ball.position, { x: 4, y: 0 });
      await expect
        .poll(() => o.page.locator('#status').textContent())
        .toMatch(/collision detected/);
      expect((await snap<WsSnap>(o.page)).colliding).toBe(true);
    } finally {
      await o.close();
    }
  });

  it('Q5 steps 1–4: one bounce, paused, perp → n → P → vf added one at a time', async () => {
    const o = await open('pool.html?guide=q5-1');
    try {
      const seen: string[][] = [];
      for (const id of ['q5-1', 'q5-2', 'q5-3', 'q5-4']) {
        expect(await guideStep(o.page)).toBe(id);
        const s = await snap<WsSnap>(o.page);
        expect(s.paused).toBe(true);
        // The bounce happened: vi is the shot, vf = (−5.4, 2.8) worked by hand (predict.test.ts).
        expect(s.overlay.vi).toEqual({ x: 6, y: -1 });
        expect(s.overlay.vf!.x).toBeCloseTo(-5.4, 9);
        expect(s.overlay.vf!.y).toBeCloseTo(2.8, 9);
        seen.push((await guideSetup(o.page)).layers ?? []);
        if (id !== 'q5-4') await o.page.locator('.guide-nav button', { hasText: 'Next' }).click();
      }
      expect(seen[0]).toContain('perp');
      expect(seen[0]).not.toContain('normal');
      expect(seen[1]).toContain('normal');
      expect(seen[1]).not.toContain('projection');
      expect(seen[2]).toContain('projection');
      expect(seen[2]).not.toContain('vf');
      expect(seen[3]).toContain('vf');
    } finally {
      await o.close();
    }
  });

  it('without ?guide= the guide is fetched only on Open, then opens on this page’s first step', async () => {
    // The guide loads on demand (src/app/guide/onDemand.ts) to keep the page's first download
    // light: before Open no guide step code has arrived and step() is null; Open brings it.
    const o = await open('pool.html?paused=1');
    try {
      const fetched: string[] = [];
      o.page.on('request', (r) => {
        if (/\/assets\/(steps|mount)-/.test(r.url())) fetched.push(r.url());
      });
      expect(await guideStep(o.page)).toBeNull();
      expect(await o.page.locator('.guide-select').count()).toBe(0);
      await o.page.locator('.guide .guide-head button', { hasText: 'Open' }).click();
      await expect.poll(() => guideStep(o.page)).toBe('q4a');
      expect(fetched.length).toBeGreaterThan(0);
      await expect.poll(() => o.page.locator('.guide-select').count()).toBe(1);
    } finally {
      await o.close();
    }
  });

  it('an unknown step: a notice and the first step (Part 1, on Pong: a link to it)', async () => {
    const o = await open('pool.html?guide=q99');
    try {
      expect(await guideStep(o.page)).toBe('part1');
      await expect
        .poll(() => o.page.locator('.notice').allTextContents())
        .toContainEqual(expect.stringMatching(/There is no guide step "q99"/));
      const link = o.page.locator('.guide-elsewhere a');
      expect(await link.getAttribute('href')).toBe('./pong.html?physics=engine&guide=part1');
      // The scene was left as the address gave it: no set-up for another page's step.
      expect((await snap<WsSnap>(o.page)).ball.position).toEqual({ x: -4, y: -1 });
    } finally {
      await o.close();
    }
  });

  it('"Your code" opens the step’s exercise tab', async () => {
    const o = await open('pool.html?guide=q4b');
    try {
      await o.page.locator('.guide-code button').click();
      const tab = o.page.locator('[role="tab"][aria-controls$="-normalVector"]');
      await expect.poll(() => tab.getAttribute('aria-selected'), { timeout: 20_000 }).toBe('true');
    } finally {
      await o.close();
    }
  });
});

describe('predict, then reveal', () => {
  const fill = async (page: Page, v: Record<string, string>) => {
    for (const [k, text] of Object.entries(v)) await page.fill(`[data-predict="${k}"]`, text);
    await page.click('[data-predict-action="check"]');
  };
  // By hand (see tests/sim/worksheet/predict.test.ts): n = (−0.95, 0.32), P = (−5.7, 1.9),
  // vf = (−5.4, 2.8) for vi = (6, −1) against the worksheet's wall.
  const right = {
    'n.x': '-0.95',
    'n.y': '0.32',
    'P.x': '-5.7',
    'P.y': '1.9',
    'vf.x': '-5.4',
    'vf.y': '2.8',
  };

  it('hides n, P and vf, rejects four mistakes with their hints, accepts the answer, reveals', async () => {
    const o = await open('pool.html?guide=predict');
    try {
      const { page } = o;
      const setup = await guideSetup(page);
      expect(setup.concealed).toBe(true);
      for (const hidden of ['normal', 'projection', 'twoP', 'vf'])
        expect(setup.layers).not.toContain(hidden);
      expect(await page.locator('#numbers').textContent()).toMatch(/\? \(predict it\)/);
      expect(await page.locator('#numbers').textContent()).not.toMatch(/-0\.949/);
      const s = await snap<WsSnap>(page);
      expect(s.paused).toBe(true);
      expect(s.overlay.vf).toBeNull(); // not bounced yet

      const verdict = (k: string) => page.locator(`[data-verdict="${k}"]`).textContent();
      await fill(page, { ...right, 'n.x': '-6', 'n.y': '2' });
      expect(await verdict('n')).toMatch(/n is not unit length/);
      await fill(page, { ...right, 'P.x': '5.7', 'P.y': '-1.9' });
      expect(await verdict('P')).toMatch(/P points along \+vi: you projected vi, not −vi/);
      await fill(page, { ...right, 'vf.x': '0.3', 'vf.y': '0.9' });
      expect(await verdict('vf')).toMatch(/vf = vi \+ P: you added P once/);
      await fill(page, { ...right, 'n.x': '0.95', 'n.y': '-0.32' });
      expect(await verdict('n')).toMatch(/Sign of n flipped/);
      expect(await page.locator('.guide-predict-summary').getAttribute('data-ok')).toBe('false');

      await fill(page, right);
      for (const k of ['n', 'P', 'vf']) expect(await verdict(k)).toMatch(/✓/);
      expect(await page.locator('.guide-predict-summary').getAttribute('data-ok')).toBe('true');
      expect((await snap<WsSnap>(page)).overlay.vf).toBeNull(); // checking does not reveal

      await page.click('[data-predict-action="reveal"]');
      const after = await snap<WsSnap>(page);
      expect(after.overlay.vf!.x).toBeCloseTo(-5.4, 9);
      expect(after.overlay.vf!.y).toBeCloseTo(2.8, 9);
      const shown = await guideSetup(page);
      expect(shown.concealed).toBe(false);
      expect(shown.layers).toEqual(expect.arrayContaining(['normal', 'projection', 'twoP', 'vf']));
      expect(await page.locator('#numbers').textContent()).toMatch(/-0\.949/);
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('typed values', () => {
  const typeScene = async (page: Page, v: Record<string, string>) => {
    for (const [k, text] of Object.entries(v)) await page.fill(`[data-typed="${k}"]`, text);
    await page.locator('#typed button[type="submit"]').click();
  };

  it('move the ball and the wall; bad input leaves the scene and says why', async () => {
    const o = await open('pool.html?paused=1');
    try {
      const { page } = o;
      await page.locator('#typed summary').click();
      expect(await page.locator('[data-typed="ballX"]').inputValue()).toBe('-4');
      await typeScene(page, {
        ballX: '-1.5',
        ballY: '2',
        vX: '3',
        vY: '−0.5',
        aX: '2',
        aY: '-2',
        bX: '6',
        bY: '2.5',
      });
      await expect.poll(() => page.locator('[data-typed-message]').textContent()).toBe('Applied.');
      const s = await snap<WsSnap>(page);
      expect(s.ball.position).toEqual({ x: -1.5, y: 2 });
      expect(s.ball.velocity).toEqual({ x: 3, y: -0.5 });
      expect(s.wall).toEqual({ a: { x: 2, y: -2 }, b: { x: 6, y: 2.5 } });

      for (const [field, text, why] of [
        ['ballX', 'two', /ball x: type a number/],
        ['ballY', '99', /ball y is off the table/],
        ['bX', '2.1', /the wall would be/],
      ] as const) {
        const bad: Record<string, string> =
          field === 'bX' ? { bX: text, bY: '-2' } : { [field]: text };
        await typeScene(page, bad);
        await expect.poll(() => page.locator('[data-typed-message]').textContent()).toMatch(why);
        expect(await page.locator('[data-typed-message]').getAttribute('data-kind')).toBe('error');
        expect(await page.locator(`[data-typed="${field}"]`).getAttribute('aria-invalid')).toBe(
          'true',
        );
        expect(await snap<WsSnap>(page)).toEqual(s); // unchanged
        await page.locator('#typed button', { hasText: 'Read from the scene' }).click();
      }
    } finally {
      await o.close();
    }
  });

  it('saves the construction as a PNG wider than the scene (the numbers are drawn beside it)', async () => {
    const o = await open('pool.html?guide=q5-4');
    try {
      const { page } = o;
      await page.locator('#typed summary').click();
      const [download] = await Promise.all([
        page.waitForEvent('download'),
        page.locator('#save-png').click(),
      ]);
      expect(download.suggestedFilename()).toBe('ricochet-construction.png');
      const bytes = await downloadedBytes(download);
      expect([...bytes.subarray(0, 8)]).toEqual([137, 80, 78, 71, 13, 10, 26, 10]);
      const width = bytes.readUInt32BE(16);
      const sceneWidth = await page.evaluate(
        () => (document.getElementById('canvas') as HTMLCanvasElement).width,
      );
      expect(width).toBeGreaterThan(sceneWidth + 300);
    } finally {
      await o.close();
    }
  });
});

describe('guide links on pong.html', () => {
  it('q3c: the update-order demo loaded and paused, the debugger open', async () => {
    const o = await open('pong.html?guide=q3c');
    try {
      expect(await guideStep(o.page)).toBe('q3c');
      const s = await snap<{ paused: boolean; demo: string | null; bugs: Record<string, boolean> }>(
        o.page,
      );
      expect(s.paused).toBe(true);
      expect(s.demo).toBe('checkBeforeMove');
      expect(s.bugs.checkBeforeMove).toBe(true);
      expect(await o.page.locator('#side').isVisible()).toBe(true);
      expect(await o.page.locator('#side .guide').isVisible()).toBe(true);
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('q3b: the position-correction demo', async () => {
    const o = await open('pong.html?guide=q3b');
    try {
      const s = await snap<{ paused: boolean; demo: string | null }>(o.page);
      expect(s).toMatchObject({ paused: true, demo: 'noPositionCorrection' });
    } finally {
      await o.close();
    }
  });

  it('q3a and part1: computer vs computer running on the step’s physics, debugger open', async () => {
    // part1 without physics=engine in the address: the guide switches the page to the engine.
    for (const path of [
      'pong.html?guide=q3a',
      'pong.html?physics=engine&guide=part1',
      'pong.html?guide=part1',
    ]) {
      const o = await open(path);
      try {
        const id = path.endsWith('part1') ? 'part1' : 'q3a';
        expect(await guideStep(o.page)).toBe(id);
        type S = { paused: boolean; demo: string | null; physics: string };
        const want = id === 'part1' ? 'engine' : 'hand-written';
        // The engine loads on demand: poll until the step's physics is in force and playing.
        await expect
          .poll(() => snap<S>(o.page), { timeout: 20_000 })
          .toMatchObject({ paused: false, demo: null, physics: want });
        // The "open it on the other physics" note is hidden once the physics match.
        await expect
          .poll(() => o.page.locator('#side .guide-extras .guide-elsewhere').isVisible())
          .toBe(false);
        expect(await o.page.locator('#side .guide-title').textContent()).toMatch(
          id === 'part1' ? /physics engine/ : /HandleBoundaryCollision/,
        );
      } finally {
        await o.close();
      }
    }
  });
});

describe('teacher.html', () => {
  it('is linked from the index and links every guide step to a page that opens it', async () => {
    const index = await openPage(browser, url('index.html'));
    try {
      await index.page.locator('a[href="./teacher.html"]').click();
      await index.page.waitForURL(/teacher\.html$/);
      await expect.poll(() => index.page.locator('#step-links a').count()).toBe(15);
      const hrefs = await index.page
        .locator('#step-links a')
        .evaluateAll((as) => as.map((a) => (a as HTMLAnchorElement).href));
      const lesson = await index.page
        .locator('.teacher-lesson a[data-step]')
        .evaluateAll((as) => as.map((a) => (a as HTMLAnchorElement).getAttribute('href')));
      expect(lesson.every((h) => h !== null && /guide=/.test(h))).toBe(true);
      expect(index.problems()).toEqual([]);
      // Two of them followed for real: the page opens on that step.
      for (const href of [hrefs[3]!, hrefs[7]!]) {
        const o = await open(new URL(href).pathname.slice(1) + new URL(href).search);
        try {
          expect(await guideStep(o.page)).toBe(new URL(href).searchParams.get('guide'));
        } finally {
          await o.close();
        }
      }
    } finally {
      await index.close();
    }
  });
});
