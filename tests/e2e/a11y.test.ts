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
import { type Browser, type Page, launchBrowser, openPage, pageUrl, waitForHook } from './harness';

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

const hook: Setup = (page) => waitForHook(page);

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

const loaded: Setup = async (page) => {
  await page.waitForLoadState('load');
};

const CASES: ReadonlyArray<readonly [string, Setup]> = [
  ['index.html', loaded],
  ['teacher.html', loaded],
  ['findings.html', loaded],
  ['lab.html', loaded],
  ['lab.html?scene=paper-wall&grid=scene&jobs=2', labAfterRun],
  ['pong.html', hook],
  ['pong.html?guide=q3a', guideOpen],
  ['pong.html?debug=1', hook],
  ['pong.html', sideBySide],
  ['pong.html', editorAfterRun],
  ['pool.html', hook],
  ['pool.html?scene=pool', hook],
  ['pool.html?guide=q5-4', guideOpen],
  ['pool.html?guide=predict', guideOpen],
  ['pool.html', editorAfterRun],
];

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

// Each state is set up once, at 1280×720, and checked there; the window is then narrowed to the
// phone's 390×844 (the pages lay out by CSS media queries and resize observers, which follow a
// live resize) and checked again. Setting a state up is most of a case's cost (the editor's
// chunk and a Run, a lab run), so this halves the page loads.
describe('axe-core finds nothing', () => {
  for (const [path, setup] of CASES) {
    const sizes = SIZES.map((s) => `${s.width}×${s.height}`).join(' and ');
    it(`${path}${setup === loaded || setup === hook ? '' : ` (${setup.name})`} at ${sizes}`, async () => {
      const opened = await openPage(browser, pageUrl(inject('baseUrl'), path), {
        viewport: SIZES[0],
        bypassCSP: true,
      });
      try {
        await setup(opened.page);
        for (const size of SIZES) {
          if (size !== SIZES[0]) {
            await opened.page.setViewportSize(size);
            await settle(opened.page);
          }
          const label = `at ${size.width}×${size.height}`;
          expect(await axeViolations(opened.page), label).toEqual([]);
        }
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    }, 180_000);
  }
});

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
  return page.evaluate(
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
}

describe('the keyboard alone reaches every control', () => {
  for (const path of [
    'index.html',
    'pong.html?debug=1',
    'pool.html',
    'pool.html?scene=pool',
    'lab.html',
    'teacher.html',
    'findings.html',
  ]) {
    it(
      path,
      async () => {
        const opened = await openPage(browser, pageUrl(inject('baseUrl'), path));
        try {
          if (!/^(index|lab|teacher|findings)/.test(path)) await waitForHook(opened.page);
          expect(await unreachedByTab(opened.page)).toEqual([]);
          expect(opened.problems()).toEqual([]);
        } finally {
          await opened.close();
        }
      },
      120_000,
    );
  }

  for (const path of ['pong.html', 'pool.html']) {
    it(`${path}: "Open the code editor" from the keyboard leaves the focus in the panel`, async () => {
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

describe('the canvas scenes have a live text alternative', () => {
  for (const [path, words] of [
    ['pong.html', /^Menu\. Behind it the computer plays itself\./],
    ['pool.html', /^Ball at \(.+\), radius .+ Wall from a \(bottom\)/],
    ['pool.html?scene=pool', /^16 balls on the table/],
  ] as const) {
    it(path, async () => {
      const opened = await openPage(browser, pageUrl(inject('baseUrl'), path));
      const { page } = opened;
      try {
        await waitForHook(page);
        const text = () =>
          page.evaluate(() => {
            const c = document.getElementById('canvas')!;
            const ids = (c.getAttribute('aria-describedby') ?? '').split(/\s+/);
            const live = ids.map((id) => document.getElementById(id)).find((e) => e?.ariaLive);
            return live ? `${live.ariaLive}: ${live.textContent ?? ''}` : 'none';
          });
        await expect.poll(text).toMatch(/^polite: /);
        await expect.poll(async () => (await text()).replace(/^polite: /, '')).toMatch(words);
        expect(opened.problems()).toEqual([]);
      } finally {
        await opened.close();
      }
    });
  }
});
