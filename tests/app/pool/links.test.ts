/**
 * The pool page's address writer: at most one history.replaceState per 300 ms while a scene runs,
 * and the last change always written. A paused or resting scene's loop sleeps (no frames to call
 * write again), so a change that fell inside the interval must be written when it ends: a step
 * taken right after a drag was otherwise never in the address, and a reload lost it.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { linkWriter } from '../../../src/app/pool/links';

let search = '?a';
const written: string[] = [];

beforeEach(() => {
  vi.useFakeTimers();
  written.length = 0;
  vi.stubGlobal('history', {
    replaceState: (_s: unknown, _t: string, url: string) => written.push(url),
  });
  vi.stubGlobal('location', { href: 'http://x/pool.html' });
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('linkWriter', () => {
  it('writes a change inside the interval once the interval is over, with the latest address', () => {
    const links = linkWriter(() => search);
    search = '?a';
    links.write(false);
    expect(written).toEqual(['?a']);
    search = '?b';
    links.write(false); // inside 300 ms: not yet
    search = '?c';
    links.write(false);
    expect(written).toEqual(['?a']);
    vi.advanceTimersByTime(300); // no one calls write again: the trailing write does
    expect(written).toEqual(['?a', '?c']);
    vi.advanceTimersByTime(1000);
    expect(written).toEqual(['?a', '?c']);
  });

  it('`now` writes at once and cancels the trailing write', () => {
    const links = linkWriter(() => search);
    search = '?a';
    links.write(false);
    search = '?b';
    links.write(false);
    links.write(true);
    expect(written).toEqual(['?a', '?b']);
    vi.advanceTimersByTime(1000);
    expect(written).toEqual(['?a', '?b']);
  });
});
