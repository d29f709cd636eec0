/**
 * Browser-test harness: Chromium (or Chrome) driven by playwright-core.
 *
 * Which browser: `CHROMIUM_PATH` if set (it must exist), else the first of the usual install
 * locations that exists (`chromiumCandidates()`: Debian/Ubuntu's /usr/bin/chromium first, then
 * Chrome and Chromium on Linux, macOS and Windows). If none is found the run stops with a message
 * naming every path it tried.
 *
 * One Chromium for the whole run: the `browser` Vitest project's global setup (globalSetup.ts)
 * builds and serves the site once and starts two Chromium servers (`chromium.launchServer`), one
 * with the default flags and one with `AUDIO_ARGS`. `launchBrowser()` connects to the matching one
 * (Playwright's own protocol over a WebSocket, so every feature the tests use works as on a
 * launched browser: fake clocks, routes, offline, service workers, CDP sessions); its `close()`
 * closes this file's contexts and disconnects, leaving the browser to the next file. Outside that
 * project (no server to connect to), or if the shared browser has gone, it launches one of its own.
 *
 * Usage in a test file under tests/e2e/:
 *
 *   import { afterAll, beforeAll, expect, inject, it } from 'vitest';
 *   import { launchBrowser, openPage, pageUrl, type Browser } from './harness';
 *
 *   let browser: Browser;
 *   beforeAll(async () => { browser = await launchBrowser(); });
 *   afterAll(async () => { await browser?.close(); });
 *
 *   it('pong loads', async () => {
 *     const opened = await openPage(browser, pageUrl(inject('baseUrl'), 'pong.html'));
 *     await opened.page.waitForFunction(() => window.ricochet !== undefined);
 *     const state = await opened.page.evaluate(() => window.ricochet!.state());
 *     expect(opened.problems()).toEqual([]);   // no console error, page error, failed request
 *     await opened.close();
 *   });
 *
 * - `launchBrowser({ audio: true })` adds `--autoplay-policy=no-user-gesture-required --mute-audio`.
 * - `openPage` makes a FRESH browser context per page (fresh localStorage), records console
 *   errors, uncaught page errors, failed requests (network failures and HTTP status >= 400) and
 *   any request to another origin (these are blocked, the site must not need the network).
 *   Options: `viewport`, `deviceScaleFactor`, `initScript` (runs before any page script),
 *   `reducedMotion`, `waitUntil`, `bypassCSP`, `fakeClock`, `serviceWorkers` (blocked unless 'allow').
 * - `problems()` returns human-readable lines; `expect(opened.problems()).toEqual([])` prints them.
 *   A request the page's own navigation cut off (net::ERR_ABORTED after a goto or reload) is
 *   not one.
 * - `downloadedBytes(download)` reads a download's file (a connected browser has no local path).
 */
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import {
  chromium,
  type Browser,
  type BrowserContext,
  type BrowserServer,
  type Download,
  type Page,
  type Request,
} from 'playwright-core';
import { inject } from 'vitest';

export type { Browser, BrowserContext, Page };

declare module 'vitest' {
  export interface ProvidedContext {
    /** WebSocket endpoints of the run's shared Chromium servers (globalSetup.ts). */
    chromiumEndpoints: { plain: string; audio: string };
  }
}

/** Where Chrome or Chromium usually lives on this platform, most likely first. */
export function chromiumCandidates(
  platform: NodeJS.Platform = process.platform,
  env: NodeJS.ProcessEnv = process.env,
): string[] {
  if (platform === 'darwin') {
    const apps = ['/Applications', join(env.HOME ?? '~', 'Applications')];
    return apps.flatMap((dir) => [
      `${dir}/Chromium.app/Contents/MacOS/Chromium`,
      `${dir}/Google Chrome.app/Contents/MacOS/Google Chrome`,
      `${dir}/Google Chrome for Testing.app/Contents/MacOS/Google Chrome for Testing`,
    ]);
  }
  if (platform === 'win32') {
    const roots = [env.PROGRAMFILES, env['PROGRAMFILES(X86)'], env.LOCALAPPDATA].filter(
      (r): r is string => typeof r === 'string' && r.length > 0,
    );
    return roots.flatMap((r) => [
      `${r}\\Google\\Chrome\\Application\\chrome.exe`,
      `${r}\\Chromium\\Application\\chrome.exe`,
    ]);
  }
  return [
    '/usr/bin/chromium',
    '/usr/bin/chromium-browser',
    '/snap/bin/chromium',
    '/usr/bin/google-chrome',
    '/usr/bin/google-chrome-stable',
    '/opt/google/chrome/chrome',
  ];
}

