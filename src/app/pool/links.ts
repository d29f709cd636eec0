/**
 * The page's address follows the scene (history.replaceState), at most a few times a second
 * while something moves and at once on a pause, a shot, a drag's end or a method change, so
 * the address bar and "copy link" always reopen what is on screen. A change the rate limit holds
 * back is written when the interval ends (a trailing write), even if no frame comes after it:
 * a paused scene's loop sleeps, and its last step must still reach the address.
 */
import { showNotice } from '../notice';

export type LinkWriter = {
  /** Writes the address if it changed; `now` skips the rate limit. */
  write(now: boolean): void;
  /** The full address as it should be now. */
  href(): string;
};

const MIN_INTERVAL_MS = 300;

/** The clock and timer the writer uses; the page's own by default (tests pass fakes). */
export type LinkClock = Readonly<{
  now(): number;
  later(fn: () => void, ms: number): void;
  replace(search: string): void;
}>;

const PAGE_CLOCK: LinkClock = {
  now: () => performance.now(),
  later: (fn, ms) => void setTimeout(fn, ms),
  replace: (s) => {
    try {
      history.replaceState(null, '', s);
    } catch {
      // Some sandboxed frames refuse; the page works the same without it.
    }
  },
};

export function linkWriter(search: () => string, clock: LinkClock = PAGE_CLOCK): LinkWriter {
  let last = '';
  let lastAt = -Infinity;
  let trailing = false;
  const put = (s: string): void => {
    last = s;
    lastAt = clock.now();
    clock.replace(s);
  };
  const write = (now: boolean): void => {
    const s = search();
    if (s === last) return;
    const wait = lastAt + MIN_INTERVAL_MS - clock.now();
    if (now || wait <= 0) return put(s);
    if (trailing) return;
    trailing = true;
    clock.later(() => {
      trailing = false;
      write(false);
    }, wait);
  };
  return {
    write,
    href() {
      return new URL(search(), location.href).href;
    },
  };
}

export function copyLink(links: LinkWriter): void {
  links.write(true);
  const href = links.href();
  const fallback = () => showNotice(`Share this link: ${href}`, { timeoutMs: Infinity });
  if (!navigator.clipboard) {
    fallback();
    return;
  }
  navigator.clipboard
    .writeText(href)
    .then(
      () => showNotice('Link copied: it opens this exact scene.', { timeoutMs: 2500 }),
      fallback,
    );
}
