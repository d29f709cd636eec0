/**
 * The sound layer in real Chromium: the generated MP3s are served, load and decode through
 * howler in `HowlerSoundBank`, from the server root and from a deep sub-path (so no WAV fallback
 * is needed); the music loop skips exactly the MP3's lead-in; the bank waits for the browser's
 * audio unlock; a missing file, a file that is only a header, a request that never answers or a
 * browser without audio gives 'off' with a reason and never an error.
 *
 * src/audio is bundled on its own (an IIFE exposing `RicochetAudio`) and added to a page of the
 * built site, so this checks the bank itself, independent of any page's wiring. The page context
 * bypasses the site's CSP only so that the test bundle can be injected.
 */
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { build } from 'vite';
import { renderMusic } from '../../scripts/make-sounds';
import {
  MP3_LEAD_IN_SAMPLES,
  MUSIC_NAME,
  SOUND_NAMES,
  SOUND_SAMPLE_RATE,
} from '../../src/audio/soundBank';
import { launchBrowser, pageUrl, type Browser, type Page } from './harness';

const root = resolve(import.meta.dirname, '..', '..');
const FILES = [...SOUND_NAMES, MUSIC_NAME].map((n) => `${n}.mp3`);

type BankView = { status: string; reason: string | undefined };

declare global {
  interface Window {
    RicochetAudio: typeof import('../../src/audio/index');
    testBank: import('../../src/audio/index').SoundBank;
  }
}

/** Bundles src/audio/index.ts (with howler) into one classic script. */
async function bundleAudio(): Promise<string> {
  const result = await build({
    configFile: false,
    root,
    base: './',
    logLevel: 'warn',
    build: {
      write: false,
      minify: false,
      lib: {
        entry: resolve(root, 'src/audio/index.ts'),
        formats: ['iife'],
        name: 'RicochetAudio',
        fileName: () => 'audio.js',
      },
    },
  });
  const outputs = Array.isArray(result) ? result : [result];
  for (const out of outputs) {
    if ('output' in out) {
      for (const file of out.output) {
        // Init scripts may run wrapped in a function, so publish the IIFE's global explicitly.
        if (file.type === 'chunk') return `${file.code}\n;window.RicochetAudio = RicochetAudio;`;
      }
    }
  }
  throw new Error('vite produced no chunk for src/audio');
}

let bundle: string;
let audioBrowser: Browser;
let lockedBrowser: Browser;

beforeAll(async () => {
  bundle = await bundleAudio();
  audioBrowser = await launchBrowser({ audio: true });
  lockedBrowser = await launchBrowser(); // Chromium's normal autoplay policy: audio needs a gesture
});
afterAll(async () => {
  await audioBrowser?.close();
  await lockedBrowser?.close();
});

type Opened = {
  page: Page;
  errors: string[];
  soundResponses: Map<string, number>;
  close(): Promise<void>;
};

/**
 * Opens a page of the built site with the audio bundle loaded (as an init script, before any
 * page script), recording errors and WAV responses. `extraInit` runs before the bundle.
 */