/**
 * The browser the tests drive: `CHROMIUM_PATH`, or the first usual location that exists.
 * Throws an Error naming what it tried and how to fix it.
 */
export function findChromium(
  env: NodeJS.ProcessEnv = process.env,
  platform: NodeJS.Platform = process.platform,
  exists: (path: string) => boolean = existsSync,
): string {
  const chosen = env.CHROMIUM_PATH?.trim();
  if (chosen) {
    if (exists(chosen)) return chosen;
    throw new Error(
      `CHROMIUM_PATH is set to ${chosen}, but there is no file there. Point it at a Chrome or ` +
        'Chromium executable, or unset it to search the usual places.',
    );
  }
  const tried = chromiumCandidates(platform, env);
  const found = tried.find((path) => exists(path));
  if (found) return found;
  throw new Error(
    `No Chrome or Chromium found for the browser tests. Tried:\n  ${tried.join('\n  ')}\n` +
      'Install one (Debian/Ubuntu: apt-get install chromium) or set CHROMIUM_PATH to its executable.',
  );
}

/** The flags docs/architecture.md ("Browser tests") asks for: headless, no sandbox (root), no background network. */
export const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export const AUDIO_ARGS = ['--autoplay-policy=no-user-gesture-required', '--mute-audio'];

/**
 * Playwright's own `--disable-features` list (playwright-core 1.66, its chromiumSwitches.ts), as
 * it passes it to Chromium. Chromium reads only the last `--disable-features` on its command
 * line and Playwright puts its own before ours, so ours repeats it (harness.test.ts fails when a
 * Playwright upgrade changes the list).
 */
export const PLAYWRIGHT_DISABLED_FEATURES = [
  'AvoidUnnecessaryBeforeUnloadCheckSync',
  'DestroyProfileOnBrowserClose',
  'HttpsUpgrades',
  'HttpsFirstBalancedModeAutoEnable',
  'LensOverlay',
  'MediaRouter',
  'PaintHolding',
  'SuppressFullscreenFromUnfocusedView',
  'ThirdPartyStoragePartitioning',
  'AvoidCorsURLLoaderRestartOnRedirect',
  'TcpPortRandomizationWin',
  'OptimizationHints',
  'NetworkTimeServiceQuerying',
  'AimEnabled',
  'PreconnectToSearch',
  'msForceBrowserSignIn',
  'msEdgeUpdateLaunchServicesPreferredVersion',
] as const;

/**
 * Work new headless Chromium does for every test page that no test page uses: the omnibox's
 * popups, preloaded in a WebUI renderer of their own for each window (each test's context opens
 * one), and a spare renderer kept ready for the next navigation in a context that the test then
 * closes. Off, opening pool.html in a fresh context costs about 1.0–1.2 s of CPU instead of
 * 1.6–2.0 s (five opens, four rounds each, side by side, load 20–30). The pages are the same.
 */
export const UNUSED_BROWSER_FEATURES = [
  'WebUIOmniboxPopup',
  'WebUIOmniboxAimPopup',
  'SpareRendererForSitePerProcess',
] as const;

/** The tests' browsers' feature switch: Playwright's list and ours, in the one switch read. */
export const TEST_FEATURE_ARGS = [
  `--disable-features=${[...PLAYWRIGHT_DISABLED_FEATURES, ...UNUSED_BROWSER_FEATURES].join(',')}`,
];

export type BrowserOptions = Readonly<{ audio?: boolean }>;

const argsFor = (options: BrowserOptions): string[] => [
  ...CHROMIUM_ARGS,
  ...TEST_FEATURE_ARGS,
  ...(options.audio ? AUDIO_ARGS : []),
];

/**
 * Starts a Chromium server with a fresh profile for other processes to `connect` to (the global
 * setup runs one per flag set for the whole browser run). Close it when the run ends.
 */
export function launchBrowserServer(options: BrowserOptions = {}): Promise<BrowserServer> {
  return chromium.launchServer({
    executablePath: findChromium(),
    headless: true,
    args: argsFor(options),
  });
}

/** The shared server's endpoint for these options, when the global setup started one. */
function sharedEndpoint(options: BrowserOptions): string | undefined {
  let endpoints: { plain: string; audio: string } | undefined;
  try {
    endpoints = inject('chromiumEndpoints');
  } catch {
    return undefined; // not inside a Vitest worker
  }
  return options.audio ? endpoints?.audio : endpoints?.plain;
}

