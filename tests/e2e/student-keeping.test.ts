/**
 * Keeping a student's work on pool.html in real Chromium (issue 11, item 6): Download .ts gives
 * the editor's code in a file named after the function, Load .ts puts a file back (a file too big
 * to be one function is refused with a message), Run saves the code so a reload keeps it, Share
 * link round-trips on Pool (the page's own address rewrite used to drop the hash, so a shared
 * link's code never arrived), and Report prints only the report, with each case's picture.
 * One pool.html page takes the checks in order; a Share link opens in a fresh browser context.
 */
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import {
  type Browser,
  type OpenedPage,
  type Page,
  downloadedBytes,
  launchBrowser,
  openPage,
  pageUrl,
  waitForHook,
} from './harness';

let browser: Browser;
let opened: OpenedPage;
beforeAll(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pool.html'));
});
afterAll(async () => {
  await opened?.close();
  await browser?.close();
});

const RESPONSE = `function collisionResponse(vi, wall) {
  const n = Vector2.Perpendicular(new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y)).normalized;
  return Vector2.Project(Vector2.from(vi).negated(), n).times(2).plus(vi);
}`;
/** A mutant: vf = vi (no bounce), which fails the checks. */
const SAME = 'function collisionResponse(vi, wall) {\n  return vi;\n}';

/** The text of the editor on show. */
const shown = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const box = [...document.querySelectorAll<HTMLElement>('.code-editor')].find((b) => !b.hidden);
    return [...(box?.querySelectorAll('.cm-line') ?? [])].map((l) => l.textContent).join('\n');
  });

/** Puts `source` into the Response tab through `window.ricochet.studentCode` (checks it, saves it). */
async function setResponse(page: Page, source: string): Promise<void> {
  await page.evaluate(
    (s) =>
      (
        window.ricochet as unknown as {
          studentCode: { set(e: string, s: string): Promise<unknown> };
        }
      ).studentCode.set('response', s),
    source,
  );
}

async function openResponse(page: Page): Promise<void> {
  await waitForHook(page);
  await page.getByRole('button', { name: 'Open the code editor' }).click();
  await page.getByRole('tab', { name: 'Response' }).click();
}

