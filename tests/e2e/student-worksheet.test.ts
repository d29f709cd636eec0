/**
 * The worksheet scene (pool.html) played on the student's functions in real Chromium: the code
 * worker takes the scene's steps (batched) and the overlay draws the worker's answers. Right
 * answers play as the built-in code does; a wrong normal is drawn wrong and bounces wrong; a NaN
 * pauses with a notice naming the function; an endless loop is stopped by the watchdog and the
 * built-in code takes over; and the hostile orders (toggling while paused or dragging, switching
 * scene mid-batch, reloading) leave a page that works. Timings are printed, never asserted.
 * One page takes the checks in order: each loads the shot again and sets all four functions.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';
import { printStepsPerSecond, setCode } from './student-helpers';
import { type V, dragWorld, snap } from './pool-helpers';

type Report = { passed: number; failed: number; error: string | null };
type Ws = {
  scene: string;
  steps: number;
  paused: boolean;
  code: string[] | null;
  ball: { position: V; velocity: V; radius: number };
  wall: { a: V; b: V };
  colliding: boolean;
  overlay: { wallVec: V; normal: V | null; vf: V | null };
  lastBounce: { vf: V; normal: V } | null;
};

const set = (page: Page, exercise: string, source: string) =>
  setCode<Report>(page, exercise, source);

const RIGHT: Record<string, string> = {
  wallVector: `function wallVector(wall) {
  return { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
}`,
  normalVector: `function normalVector(wall) {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  return Vector2.Perpendicular(wallVec).normalized;
}`,
  isColliding: `function isCollidingWith(ball, wall) {
  const ab = { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
  let t = ((ball.position.x - wall.a.x) * ab.x + (ball.position.y - wall.a.y) * ab.y) / (ab.x * ab.x + ab.y * ab.y);
  t = Math.max(0, Math.min(1, t));
  const dx = ball.position.x - (wall.a.x + t * ab.x);
  const dy = ball.position.y - (wall.a.y + t * ab.y);
  return Math.hypot(dx, dy) <= ball.radius;
}`,
  response: `function collisionResponse(vi, wall) {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const n = Vector2.Perpendicular(wallVec).normalized;
  const P = Vector2.Project(Vector2.from(vi).negated(), n);
  return P.times(2).plus(vi);
}`,
};
/** A normal along the wall (the wrong axis): drawn along the wall, and the bounce goes through it. */
const ALONG = `function normalVector(wall) {
  return new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y).normalized;
}`;

// The default scene shot at the wall's face: it bounces at step 74 (dt 0.01).
const SHOT = 'pool.html?scene=worksheet&method=discrete&v=10,1&paused=1';

const use = (page: Page, on: boolean): Promise<void> =>
  page.evaluate(
    (o) =>
      (
        window.ricochet as unknown as { studentCode: { use(on: boolean): Promise<void> } }
      ).studentCode.use(o),
    on,
  );

/** Steps (paused) to `target`, in chunks the worker takes in a batch, waiting for each. */
async function stepTo(page: Page, target: number): Promise<Ws> {
  for (;;) {
    const s = await snap<Ws>(page);
    if (s.steps >= target) return s;
    const k = Math.min(60, target - s.steps);
    await page.evaluate((n) => window.ricochet!.step(n), k);
    await page.waitForFunction(
      (want) => (window.ricochet!.state() as { steps: number }).steps >= want,
      s.steps + k,
      { timeout: 20_000 },
    );
  }
}

/** The shot loaded again on the file's page, with these functions set (and saved). */
async function openWith(sources: Record<string, string>): Promise<OpenedPage> {
  await shared.page.goto(pageUrl(inject('baseUrl'), SHOT));
  await waitForHook(shared.page);
  for (const [e, src] of Object.entries(sources)) await set(shared.page, e, src);
  return shared;
}

const dist = (a: V, b: V) => Math.hypot(a.x - b.x, a.y - b.y);
const CHECKPOINTS = [30, 60, 74, 75, 90, 120];

let browser: Browser;
let shared: OpenedPage;
let builtIn: Ws[];
beforeAll(async () => {
  browser = await launchBrowser();
  // The built-in code's run, the reference for the student's (no code set yet on this page).
  shared = await openPage(browser, pageUrl(inject('baseUrl'), SHOT));
  await waitForHook(shared.page);
  builtIn = [];
  for (const n of CHECKPOINTS) builtIn.push(await stepTo(shared.page, n));
  expect(builtIn.at(-1)!.lastBounce).not.toBeNull();
});
afterAll(async () => {
  await shared?.close();
  await browser?.close();
});