/**
 * The run's shared Chromium (`{ audio: true }`: the one started with `AUDIO_ARGS`), or, with no
 * shared one to connect to, a Chromium of its own with a fresh profile. Close it in afterAll: a
 * shared browser only loses this file's contexts and the connection.
 */
export async function launchBrowser(options: BrowserOptions = {}): Promise<Browser> {
  const endpoint = sharedEndpoint(options);
  if (endpoint) {
    try {
      return await chromium.connect(endpoint, { timeout: 30_000 });
    } catch (err) {
      console.warn(`the shared Chromium did not answer (${String(err)}); launching one here`);
    }
  }
  return chromium.launch({
    executablePath: findChromium(),
    headless: true,
    args: argsFor(options),
  });
}

/** `page` resolved against a base URL ending in '/', e.g. pageUrl(inject('baseUrl'), 'pool.html'). */
export function pageUrl(base: string, page: string): string {
  return new URL(page, base).href;
}

export type OpenOptions = Readonly<{
  viewport?: { width: number; height: number };
  deviceScaleFactor?: number;
  /** A function or script source run in the page before any of its scripts. */
  initScript?: string | (() => void);
  reducedMotion?: 'reduce' | 'no-preference';
  waitUntil?: 'load' | 'domcontentloaded' | 'networkidle';
  /** Ignore the pages' Content-Security-Policy (only for tests that inject code). */
  bypassCSP?: boolean;
  /**
   * Install Playwright's fake clock before the page loads (Date, performance.now, timers and
   * requestAnimationFrame); drive it with `page.clock.pauseAt / runFor`.
   */
  fakeClock?: boolean;
  /**
   * Service workers are blocked by default, so the offline cache (src/app/offline.ts) does not
   * download the whole site in every test's fresh context; tests/e2e/offline.test.ts allows them.
   */
  serviceWorkers?: 'allow' | 'block';
}>;

export type OpenedPage = {
  page: Page;
  context: BrowserContext;
  consoleErrors: string[];
  pageErrors: string[];
  failedRequests: string[];
  /** Requests to any origin other than the page's own (blocked). */
  otherOrigins: string[];
  /** Every problem above, one readable line each; [] when the page is clean. */
  problems(): string[];
  close(): Promise<void>;
};

/**
 * The tab's icon: Chromium fetches it itself, not the page, and drops the fetch whenever the tab
 * moves on; under load its request event can reach us after the next document has committed,
 * so the navigation count cannot tell. A cancelled icon is the browser's business; a missing
 * one still answers 404, which is a problem.
 */
const isTabIcon = (url: string): boolean => /\/favicon\.(svg|ico|png)$/.test(new URL(url).pathname);

