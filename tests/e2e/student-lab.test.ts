/**
 * "Your code" on lab.html in real Chromium: the student's IsCollidingWith and response, saved on
 * the pool page, are measured on the lab's single-ball scenes in the code worker and shown as
 * rows labelled "your code"; a NaN response is reported with the function's name, not a crash.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { type Browser, type Page, launchBrowser, openPage, pageUrl, waitForHook } from './harness';

const IS_COLLIDING = `function isCollidingWith(ball, wall) {
  const ab = { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
  let t = ((ball.position.x - wall.a.x) * ab.x + (ball.position.y - wall.a.y) * ab.y) / (ab.x * ab.x + ab.y * ab.y);
  t = Math.max(0, Math.min(1, t));
  return Math.hypot(ball.position.x - (wall.a.x + t * ab.x), ball.position.y - (wall.a.y + t * ab.y)) <= ball.radius;
}`;
const RESPONSE = `function collisionResponse(vi, wall) {
  const n = Vector2.Perpendicular(new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y)).normalized;
  return Vector2.Project(Vector2.from(vi).negated(), n).times(2).plus(vi);
}`;

/** The page's problems, less the requests our own page.goto cut off (index → pool → lab). */
const problems = (all: string[]): string[] => all.filter((p) => !/net::ERR_ABORTED$/.test(p));

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

async function saveOnPool(page: Page, response: string): Promise<void> {
  await page.goto(pageUrl(inject('baseUrl'), 'pool.html'));
  await waitForHook(page);
  for (const [e, s] of [
    ['isColliding', IS_COLLIDING],
    ['response', response],
  ] as const) {
    await page.evaluate(
      ([e, s]) =>
        (
          window.ricochet as unknown as {
            studentCode: { set(e: string, s: string): Promise<unknown> };
          }
        ).studentCode.set(e, s),
      [e, s] as const,
    );
  }
}

const yourRows = (page: Page) =>
  page
    .locator('#your-code-table tbody tr.your-code')
    .evaluateAll((trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent ?? '')));

describe('your code on the lab page', () => {
  it('measures the saved functions on the single-ball scenes, as rows labelled "your code"', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      await saveOnPool(page, RESPONSE);
      await page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
      await page.getByRole('button', { name: 'Measure your code' }).click();
      await expect
        .poll(() => page.locator('#your-code-title + p + button + p').textContent(), {
          timeout: 60_000,
        })
        .toMatch(/Measured 6 cases\./);
      const rows = await yourRows(page);
      expect(rows).toHaveLength(6);
      for (const r of rows) expect(r[2]).toBe('your code');
      // The worksheet's check is discrete: fine in the bounce house at 30 r/s, tunnels through
      // the paper wall at 3000 r/s (50 radii per step).
      const cell = (scene: RegExp, speed: string) =>
        rows.find((r) => scene.test(r[0]!) && r[1] === speed)!;
      expect(cell(/bounce/i, '30')[3]).toBe('none');
      expect(cell(/paper/i, '3000')[3]).toBe('tunnel');
      expect(problems(opened.problems())).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 180_000);

  it('a NaN response is reported with the function and the case, and the page carries on', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'index.html'));
    const { page } = opened;
    try {
      await saveOnPool(
        page,
        'function collisionResponse(vi, wall) {\n  return { x: NaN, y: 0 };\n}',
      );
      await page.goto(pageUrl(inject('baseUrl'), 'lab.html'));
      await page.getByRole('button', { name: 'Measure your code' }).click();
      await expect
        .poll(() => page.locator('#your-code-title + p + button + p').textContent(), {
          timeout: 60_000,
        })
        .toMatch(
          /collisionResponse\(vi, wall\): collisionResponse's result\.x is NaN — on bounce-house at 30 r\/s/,
        );
      expect(await page.getByRole('button', { name: 'Measure your code' }).isEnabled()).toBe(true);
      expect(problems(opened.problems())).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 180_000);
});