describe('the worksheet scene on the student code', () => {
  it('right answers play as the built-in code: the same positions over 120 steps, through the bounce', async () => {
    const opened = await openWith(RIGHT);
    const { page } = opened;
    await page.getByRole('button', { name: 'Use my code' }).click();
    await expect
      .poll(() => snap<Ws>(page).then((s) => s.code))
      .toEqual(['wallVector', 'normalVector', 'isColliding', 'response']);
    expect(
      await page.getByRole('button', { name: 'Use my code' }).getAttribute('aria-pressed'),
    ).toBe('true');
    const t0 = Date.now();
    for (const [i, n] of CHECKPOINTS.entries()) {
      const s = await stepTo(page, n);
      const b = builtIn[i]!;
      expect(s.steps).toBe(b.steps);
      expect(dist(s.ball.position, b.ball.position), `step ${n}`).toBeLessThan(1e-9);
      expect(dist(s.ball.velocity, b.ball.velocity), `step ${n}`).toBeLessThan(1e-9);
    }
    console.log(`120 steps on the student's code, paused and stepped: ${Date.now() - t0} ms`);
    // The worker took them (the built-in code would give the same positions).
    const run = await page.evaluate(() =>
      (
        window.ricochet as unknown as { studentCode: { stepsRun(): number } }
      ).studentCode.stepsRun(),
    );
    expect(run).toBe(120);
    // Playing in real time: the worker keeps up with the scene's 100 Hz (printed, not asserted).
    await page.evaluate(() => window.ricochet!.resume());
    await printStepsPerSecond(page, 'student worksheet', 200, 100, 30_000);
    // The badge on the scene says so, and takes the scene back to the built-in code.
    const badge = page.locator('#stage .code-badge');
    expect(await badge.isVisible()).toBe(true);
    expect(await badge.textContent()).toMatch(/Your code plays this scene/);
    await page.getByRole('button', { name: 'Back to built-in' }).click(); // the badge's button
    await expect.poll(() => snap<Ws>(page).then((s) => s.code)).toBeNull();
    expect(await badge.isVisible()).toBe(false);
    expect(
      await page.getByRole('button', { name: 'Use built-in' }).getAttribute('aria-pressed'),
    ).toBe('true');
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it('a normal along the wall is drawn along the wall (also while paused) and bounces differently', async () => {
    const opened = await openWith({ ...RIGHT, normalVector: ALONG, response: '' });
    const { page } = opened;
    const before = await snap<Ws>(page);
    const right = before.overlay.normal!;
    await use(page, true);
    // Paused: nothing steps, but the overlay draws the student's vector within a few frames.
    const w = before.wall;
    const len = Math.hypot(w.b.x - w.a.x, w.b.y - w.a.y);
    const along = { x: (w.b.x - w.a.x) / len, y: (w.b.y - w.a.y) / len };
    await expect
      .poll(() => snap<Ws>(page).then((s) => dist(s.overlay.normal!, along)))
      .toBeLessThan(1e-12);
    expect((await snap<Ws>(page)).steps).toBe(before.steps);
    expect(dist(right, along)).toBeGreaterThan(1); // visibly different: 90° apart
    const s = await stepTo(page, 90);
    const b = builtIn[CHECKPOINTS.indexOf(90)]!;
    expect(s.lastBounce).not.toBeNull();
    expect(dist(s.lastBounce!.vf, b.lastBounce!.vf)).toBeGreaterThan(1);
    expect(dist(s.ball.position, b.ball.position)).toBeGreaterThan(0.5);
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it('a NaN mid-play pauses with a notice naming the function; the built-in code takes over at once', async () => {
    const opened = await openWith({
      ...RIGHT,
      response: `function collisionResponse(vi, wall) {
  return { x: NaN, y: vi.y };
}`,
    });
    const { page } = opened;
    await use(page, true);
    await page.evaluate(() => window.ricochet!.resume());
    await page.waitForFunction(() => window.ricochet!.paused, null, { timeout: 30_000 });
    await expect
      .poll(() => page.locator('#notices').textContent())
      .toMatch(
        /Paused: collisionResponse\(vi, wall\).*collisionResponse's result\.x is NaN.*called with \{"vi"/,
      );
    const stopped = await snap<Ws>(page);
    expect(Number.isFinite(stopped.ball.position.x)).toBe(true);
    await page.getByRole('button', { name: 'Use the built-in code' }).click();
    await expect.poll(() => snap<Ws>(page).then((s) => s.code)).toBeNull();
    const s = await stepTo(page, stopped.steps + 20);
    expect(s.lastBounce?.vf.x).not.toBeNaN();
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it('an endless loop is stopped by the watchdog and the scene plays on the built-in code', async () => {
    const opened = await openWith({
      ...RIGHT,
      isColliding: `function isCollidingWith(ball, wall) {
  if (ball.position.x > 0) while (true) {}
  return false;
}`,
    });
    const { page } = opened;
    await use(page, true);
    await page.evaluate(() => window.ricochet!.resume());
    await expect
      .poll(() => page.locator('#notices').textContent(), { timeout: 30_000 })
      .toMatch(
        /isCollidingWith\(ball, wall\) during play did not finish within 1 s.*built-in code plays the scene now/,
      );
    await expect.poll(() => snap<Ws>(page).then((s) => s.code)).toBeNull();
    expect(
      await page.getByRole('button', { name: 'Use built-in' }).getAttribute('aria-pressed'),
    ).toBe('true');
    const s0 = await snap<Ws>(page);
    expect(s0.paused).toBe(false);
    await page.waitForFunction(
      (n) => (window.ricochet!.state() as { steps: number }).steps > n + 20,
      s0.steps,
    );
    expect(opened.problems()).toEqual([]);
  }, 180_000);

  it('hostile order: toggling while paused and mid-drag, switching scene mid-batch, reloading', async () => {
    const opened = await openWith({ ...RIGHT, normalVector: ALONG });
    const { page } = opened;
    // Toggling while paused, quickly and repeatedly: nothing steps, the last choice holds.
    const s0 = await snap<Ws>(page);
    for (const on of [true, false, true, false, true]) await use(page, on);
    await expect.poll(() => snap<Ws>(page).then((s) => s.code?.length ?? 0)).toBe(4);
    expect((await snap<Ws>(page)).steps).toBe(s0.steps);

    // Toggling in the middle of a drag: the ball ends where it was released, on the wall,
    // and the student's IsCollidingWith (through the worker) says so.
    const ball = s0.ball.position;
    const a = await page.evaluate((p) => window.ricochet!.worldToScreen(p), ball);
    const onWall = { x: 4, y: 0 };
    const b = await page.evaluate((p) => window.ricochet!.worldToScreen(p), onWall);
    await page.mouse.move(a.x, a.y);
    await page.mouse.down();
    await page.mouse.move((a.x + b.x) / 2, (a.y + b.y) / 2, { steps: 4 });
    await use(page, false);
    await use(page, true);
    await page.mouse.move(b.x, b.y, { steps: 4 });
    await page.mouse.up();
    await expect
      .poll(() => snap<Ws>(page).then((s) => dist(s.ball.position, onWall)))
      .toBeLessThan(0.05);
    await expect.poll(() => snap<Ws>(page).then((s) => s.colliding)).toBe(true);

    // Shoot and play; switch to the table mid-batch and back.
    await dragWorld(page, { x: 4, y: 0 }, { x: -4, y: -1 });
    await page.evaluate(() => window.ricochet!.resume());
    const playing = await snap<Ws>(page);
    await page.evaluate(() => {
      const r = window.ricochet as unknown as {
        setScene(s: string): void;
        step(n: number): void;
      };
      r.step(30);
      r.setScene('pool');
    });
    const pool = await snap<Ws>(page);
    expect(pool.scene).toBe('pool');
    expect(pool.code).toBeNull();
    expect(await page.locator('#stage .code-badge').isVisible()).toBe(false); // not on the table
    await page.evaluate(() =>
      (window.ricochet as unknown as { setScene(s: string): void }).setScene('worksheet'),
    );
    await expect.poll(() => snap<Ws>(page).then((s) => s.code?.length ?? 0)).toBe(4);
    await page.evaluate(() => window.ricochet!.resume());
    await page.waitForFunction(
      (n) => (window.ricochet!.state() as { steps: number }).steps > n + 30,
      playing.steps,
    );

    // Reload: the built-in code plays, the student's code is kept (saved per exercise).
    expect(opened.problems()).toEqual([]);
    const seen = opened.problems().length;
    await page.reload();
    await waitForHook(page);
    expect((await snap<Ws>(page)).code).toBeNull();
    await page.getByRole('button', { name: 'Open the code editor' }).click();
    await page.getByRole('tab', { name: 'normalVec' }).click();
    await expect
      .poll(() => page.getByRole('textbox', { name: 'Your code: normalVector' }).textContent())
      .toContain('.normalized');
    expect(
      await page.getByRole('button', { name: 'Use built-in' }).getAttribute('aria-pressed'),
    ).toBe('true');
    const after = opened.problems().slice(seen);
    expect(after).toEqual([]);
  }, 240_000);
});
