/**
 * The "Your code" editor's keyboard in real Chromium (@codemirror/commands): typing, undo and
 * redo (also of "Reset to starter", whose message promises Ctrl+Z brings the code back), Tab
 * indents without leaving, and Escape then Tab leaves the editor (keyboard users are not trapped).
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { type Browser, type Page, launchBrowser, openPage, pageUrl, waitForHook } from './harness';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

const text = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const box = [...document.querySelectorAll<HTMLElement>('.code-editor')].find((b) => !b.hidden);
    return [...(box?.querySelectorAll('.cm-line') ?? [])].map((l) => l.textContent).join('\n');
  });
const inEditor = (page: Page): Promise<boolean> =>
  page.evaluate(() => document.activeElement?.closest('.cm-editor') !== null);

describe('the code editor keyboard', () => {
  it('undo and redo, Reset then Ctrl+Z, Tab indents, Escape then Tab leaves', async () => {
    const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pool.html'));
    const { page } = opened;
    try {
      await waitForHook(page);
      await page.getByRole('button', { name: 'Open the code editor' }).click();
      await page.getByRole('tab', { name: 'wallVec' }).click();
      const content = page.getByRole('textbox', { name: 'Your code: wallVector' });
      await content.click();
      const starter = await text(page);
      expect(starter).toContain('function wallVector');
      await page.keyboard.press('Control+End');
      await page.keyboard.type('// mine');
      await expect.poll(() => text(page)).toContain('// mine');
      await page.keyboard.press('Control+z');
      await expect.poll(() => text(page)).toBe(starter);
      await page.keyboard.press('Control+Shift+z');
      await expect.poll(() => text(page)).toContain('// mine');
      await page.keyboard.press('Control+z');
      await page.keyboard.press('Control+y');
      await expect.poll(() => text(page)).toContain('// mine');

      // Reset to starter, then Ctrl+Z in the editor brings the student's code back.
      await page.getByRole('button', { name: 'Reset to starter' }).click();
      await expect.poll(() => text(page)).toBe(starter);
      await content.click();
      await page.keyboard.press('Control+z');
      await expect.poll(() => text(page)).toContain('// mine');

      // Tab indents the whole line (the cursor at its end) and keeps the focus in the editor.
      const closing = (): Promise<string | undefined> =>
        text(page).then((t) => t.split('\n').at(-2));
      await page.keyboard.press('Control+End');
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('End');
      const before = (await closing())!;
      expect(before.trim()).toBe('}');
      await page.keyboard.press('Tab');
      await expect.poll(closing).toBe(`  ${before}`);
      expect(await inEditor(page)).toBe(true);

      // Escape, then Tab: the focus leaves the editor to the next control, the text unchanged.
      await page.keyboard.press('Escape');
      await page.keyboard.press('Tab');
      await expect.poll(() => inEditor(page)).toBe(false);
      expect(await closing()).toBe(`  ${before}`);
      const describedBy = await content.getAttribute('aria-describedby');
      expect(await page.locator(`#${describedBy}`).textContent()).toMatch(/Esc, then Tab/);
      expect(opened.problems()).toEqual([]);
    } finally {
      await opened.close();
    }
  }, 120_000);
});