describe('keeping your code on the Pool page', () => {
  it('downloads and loads .ts files, refuses a file too big, and keeps Run code through a reload', async () => {
    const { page } = opened;
    await openResponse(page);
    await setResponse(page, RESPONSE);
    await expect.poll(() => shown(page)).toBe(RESPONSE);

    // Download: the file is the editor's text, named after the worksheet's function.
    const [download] = await Promise.all([
      page.waitForEvent('download'),
      page.getByRole('button', { name: 'Download .ts' }).click(),
    ]);
    expect(download.suggestedFilename()).toBe('collisionResponse.ts');
    expect((await downloadedBytes(download)).toString('utf8')).toBe(RESPONSE);

    // Load: a file replaces the editor's text (not yet run), and says so.
    const file = page.locator('.code-panel input[type=file]');
    await file.setInputFiles({
      name: 'mutant.ts',
      mimeType: 'text/plain',
      buffer: Buffer.from(SAME),
    });
    await expect.poll(() => shown(page)).toBe(SAME);
    await expect
      .poll(() => page.locator('.code-panel').textContent())
      .toMatch(/Loaded mutant\.ts into Response\. Press Run to check it\./);
    // A file far bigger than one function is refused, and the editor keeps its text.
    await file.setInputFiles({
      name: 'huge.ts',
      mimeType: 'text/plain',
      buffer: Buffer.alloc(300_000, 'x'),
    });
    await expect
      .poll(() => page.locator('.code-panel').textContent())
      .toMatch(/huge\.ts is too big \(300 KB\) to be code for one function: the limit is 100 KB\./);
    expect(await shown(page)).toBe(SAME);

    // Run checks the loaded mutant (vf = vi fails) and saves it: a reload shows it again.
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await expect
      .poll(() => page.locator('.code-panel').textContent(), { timeout: 20_000 })
      .toMatch(/Checked in \d+ ms/);
    await page.reload();
    await openResponse(page);
    await expect.poll(() => shown(page)).toBe(SAME);
    expect(opened.problems()).toEqual([]);
  }, 120_000);

  it('Share link on Pool: opened in a fresh browser the code is shown, not run, until Run', async () => {
    const first = opened.page;
    await setResponse(first, SAME);
    await first.getByRole('button', { name: 'Share link' }).click();
    const url = await first.getByRole('textbox', { name: 'Share link' }).inputValue();
    expect(url).toMatch(/\/pool\.html\?.*#code=/);
    // A fresh browser context: nothing of the code is saved there.
    const linked = await openPage(browser, url);
    const { page } = linked;
    try {
      await waitForHook(page);
      // The panel opens by itself for a link's code, and says it has not run.
      await expect
        .poll(() => page.locator('.code-panel').textContent(), { timeout: 20_000 })
        .toMatch(/came from a link.*runs only when you press Run/);
      await page.getByRole('tab', { name: 'Response' }).click();
      await expect.poll(() => shown(page)).toBe(SAME);
      expect(await page.locator('.code-summary').textContent()).toMatch(/not run/);
      await page.getByRole('button', { name: 'Run', exact: true }).click();
      await expect
        .poll(() => page.locator('.code-panel').textContent(), { timeout: 20_000 })
        .toMatch(/Checked in \d+ ms/);
      expect(linked.problems()).toEqual([]);
    } finally {
      await linked.close();
    }
  }, 120_000);

  it('Report shows each exercise with its code, results and pictures; Print prints only the report', async () => {
    // window.print is replaced by a recorder: what the printed page would show, at print time.
    const { page } = opened;
    await page.evaluate(() => {
      const w = window as unknown as { printed: unknown[] };
      w.printed = [];
      window.print = () => {
        const shownKids = [...document.body.children].filter(
          (n) => getComputedStyle(n).display !== 'none',
        );
        w.printed.push({
          shown: shownKids.map((n) => n.className),
          images: document.querySelectorAll('.code-print-copy img').length,
          text: shownKids.map((n) => n.textContent ?? '').join(' '),
        });
      };
    });
    // The panel is open (the checks before left it so): the Response tab.
    await page.getByRole('tab', { name: 'Response' }).click();
    await setResponse(page, SAME);
    await page.getByRole('button', { name: 'Report' }).click();
    const report = page.getByRole('region', { name: 'Report' });
    await expect.poll(() => report.isVisible()).toBe(true);
    const text = (await report.textContent()) ?? '';
    for (const title of ['wallVec', 'normalVec', 'IsCollidingWith', 'Response'])
      expect(text).toContain(title);
    expect(text).toContain('return vi;');
    // The failing mutant's cases are drawn as pictures (images, so they print), on white paper
    // (the report's pictures used the screen's near-black background: pages of ink).
    expect(await report.locator('img').count()).toBeGreaterThan(0);
    const corner = await report
      .locator('img')
      .first()
      .evaluate(async (img: HTMLImageElement) => {
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.naturalWidth;
        c.height = img.naturalHeight;
        const ctx = c.getContext('2d')!;
        ctx.drawImage(img, 0, 0);
        return [...ctx.getImageData(2, c.height - 3, 1, 1).data];
      });
    expect(corner).toEqual([255, 255, 255, 255]);

    // Under print media the page's own print rules hide its panels, so the report's Print
    // button (just before the report) is pressed from script, as a click would.
    await page.emulateMedia({ media: 'print' });
    await page.evaluate(() =>
      [...document.querySelectorAll('button')]
        .find(
          (b) =>
            b.textContent === 'Print' && b.nextElementSibling?.classList.contains('code-report'),
        )!
        .click(),
    );
    const printed = (await page.evaluate(
      () => (window as unknown as { printed: unknown[] }).printed,
    )) as { shown: string[]; images: number; text: string }[];
    expect(printed).toHaveLength(1);
    expect(printed[0]!.shown).toEqual(['code-print-copy']);
    expect(printed[0]!.images).toBeGreaterThan(0);
    expect(printed[0]!.text).toContain('return vi;');
    // After printing, the page is the page again.
    await page.emulateMedia({ media: 'screen' });
    await expect.poll(() => page.locator('.code-print-copy').count()).toBe(0);
    expect(opened.problems()).toEqual([]);
  }, 120_000);
});
