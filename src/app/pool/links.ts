/**
 * The page's address follows the scene (history.replaceState), at most a few times a second
 * while something moves and at once on a pause, a shot, a drag's end or a method change, so
 * the address bar and "copy link" always reopen what is on screen.
 */
import { showNotice } from '../notice';

export type LinkWriter = {
  /** Writes the address if it changed; `now` skips the rate limit. */
  write(now: boolean): void;
  /** The full address as it should be now. */
  href(): string;
};

const MIN_INTERVAL_MS = 300;

export function linkWriter(search: () => string): LinkWriter {
  let last = '';
  let lastAt = -Infinity;
  return {
    write(now) {
      const s = search();
      if (s === last) return;
      const t = performance.now();
      if (!now && t - lastAt < MIN_INTERVAL_MS) return;
      last = s;
      lastAt = t;
      try {
        history.replaceState(null, '', s);
      } catch {
        // Some sandboxed frames refuse; the page works the same without it.
      }
    },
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
