/**
 * Question 1's practice quiz and the reflection, as guide steps in the built site:
 * pong.html?guide=q1 opens the quiz on the engine Pong, each answer is checked at once with its
 * why, and "Show me" sets Pong up; pool.html?guide=reflection opens three boxes whose word counts
 * follow the typing, whose text survives a reload, and which the Report prints.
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
    .poll(
      () =>
        o.page.evaluate(
          () =>
            (window.ricochet as unknown as { guide?: { step(): string | null } })?.guide?.step() ??
            null,
        ),
      { timeout: 20_000 },
    )
    .not.toBeNull();
  return o;
}
const step = (page: Page) =>
  page.evaluate(() =>
    (window.ricochet as unknown as { guide: { step(): string | null } }).guide.step(),
  );

describe('pong.html?guide=q1: the practice quiz', () => {
  it('opens the quiz, checks each answer at once with a why, and counts the right ones', async () => {
    const o = await open('pong.html?guide=q1');
    try {
      expect(await step(o.page)).toBe('q1');
      const items = o.page.locator('.guide-quiz-item');
      expect(await items.count()).toBeGreaterThanOrEqual(10);
      const dot = o.page.locator('[data-question="dot"]');
      await dot.locator('[data-choice="0"]').check();
      await expect
        .poll(() => dot.locator('.guide-quiz-verdict').textContent())
        .toMatch(/^✗ Not quite: the answer is “0: they are perpendicular”/);
      expect(await o.page.locator('.guide-quiz-score').textContent()).toBe(
        `0 of ${await items.count()} right`,
      );
      await dot.locator('[data-choice="1"]').check();
      await expect
        .poll(() => dot.locator('.guide-quiz-verdict').textContent())
        .toMatch(/^✓ Right\. a · b = 3 × \(−4\) \+ 4 × 3 = 0/);
      expect(await o.page.locator('.guide-quiz-score').textContent()).toMatch(/^1 of /);
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('"Show me" for tunnelling loads the discrete-step demo on the hand-written physics', async () => {
    const o = await open('pong.html?guide=q1');
    type S = { physics?: string; bugs?: { discreteStep?: boolean } };
    const state = () => o.page.evaluate(() => window.ricochet!.state() as S);
    try {
      await expect.poll(async () => (await state()).physics, { timeout: 20_000 }).toBe('engine');
      expect((await state()).bugs?.discreteStep).toBe(false);
      await o.page.locator('[data-show-me="ccd"]').click();
      await expect
        .poll(async () => (await state()).physics, { timeout: 20_000 })
        .toBe('hand-written');
      await expect
        .poll(async () => (await state()).bugs?.discreteStep, { timeout: 20_000 })
        .toBe(true);
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });
});

describe('pool.html?guide=reflection: the reflection', () => {
  it('counts words live, saves them, keeps them over a reload, and the Report prints them', async () => {
    const o = await open('pool.html?guide=reflection');
    try {
      expect(await step(o.page)).toBe('reflection');
      const boxes = o.page.locator('.guide-reflect textarea');
      expect(await boxes.count()).toBe(3);
      const text = Array.from({ length: 150 }, (_, i) => `word${i}`).join(' ');
      await boxes.nth(0).fill('The normal was hard');
      await expect
        .poll(() => o.page.locator('[data-count="1"]').textContent())
        .toBe('4 / 150 words');
      await boxes.nth(1).fill(text);
      await expect.poll(() => o.page.locator('[data-count="2"]').textContent()).toBe('✓ 150 words');
      await expect
        .poll(() => o.page.locator('.guide-reflect-status').textContent())
        .toMatch(/^Saved in this browser/);
      await o.page.reload();
      await waitForHook(o.page);
      await expect
        .poll(() => o.page.locator('.guide-reflect textarea').nth(0).inputValue(), {
          timeout: 20_000,
        })
        .toBe('The normal was hard');
      expect(await o.page.locator('.guide-reflect textarea').nth(1).inputValue()).toBe(text);
      // The Report in "Your code" prints the reflection.
      await o.page.locator('.student-code-box button.primary').first().click();
      const report = o.page.locator('.code-toolbar button', { hasText: 'Report' });
      await report.waitFor({ timeout: 30_000 });
      await report.click();
      await expect
        .poll(() => o.page.locator('.code-report').textContent(), { timeout: 10_000 })
        .toMatch(
          /Reflection1\. The most difficult part \(4 words, fewer than 150\)The normal was hard/,
        );
      expect(await o.page.locator('.code-report').textContent()).toContain('(150 words)');
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });
});
