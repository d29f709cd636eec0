/**
 * The page's address follows the scene (history.replaceState), at most a few times a second
 * while something moves and at once on a pause, a shot, a drag's end or a method change, so
 * the address bar and "copy link" always reopen what is on screen. A change the rate limit holds
 * back is written when the interval ends (a trailing write), even if no frame comes after it:
 * a paused scene's loop sleeps, and its last step must still reach the address.
 *
 * The address is encoded only when the scene changed: the page names what the address is made
 * of (`key`: the scene's state, which is replaced on every change, the pause, the guide step),
 * and a frame whose key is the last one's costs a comparison, not an encoding.
 */
import { showNotice } from '../notice';

export type LinkWriter = {
  /** Writes the address if the scene changed; `now` skips the rate limit. */
  write(now: boolean): void;
  /** The full address as it should be now. */
  href(): string;
};

/** What the address is made of: `key` changes whenever `search` would. */
export type LinkSource = Readonly<{
  /** What the address depends on, compared item by item with `===`. */
  key(): readonly unknown[];
  /** The query string, encoded from the scene (the costly part). */
  search(): string;
}>;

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

const sameKey = (a: readonly unknown[], b: readonly unknown[] | null): boolean =>
  b !== null && a.length === b.length && a.every((x, i) => x === b[i]);

export function linkWriter(source: LinkSource, clock: LinkClock = PAGE_CLOCK): LinkWriter {
  /** The key of the scene the address was last encoded from, and when. */
  let lastKey: readonly unknown[] | null = null;
  let last = '';
  let lastAt = -Infinity;
  let trailing = false;
  const write = (now: boolean): void => {
    const key = source.key();
    if (sameKey(key, lastKey)) return;
    const wait = lastAt + MIN_INTERVAL_MS - clock.now();
    if (now || wait <= 0) {
      // Encoding counts against the rate limit too: a moving ball whose address stays the same
      // (the worksheet keeps the shot's start while it runs) is encoded a few times a second.
      lastKey = key;
      lastAt = clock.now();
      const s = source.search();
      if (s !== last) clock.replace((last = s));
      return;
    }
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
      return new URL(source.search(), location.href).href;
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
