/**
 * Every page passes axe-core (every rule it runs by default, WCAG 2.x A and AA and its best
 * practices) with no violation at 1280×720 and at a 390×844 phone, also in the states a class
 * reaches: the guide open, the code editor open after Run, Pong's side by side, the lab after a
 * run. axe is injected from node_modules (the page's own Content-Security-Policy is bypassed for
 * that one script only in these tests).
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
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

const AXE_SOURCE = readFileSync(
  createRequire(import.meta.url).resolve('axe-core/axe.min.js'),
  'utf8',
);

type Violation = { id: string; impact: string | null; nodes: { target: string[] }[] };

/** axe's violations on the page as it is now, one readable line each. */
async function axeViolations(page: Page): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window)))
    await page.addScriptTag({ content: AXE_SOURCE });
  const found = await page.evaluate(async () => {
    const axe = (
      window as unknown as { axe: { run(ctx: Document): Promise<{ violations: Violation[] }> } }
    ).axe;
    return (await axe.run(document)).violations;
  });
  return found.map(
    (v) =>
      `${v.impact ?? ''} ${v.id}: ${v.nodes
        .slice(0, 4)
        .map((n) => n.target.join(' '))
        .join(' ; ')}`,
  );
}

const SIZES = [
  { width: 1280, height: 720 },
  { width: 390, height: 844 },
] as const;

type Setup = (page: Page) => Promise<void>;

const guideOpen: Setup = async (page) => {
  await waitForHook(page);
  await page.waitForFunction(
    () =>
      (
        window as unknown as { ricochet?: { guide?: { step(): string | null } } }
      ).ricochet?.guide?.step() != null,
  );
};

/** "Your code": open the editor, Run, wait for the results. */
const editorAfterRun: Setup = async (page) => {
  await waitForHook(page);
  await page.getByRole('button', { name: 'Open the code editor' }).click();
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.locator('.code-results > *').first().waitFor({ timeout: 30_000 });
};

const sideBySide: Setup = async (page) => {
  await waitForHook(page);
  await page.click('#btn-compare');
  await page.locator('#compare').waitFor({ state: 'visible' });
  await page.waitForFunction(() => document.body.classList.contains('comparing'));
};

const labAfterRun: Setup = async (page) => {
  await page.click('#run');
  await page.waitForFunction(
    () => !['running', 'idle', undefined].includes(document.body.dataset.labState),
    null,
    { timeout: 150_000 },
  );
  await page.waitForFunction(
    () =>
      (window as unknown as { ricochetLab?: { chart: { pointCount: number } } }).ricochetLab!.chart
        .pointCount > 0,
  );
};

let browser: Browser;
beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

/** Two animation frames: resize observers and media-query listeners have run, layout is done. */
const settle = (page: Page): Promise<void> =>
  page.evaluate(
    () => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))),
  );

/** axe at every size in SIZES: the window narrowed live from the first, then put back. */
async function expectAxeClean(page: Page): Promise<void> {
  try {
    for (const size of SIZES) {
      if (size !== SIZES[0]) {
        await page.setViewportSize(size);
        await settle(page);
      }
      expect(await axeViolations(page), `at ${size.width}×${size.height}`).toEqual([]);
    }
  } finally {
    await page.setViewportSize(SIZES[0]);
    await settle(page);
  }
}

const SIZE_NAMES = SIZES.map((s) => `${s.width}×${s.height}`).join(' and ');

/** Every control a mouse can reach on the page as it is now, that Tab does not reach. */
async function unreachedByTab(page: Page): Promise<string[]> {
  await page.evaluate(() => {
    (document.activeElement as HTMLElement | null)?.blur();
    window.scrollTo(0, 0);
  });
  const seen = new Set<string>();
  await page.evaluate(() => {
    let n = 0;
    for (const e of document.querySelectorAll<HTMLElement>('*')) e.dataset.a11yId = String(n++);
  });
  let first: string | null = null;
  for (let i = 0; i < 400; i++) {
    await page.keyboard.press('Tab');
    const id = await page.evaluate(
      () => (document.activeElement as HTMLElement | null)?.dataset.a11yId ?? null,
    );
    if (id === null) continue;
    if (id === first) break;
    first ??= id;
    seen.add(id);
  }
  const unreached = await page.evaluate(
    (reached) => {
      const controls = document.querySelectorAll<HTMLElement>(
        'a[href], button, select, input, textarea, summary, [tabindex]:not([tabindex="-1"])',
      );
      return Array.from(controls)
        .filter(
          (c) =>
            !(c as HTMLButtonElement).disabled &&
            c.checkVisibility({ visibilityProperty: true, opacityProperty: true }) &&
            c.getBoundingClientRect().width > 0 &&
            !reached.includes(c.dataset.a11yId ?? ''),
        )
        .map(
          (c) =>
            `${c.tagName.toLowerCase()}${c.id ? `#${c.id}` : ''} "${(c.textContent ?? c.getAttribute('aria-label') ?? '').trim().slice(0, 40)}"`,
        );
    },
    [...seen],
  );
  // Leave the page as a fresh one is: nothing focused, scrolled to the top.
  await page.evaluate(() => {
    (document.activeElement as HTMLElement | null)?.blur();
    window.scrollTo(0, 0);
  });
  return unreached;
}

