/**
 * The browser tests find Chrome or Chromium on any machine a teacher has: CHROMIUM_PATH first,
 * then the usual install locations per platform, else a clear error naming what was tried.
 */
import { describe, expect, it } from 'vitest';
import { chromiumCandidates, findChromium } from '../e2e/harness';

const only =
  (...present: string[]) =>
  (path: string): boolean =>
    present.includes(path);

describe('findChromium', () => {
  it('uses CHROMIUM_PATH when it names a file, before any usual location', () => {
    const env = { CHROMIUM_PATH: '/opt/my/chrome' };
    expect(findChromium(env, 'linux', only('/opt/my/chrome', '/usr/bin/chromium'))).toBe(
      '/opt/my/chrome',
    );
  });

  it('refuses a CHROMIUM_PATH that does not exist, naming it (no silent fallback)', () => {
    expect(() =>
      findChromium({ CHROMIUM_PATH: '/nope/chrome' }, 'linux', only('/usr/bin/chromium')),
    ).toThrow(/CHROMIUM_PATH is set to \/nope\/chrome, but there is no file there/);
  });

  it("finds Debian's chromium first on Linux, then Chrome", () => {
    expect(findChromium({}, 'linux', only('/usr/bin/chromium', '/usr/bin/google-chrome'))).toBe(
      '/usr/bin/chromium',
    );
    expect(findChromium({}, 'linux', only('/usr/bin/google-chrome'))).toBe(
      '/usr/bin/google-chrome',
    );
    expect(findChromium({ CHROMIUM_PATH: '  ' }, 'linux', only('/snap/bin/chromium'))).toBe(
      '/snap/bin/chromium',
    );
  });

  it('finds Chrome in /Applications on macOS and under Program Files on Windows', () => {
    const mac = '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome';
    expect(findChromium({ HOME: '/Users/t' }, 'darwin', only(mac))).toBe(mac);
    const userMac = '/Users/t/Applications/Chromium.app/Contents/MacOS/Chromium';
    expect(findChromium({ HOME: '/Users/t' }, 'darwin', only(userMac))).toBe(userMac);
    const win = 'C:\\Program Files\\Google\\Chrome\\Application\\chrome.exe';
    expect(findChromium({ PROGRAMFILES: 'C:\\Program Files' }, 'win32', only(win))).toBe(win);
    const local = 'C:\\Users\\t\\AppData\\Local\\Google\\Chrome\\Application\\chrome.exe';
    expect(
      findChromium({ LOCALAPPDATA: 'C:\\Users\\t\\AppData\\Local' }, 'win32', only(local)),
    ).toBe(local);
  });

  it('fails with a message listing every path it tried and how to fix it', () => {
    const tried = chromiumCandidates('linux', {});
    let message = '';
    try {
      findChromium({}, 'linux', () => false);
    } catch (error) {
      message = (error as Error).message;
    }
    expect(message).toMatch(/^No Chrome or Chromium found/);
    for (const path of tried) expect(message).toContain(path);
    expect(message).toMatch(/set CHROMIUM_PATH/);
  });
});
