/**
 * `prefers-reduced-motion`: pages use it to drop screen shake and shorten trails. It is read
 * live, so changing the OS setting takes effect without a reload.
 */

const QUERY = '(prefers-reduced-motion: reduce)';

/** True when the user asked the system for less motion. */
export function prefersReducedMotion(
  win: Pick<Window, 'matchMedia'> | undefined = globalThis.window,
): boolean {
  return typeof win?.matchMedia === 'function' && win.matchMedia(QUERY).matches;
}

/** Calls `listener` now and whenever the preference changes; returns an unsubscribe. */
export function watchReducedMotion(
  listener: (reduce: boolean) => void,
  win: Pick<Window, 'matchMedia'> | undefined = globalThis.window,
): () => void {
  if (typeof win?.matchMedia !== 'function') {
    listener(false);
    return () => {};
  }
  const mql = win.matchMedia(QUERY);
  const onChange = (): void => listener(mql.matches);
  mql.addEventListener('change', onChange);
  listener(mql.matches);
  return () => mql.removeEventListener('change', onChange);
}