async function openWithAudio(
  browser: Browser,
  url: string,
  extraInit?: () => void,
  afterBundle?: () => void,
): Promise<Opened> {
  const context = await browser.newContext({ bypassCSP: true, serviceWorkers: 'block' });
  if (extraInit) await context.addInitScript(extraInit);
  await context.addInitScript({ content: bundle });
  if (afterBundle) await context.addInitScript(afterBundle);
  const page = await context.newPage();
  const errors: string[] = [];
  const soundResponses = new Map<string, number>();
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console error: ${m.text()}`);
  });
  page.on('response', (r) => {
    const name = new URL(r.url()).pathname.split('/').pop() ?? '';
    if (/\.(mp3|wav)$/.test(name)) soundResponses.set(name, r.status());
  });
  await page.goto(url);
  return { page, errors, soundResponses, close: () => context.close() };
}

/**
 * Creates `window.testBank` in the page with every effect listed, the given base URL (undefined =
 * the default) and, if given, a load timeout.
 */
async function createBank(page: Page, baseUrl?: string, loadTimeoutMs?: number): Promise<void> {
  await page.evaluate(
    ([base, timeout]) => {
      window.testBank = window.RicochetAudio.createSoundBank(
        { muted: false, volume: 0.5, music: true },
        {
          sounds: window.RicochetAudio.SOUND_NAMES,
          ...(base === undefined ? {} : { baseUrl: base }),
          ...(timeout === undefined ? {} : { loadTimeoutMs: timeout }),
        },
      );
    },
    [baseUrl, loadTimeoutMs] as const,
  );
}

async function waitForStatus(page: Page, status: string): Promise<BankView> {
  await page.waitForFunction((s) => window.testBank.status === s, status, { timeout: 20_000 });
  return page.evaluate(() => ({ status: window.testBank.status, reason: window.testBank.reason }));
}

const bases = [
  ['the server root', () => inject('baseUrl')],
  ['the deep sub-path', () => inject('subpathUrl')],
] as const;

describe.each(bases)('served from %s', (_name, base) => {
  it("loads and decodes every MP3 through howler and becomes 'ready' with music playing", async () => {
    const opened = await openWithAudio(audioBrowser, pageUrl(base(), 'index.html'));
    try {
      await createBank(opened.page); // the default folder: relative to the page
      expect(await waitForStatus(opened.page, 'ready')).toEqual({
        status: 'ready',
        reason: undefined,
      });
      expect(Object.fromEntries(opened.soundResponses)).toEqual(
        Object.fromEntries(FILES.map((w) => [w, 200])),
      );
      const audio = await opened.page.evaluate((names) => {
        for (const name of names) {
          window.testBank.play(name, { volume: 0.5, rate: 1.2, pan: 0.3 });
        }
        const howler = (
          window as unknown as {
            Howler: {
              ctx: AudioContext;
              usingWebAudio: boolean;
              _howls: { _src: string; playing(): boolean; duration(): number }[];
            };
          }
        ).Howler;
        const durations = Object.fromEntries(
          howler._howls.map((h) => [h._src.split('/').pop(), Math.round(h.duration() * 100) / 100]),
        );
        const music = howler._howls.find((h) => h._src.endsWith('music.mp3'));
        return {
          webAudio: howler.usingWebAudio,
          context: howler.ctx.state,
          durations,
          musicPlaying: music?.playing() ?? false,
          paddlePlaying:
            howler._howls.find((h) => h._src.endsWith('paddle.mp3'))?.playing() ?? false,
        };
      }, SOUND_NAMES);
      expect(audio.webAudio).toBe(true);
      expect(audio.context).toBe('running');
      expect(audio.musicPlaying).toBe(true);
      expect(audio.paddlePlaying).toBe(true);
      // Decoded lengths match the generated files (music: 302400 samples at 22050 Hz = 13.71 s,
      // plus the MP3's lead-in and padding, which the loop sprite skips).
      expect(audio.durations['music.mp3']).toBeCloseTo(13.77, 1);
      for (const file of FILES) expect(audio.durations[file], file).toBeGreaterThan(0.02);
      // Switching music off pauses the loop.
      const musicAfterOff = await opened.page.evaluate(() => {
        window.testBank.setMusic(false);
        const howler = (
          window as unknown as { Howler: { _howls: { _src: string; playing(): boolean }[] } }
        ).Howler;
        return howler._howls.find((h) => h._src.endsWith('music.mp3'))?.playing();
      });
      expect(musicAfterOff).toBe(false);
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('when something goes wrong', () => {
  it("a missing sound folder gives 'off' with a reason naming the file; play does not throw", async () => {
    const opened = await openWithAudio(audioBrowser, pageUrl(inject('baseUrl'), 'index.html'));
    try {
      await createBank(opened.page, 'no-such-folder/');
      const view = await waitForStatus(opened.page, 'off');
      expect(view.reason).toMatch(/^sound off: \w+\.mp3 failed to load \(.+\)$/);
      await opened.page.evaluate(() => window.testBank.play('paddle', { volume: 1 }));
      expect(opened.errors.filter((e) => !/404|Failed to load resource/.test(e))).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("a file that is only a header is 'off' (no audio in it), not 'ready'", async () => {
    const opened = await openWithAudio(audioBrowser, pageUrl(inject('baseUrl'), 'index.html'));
    try {
      // A 44-byte WAV header announcing 0 bytes of data, served as win.mp3.
      const header = Buffer.alloc(44);
      header.write('RIFF', 0, 'ascii');
      header.writeUInt32LE(36, 4);
      header.write('WAVEfmt ', 8, 'ascii');
      header.writeUInt32LE(16, 16);
      header.writeUInt16LE(1, 20); // PCM
      header.writeUInt16LE(1, 22); // mono
      header.writeUInt32LE(22050, 24);
      header.writeUInt32LE(44100, 28);
      header.writeUInt16LE(2, 32);
      header.writeUInt16LE(16, 34);
      header.write('data', 36, 'ascii');
      header.writeUInt32LE(0, 40);
      await opened.page.route('**/audio/win.mp3', (route) =>
        route.fulfill({ status: 200, contentType: 'audio/mpeg', body: header }),
      );
      await createBank(opened.page);
      const view = await waitForStatus(opened.page, 'off');
      expect(view.reason).toMatch(/^sound off: win\.mp3 (holds no audio|failed to load)/);
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it("a request that never answers gives 'off' after the bounded wait", async () => {
    const opened = await openWithAudio(audioBrowser, pageUrl(inject('baseUrl'), 'index.html'));
    try {
      await opened.page.route('**/audio/cushion.mp3', () => {
        // never answered
      });
      // The page's timers are Playwright's from here: the bank's 1.5 s starts only when the test
      // moves the clock, once every other file has loaded, so on a busy machine a slow file
      // that did arrive cannot be the one named.
      await opened.page.clock.install();
      await opened.page.clock.pauseAt((await opened.page.evaluate(() => Date.now())) + 1000);
      await createBank(opened.page, undefined, 1500);
      await opened.page.waitForFunction(() => {
        const howls = (
          window as unknown as { Howler: { _howls: { _src: string; state(): string }[] } }
        ).Howler._howls;
        const others = howls.filter((h) => !h._src.endsWith('cushion.mp3'));
        return others.length > 0 && others.every((h) => h.state() === 'loaded');
      });
      expect(await opened.page.evaluate(() => window.testBank.status)).toBe('loading');
      await opened.page.clock.runFor(1_600);
      const view = await waitForStatus(opened.page, 'off');
      expect(view.reason).toBe('sound off: cushion.mp3 did not arrive within 1.5 s');
      await opened.page.evaluate(() => window.testBank.play('ball'));
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('the music loop starts exactly after the MP3 lead-in (decoded in Chromium)', async () => {
    const opened = await openWithAudio(audioBrowser, pageUrl(inject('baseUrl'), 'index.html'));
    try {
      const reference = Array.from(renderMusic().subarray(0, 16_000));
      const found = await opened.page.evaluate(
        async ({ reference, rate }) => {
          const bytes = await (await fetch('audio/music.mp3')).arrayBuffer();
          const decoded = await new OfflineAudioContext(1, 1, rate).decodeAudioData(bytes);
          const data = decoded.getChannelData(0);
          // The lag at which the decoded audio best matches the generated samples.
          let best = -Infinity;
          let lag = -1;
          for (let k = 0; k < 4000; k++) {
            let sum = 0;
            for (let i = 2000; i < 16_000; i++) sum += (data[i + k] ?? 0) * (reference[i] ?? 0);
            if (sum > best) {
              best = sum;
              lag = k;
            }
          }
          return { lag, rate: decoded.sampleRate, length: data.length };
        },
        { reference, rate: SOUND_SAMPLE_RATE },
      );
      expect(found.rate).toBe(SOUND_SAMPLE_RATE);
      expect(found.lag).toBe(MP3_LEAD_IN_SAMPLES);
    } finally {
      await opened.close();
    }
  });

  it("without a user gesture it is 'locked' with a reason, and a click unlocks it", async () => {
    // Playwright's page.evaluate counts as a user gesture in Chromium, so the bank is created by
    // the page itself at load, and its status history is read only afterwards.
    const opened = await openWithAudio(
      lockedBrowser,
      pageUrl(inject('baseUrl'), 'index.html'),
      undefined,
      () => {
        const w = window as unknown as Record<string, unknown>;
        document.addEventListener('DOMContentLoaded', () => {
          const bank = window.RicochetAudio.createSoundBank({
            muted: false,
            volume: 0.5,
            music: true,
          });
          const log: string[] = [bank.status];
          bank.onStatus((s) => log.push(s));
          w.statusLog = log;
          w.activatedAtStart = navigator.userActivation?.hasBeenActive ?? null;
          window.testBank = bank;
        });
      },
    );
    try {
      const locked = await waitForStatus(opened.page, 'locked');
      expect(locked.reason).toBe('sound starts after a click, tap or key press');
      expect(
        await opened.page.evaluate(
          () => (window as unknown as { activatedAtStart: unknown }).activatedAtStart,
        ),
      ).toBe(false);
      await opened.page.evaluate(() => window.testBank.play('paddle')); // ignored while locked
      await opened.page.mouse.click(10, 10);
      expect(await waitForStatus(opened.page, 'ready')).toEqual({
        status: 'ready',
        reason: undefined,
      });
      const log = await opened.page.evaluate(
        () => (window as unknown as { statusLog: string[] }).statusLog,
      );
      expect(log[0]).toBe('locked');
      expect(log.at(-1)).toBe('ready');
      // "The AudioContext was not allowed to start" is Chromium's warning, not an error.
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });

  it('a browser without Web Audio or HTML5 audio gets the silent bank, off with a reason', async () => {
    const opened = await openWithAudio(
      audioBrowser,
      pageUrl(inject('baseUrl'), 'index.html'),
      () => {
        const w = window as unknown as Record<string, unknown>;
        delete w.AudioContext;
        delete w.webkitAudioContext;
        delete w.Audio;
      },
    );
    try {
      await createBank(opened.page);
      const view = await waitForStatus(opened.page, 'off');
      expect(view.reason).toBe('sound off: this browser has no Web Audio or HTML5 audio');
      await opened.page.evaluate(() => window.testBank.play('win'));
      expect(opened.soundResponses.size).toBe(0);
      expect(opened.errors).toEqual([]);
    } finally {
      await opened.close();
    }
  });
});

describe('pong.html with a sound request that never answers', () => {
  it('says sound is off after 8 s, naming the file, and the game goes on', async () => {
    const context = await audioBrowser.newContext({
      viewport: { width: 1280, height: 720 },
      serviceWorkers: 'block',
    });
    const errors: string[] = [];
    try {
      // music.mp3 (Pong plays music by default) hangs: the request is never answered. Every
      // other file is served as usual.
      const hung: string[] = [];
      await context.route('**/audio/music.mp3', (route) => {
        hung.push(route.request().url()); // never fulfilled, continued or aborted
      });
      const page = await context.newPage();
      page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
      page.on('console', (m) => {
        // The 404 itself is reported by Chromium as a failed resource; anything else is a bug.
        if (m.type() === 'error' && !/Failed to load resource/.test(m.text()))
          errors.push(m.text());
      });
      // The page's clock is Playwright's: it flows until the request hangs, then the test moves
      // it, so the 8 s bound is checked in the page's own time, not waited for.
      await context.clock.install();
      await page.goto(pageUrl(inject('baseUrl'), 'pong.html'));
      await page.waitForFunction(() => window.ricochet !== undefined);
      const soundOf = (): Promise<{ status: string; reason: string | null }> =>
        page.evaluate(() =>
          (
            window.ricochet as unknown as { sound(): { status: string; reason: string | null } }
          ).sound(),
        );
      await expect.poll(() => hung.length, { timeout: 10_000 }).toBeGreaterThan(0);
      await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 1000);
      expect((await soundOf()).status).not.toBe('off'); // not before its time
      await page.clock.runFor(8_100); // the bound, from a request made before the pause
      await expect.poll(async () => (await soundOf()).status).toBe('off');
      expect((await soundOf()).reason).toBe('sound off: music.mp3 did not arrive within 8 s');
      await expect.poll(() => page.locator('#sound-status').textContent()).toMatch(/sound is off/i);
      await expect
        .poll(() => page.locator('.notice').allTextContents())
        .toContainEqual(expect.stringMatching(/music\.mp3 did not arrive.*game goes on/i));

      // The game still starts, serves and moves the ball.
      await page.click('#start-1p');
      const moved = await page.evaluate(() => {
        type S = { phase: string; ball: { position: { x: number; y: number } } };
        const r = window.ricochet!;
        for (let i = 0; i < 400 && (r.state() as S).phase !== 'play'; i++) r.step(1);
        const a = (r.state() as S).ball.position;
        r.step(30);
        const b = (r.state() as S).ball.position;
        return { phase: (r.state() as S).phase, distance: Math.hypot(b.x - a.x, b.y - a.y) };
      });
      expect(moved.phase).toBe('play');
      expect(moved.distance).toBeGreaterThan(0.5);
      expect(errors).toEqual([]);
    } finally {
      await context.close();
    }
  });
});
