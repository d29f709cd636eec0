/**
 * The Pool page printed (issue 14, item 5 left it unlooked-at): under print media the controls,
 * panels and buttons are hidden, the page is light (the dark canvases are inverted with their hues
 * kept, so little ink), a heading names the scene and carries the address that reopens it, the
 * inset sits beside the numbers, and the worksheet construction fits one A4 sheet (page.pdf).
 * Before this, the print showed the scene on its dark cloth and background, over half the page
 * dark; and on a 1024×768 screen the construction ran onto a second sheet.
 */
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Browser, type OpenedPage, type Page, launchBrowser, openPage } from './harness';
import { poolUrl } from './pool-helpers';

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

async function openPrinted(search: string, width: number, height: number): Promise<OpenedPage> {
  const o = await openPage(browser, poolUrl(search), { viewport: { width, height } });
  await o.page.waitForFunction(() => window.ricochet !== undefined);
  return o;
}

/** Pages in a PDF from Chromium: one `/Type /Page` object each (`/Pages` is the tree). */
function pdfPages(pdf: Buffer): number {
  return (pdf.toString('latin1').match(/\/Type\s*\/Page(?![a-zA-Z])/g) ?? []).length;
}

/** The share of a screenshot's pixels darker than a mid grey, measured in the page from the PNG. */
async function darkShare(page: Page): Promise<number> {
  const png = await page.screenshot({ fullPage: true });
  return page.evaluate(async (b64) => {
    const img = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
    const c = new OffscreenCanvas(img.width, img.height);
    const ctx = c.getContext('2d')!;
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, img.width, img.height).data;
    let dark = 0;
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.2126 * d[i]! + 0.7152 * d[i + 1]! + 0.0722 * d[i + 2]!;
      if (y < 100) dark++;
    }
    return dark / (d.length / 4);
  }, png.toString('base64'));
}

describe('printing the pool page', () => {
  it('hides every control, keeps the scene, its status, inset and numbers, on white', async () => {
    const o = await openPrinted('?guide=q5-4', 1280, 720);
    try {
      const { page } = o;
      await expect.poll(() => page.locator('.guide[data-step="q5-4"]').count()).toBe(1);
      // On screen: dark, buttons everywhere, no print heading.
      expect(await darkShare(page)).toBeGreaterThan(0.5);
      expect(await page.locator('.pool-print-title').isVisible()).toBe(false);

      await page.emulateMedia({ media: 'print' });
      for (const sel of [
        '.page-header',
        '#guide-host',
        '#typed-host',
        '.pool-gui',
        '.pool-log',
        '.pool-model',
        '.pool-help',
        '.student-code-box',
      ])
        expect(await page.locator(sel).first().isVisible(), sel).toBe(false);
      expect(await page.locator('button:visible, select:visible, input:visible').count()).toBe(0);
      for (const sel of ['#canvas', '#inset', '#status', '#numbers'])
        expect(await page.locator(sel).isVisible(), sel).toBe(true);

      // The heading: what is printed, and the address that reopens it.
      // (written when print media starts to apply: the guide had not loaded at the start)
      await expect
        .poll(() => page.locator('#print-title').textContent())
        .toBe('Ricochet · Pool: the worksheet wall, guide step q5-4');
      const link = new URL((await page.locator('#print-link').textContent())!);
      expect(link.searchParams.get('guide')).toBe('q5-4');
      expect(link.searchParams.get('scene')).toBe('worksheet');

      // Little ink: under 6 % of the printed pixels are dark (on screen it is over half).
      expect(await darkShare(page)).toBeLessThan(0.06);
      // n's row keeps the arrow's colour, dark enough for paper (not the screen's pale cyan).
      const n = await page
        .locator('#numbers dt.c-normal')
        .first()
        .evaluate((e) => getComputedStyle(e).color);
      const [r, g, b] = n.match(/\d+/g)!.map(Number) as [number, number, number];
      expect(0.2126 * r + 0.7152 * g + 0.0722 * b).toBeLessThan(120);
      expect(b).toBeGreaterThan(r + 40); // still a blue, the colour of n

      // The inset beside the numbers, both under the scene.
      const box = (sel: string) =>
        page.locator(sel).evaluate((e) => e.getBoundingClientRect().toJSON() as DOMRect);
      const [stage, inset, numbers] = await Promise.all([
        box('#stage'),
        box('#inset-stage'),
        box('.pool-numbers'),
      ]);
      expect(inset.y).toBeGreaterThan(stage.y + stage.height);
      expect(Math.abs(inset.y - numbers.y)).toBeLessThan(2);
      expect(inset.x + inset.width).toBeLessThanOrEqual(numbers.x);

      expect(pdfPages(await page.pdf({ format: 'A4' }))).toBe(1);
      expect(o.problems()).toEqual([]);
    } finally {
      await o.close();
    }
  });

  it('from a 1024×768 screen (inset under the scene there) it still prints on one sheet', async () => {
    const o = await openPrinted('?guide=q5-4', 1024, 768);
    try {
      const { page } = o;
      await expect.poll(() => page.locator('.guide[data-step="q5-4"]').count()).toBe(1);
      const parent = () => page.locator('#inset-stage').evaluate((e) => e.parentElement!.id);
      expect(await parent()).toBe('pool-main');
      await page.emulateMedia({ media: 'print' });
      await expect.poll(parent).toBe('pool-side');
      expect(pdfPages(await page.pdf({ format: 'A4' }))).toBe(1);
      // Back on screen, back under the scene.
      await page.emulateMedia({ media: 'screen' });
      await expect.poll(parent).toBe('pool-main');
    } finally {
      await o.close();
    }
  });

  it('the full table prints on one sheet, light, with its heading', async () => {
    const o = await openPrinted('?scene=pool&paused=1', 1280, 720);
    try {
      const { page } = o;
      await page.emulateMedia({ media: 'print' });
      await expect
        .poll(() => page.locator('#print-title').textContent())
        .toBe('Ricochet · Pool: the full table');
      expect(await page.locator('button:visible').count()).toBe(0);
      expect(await darkShare(page)).toBeLessThan(0.06);
      expect(pdfPages(await page.pdf({ format: 'A4' }))).toBe(1);
    } finally {
      await o.close();
    }
  });
});