/** Opens `url` in a fresh context, recording errors and failed or foreign requests. */
export async function openPage(
  browser: Browser,
  url: string,
  options: OpenOptions = {},
): Promise<OpenedPage> {
  const context = await browser.newContext({
    viewport: options.viewport ?? { width: 1280, height: 720 },
    deviceScaleFactor: options.deviceScaleFactor ?? 1,
    reducedMotion: options.reducedMotion ?? 'no-preference',
    bypassCSP: options.bypassCSP ?? false,
    serviceWorkers: options.serviceWorkers ?? 'block',
  });
  if (options.initScript) await context.addInitScript(options.initScript);
  if (options.fakeClock) await context.clock.install();

  const origin = new URL(url).origin;
  const consoleErrors: string[] = [];
  const pageErrors: string[] = [];
  const failedRequests: string[] = [];
  const otherOrigins: string[] = [];

  await context.route(
    (u) => u.protocol.startsWith('http') && u.origin !== origin,
    async (route) => {
      otherOrigins.push(route.request().url());
      await route.abort('blockedbyclient');
    },
  );

  const page = await context.newPage();
  page.on('console', (msg) => {
    if (msg.type() === 'error') {
      const loc = msg.location();
      consoleErrors.push(`${msg.text()}${loc.url ? ` (${loc.url}:${loc.lineNumber})` : ''}`);
    }
  });
  page.on('pageerror', (err) => pageErrors.push(`${err.name}: ${err.message}`));
  // A navigation of the page (goto, reload, a link) cancels what the old document still had on
  // its way, the favicon say: Chromium fails those with net::ERR_ABORTED. That is the browser
  // leaving the page, not a request the site got wrong. So a request that was in flight when a
  // top-level navigation started, or that started while one was under way (before the new
  // document committed), is not a problem if it ends that way. Any other abort still is.
  // Each request's count of top-level navigations started before it (−1 for one that started
  // while a navigation was under way): a later navigation cut it off if the count moved.
  let navigations = 0;
  let navigating = false;
  const startedAt = new WeakMap<Request, number>();
  page.on('request', (req) => {
    if (req.isNavigationRequest() && req.frame() === page.mainFrame()) {
      navigations++;
      navigating = true;
      startedAt.set(req, navigations); // cut off only by a navigation after it
    } else {
      startedAt.set(req, navigating ? -1 : navigations);
    }
  });
  page.on('framenavigated', (frame) => {
    if (frame === page.mainFrame()) navigating = false;
  });
  page.on('requestfailed', (req) => {
    const u = req.url();
    if (new URL(u).origin !== origin) return; // already listed in otherOrigins
    const error = req.failure()?.errorText ?? 'failed';
    const cut = (startedAt.get(req) ?? navigations) < navigations;
    if (error === 'net::ERR_ABORTED' && (cut || isTabIcon(u))) return;
    failedRequests.push(`${req.method()} ${u}: ${error}`);
  });
  page.on('response', (res) => {
    if (res.status() >= 400)
      failedRequests.push(`${res.request().method()} ${res.url()}: HTTP ${res.status()}`);
  });

  await page.goto(url, { waitUntil: options.waitUntil ?? 'load' });

  return {
    page,
    context,
    consoleErrors,
    pageErrors,
    failedRequests,
    otherOrigins,
    problems: () => [
      ...consoleErrors.map((e) => `console error: ${e}`),
      ...pageErrors.map((e) => `page error: ${e}`),
      ...failedRequests.map((e) => `failed request: ${e}`),
      ...otherOrigins.map((e) => `request to another origin: ${e}`),
    ],
    close: () => context.close(),
  };
}

/** Waits until the page has installed `window.ricochet` (game pages do this on start-up). */
export async function waitForHook(page: Page, timeout = 15_000): Promise<void> {
  await page.waitForFunction(() => window.ricochet !== undefined, undefined, { timeout });
}

/**
 * Waits until the page's game loop has run `n` more frames (`window.ricochet.frames`, counted
 * paused or not), or has gone to sleep (`window.ricochet.sleeping`: a settled scene, paused or at
 * rest, requests no frames until an input wakes it), and returns the frame count then. Either way
 * the loop has run and looked: a test that checks nothing moved or nothing was fetched waits on
 * this, so it knows the page was alive all the while (a sleep passes on a dead page).
 */
export async function waitForLoopFrames(page: Page, n: number, timeout = 15_000): Promise<number> {
  const start = await page.evaluate(() => window.ricochet?.frames);
  if (typeof start !== 'number') {
    throw new Error('window.ricochet.frames is missing: build the hook with hookForLoop(loop, …)');
  }
  await page.waitForFunction(
    (target) => {
      const hook = window.ricochet;
      return (hook?.frames ?? 0) >= target || (hook?.sleeping === true && (hook.frames ?? 0) > 0);
    },
    start + n,
    { timeout },
  );
  return page.evaluate(() => window.ricochet?.frames ?? 0);
}

/** Waits for `n` animation frames in the page (lets the loop run). */
export async function frames(page: Page, n = 2): Promise<void> {
  await page.evaluate(
    (count) =>
      new Promise<void>((done) => {
        let left = count;
        const tick = (): void => {
          if (--left <= 0) done();
          else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }),
    n,
  );
}

/** Pixels of `id`'s canvas within 12 of `rgb` on each channel. */
export function colourPixels(
  page: Page,
  id: string,
  rgb: [number, number, number],
): Promise<number> {
  return page.evaluate(
    ({ id, rgb }) => {
      const c = document.getElementById(id) as HTMLCanvasElement;
      const data = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      let n = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (
          Math.abs(data[i]! - rgb[0]) < 12 &&
          Math.abs(data[i + 1]! - rgb[1]) < 12 &&
          Math.abs(data[i + 2]! - rgb[2]) < 12
        )
          n++;
      }
      return n;
    },
    { id, rgb },
  );
}

/** The bytes of a finished download (read through Playwright: a connected browser's files are not local). */
export async function downloadedBytes(download: Download): Promise<Buffer> {
  const chunks: Buffer[] = [];
  for await (const chunk of await download.createReadStream()) chunks.push(chunk as Buffer);
  return Buffer.concat(chunks);
}