/** The canvas's live text alternative, as `politeness: text`, or 'none'. */
const liveText = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const c = document.getElementById('canvas')!;
    const ids = (c.getAttribute('aria-describedby') ?? '').split(/\s+/);
    const live = ids.map((id) => document.getElementById(id)).find((e) => e?.ariaLive);
    return live ? `${live.ariaLive}: ${live.textContent ?? ''}` : 'none';
  });

// The pages at rest: each is loaded once, at 1280×720, and every read-only check runs on it.
// Tabbing moves only the focus (put back after); axe narrows the window to the phone and puts it
// back. A page load is most of a check's cost, so this loads each page once, not up to three times.
const AT_REST: ReadonlyArray<{ path: string; game: boolean; tab: boolean; words?: RegExp }> = [
  { path: 'index.html', game: false, tab: true },
  { path: 'teacher.html', game: false, tab: true },
  { path: 'findings.html', game: false, tab: true },
  { path: 'lab.html', game: false, tab: true },
  {
    path: 'pong.html',
    game: true,
    tab: false,
    words: /^Menu\. Behind it the computer plays itself\./,
  },
  { path: 'pong.html?debug=1', game: true, tab: true },
  {
    path: 'pool.html',
    game: true,
    tab: true,
    words: /^Ball at \(.+\), radius .+ Wall from a \(bottom\)/,
  },
  { path: 'pool.html?scene=pool', game: true, tab: true, words: /^16 balls on the table/ },
];

for (const { path, game, tab, words } of AT_REST) {
  describe(`${path} at rest`, () => {
    let opened: OpenedPage;
    beforeAll(async () => {
      opened = await openPage(browser, pageUrl(inject('baseUrl'), path), {
        viewport: SIZES[0],
        bypassCSP: true,
      });
      if (game) await waitForHook(opened.page);
    });
    afterAll(async () => {
      await opened?.close();
    });

    it(`axe-core finds nothing at ${SIZE_NAMES}`, async () => {
      await expectAxeClean(opened.page);
      expect(opened.problems()).toEqual([]);
    });

    if (tab)
      it('the keyboard alone reaches every control', async () => {
        expect(await unreachedByTab(opened.page)).toEqual([]);
        expect(opened.problems()).toEqual([]);
      }, 120_000);

    if (words)
      it('the canvas scene has a live text alternative', async () => {
        const { page } = opened;
        await expect.poll(() => liveText(page)).toMatch(/^polite: /);
        await expect
          .poll(async () => (await liveText(page)).replace(/^polite: /, ''))
          .toMatch(words);
        expect(opened.problems()).toEqual([]);
      });
  });
}

// The states a class reaches: set up once at 1280×720 and checked there, then at the phone's
// size (the pages lay out by CSS media queries and resize observers, which follow a live resize).
const STATES: ReadonlyArray<readonly [string, Setup]> = [
  ['lab.html?scene=paper-wall&grid=scene&jobs=2', labAfterRun],
  ['pong.html?guide=q3a', guideOpen],
  ['pong.html', sideBySide],
  ['pong.html', editorAfterRun],
  ['pool.html?guide=q5-4', guideOpen],
  ['pool.html?guide=predict', guideOpen],
  ['pool.html', editorAfterRun],
];

describe('axe-core finds nothing in the states a class reaches', () => {
  for (const [path, setup] of STATES) {
    it(`${path} (${setup.name}) at ${SIZE_NAMES}`, async () => {
      const opened = await openPage(browser, pageUrl(inject('baseUrl'), path), {
        viewport: SIZES[0],
        bypassCSP: true,
      });
      try {
        await setup(opened.page);
        await expectAxeClean(opened.page);
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    }, 180_000);
  }
});

describe('"Open the code editor" from the keyboard', () => {
  for (const path of ['pong.html', 'pool.html']) {
    it(`${path}: leaves the focus in the panel`, async () => {
      const opened = await openPage(browser, pageUrl(inject('baseUrl'), path));
      const { page } = opened;
      try {
        await waitForHook(page);
        await page.getByRole('button', { name: 'Open the code editor' }).focus();
        await page.keyboard.press('Enter');
        await page.locator('[role="tab"]').first().waitFor();
        await expect
          .poll(() =>
            page.evaluate(() => {
              const a = document.activeElement;
              return a && a !== document.body && a.closest('.student-code-box') !== null
                ? a.getAttribute('role')
                : `focus on ${a?.tagName}`;
            }),
          )
          .toBe('tab');
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    });
  }
});
