/**
 * The Worksheet guide, fetched when it is first wanted (a dynamic import of ./mount.ts and the
 * page's host): on "Open", or at once when the address has `?guide=STEP`. Until then the page
 * shows only the guide's closed header, so a page's first download stays within its budget
 * (tests/e2e/weight.test.ts) and nothing of the guide's steps is fetched by a student who never
 * opens it. `window.ricochet.guide` exists from the start (step() null while closed); once the
 * panel is mounted, mount.ts replaces it with the panel's own. A fetch that fails (a class network
 * dropping a file) says so in a notice; the page works on without the guide. The promise it
 * returns settles when the guide has taken its first place on the page: at once for the closed
 * header, or once a `?guide=` step is mounted (or could not be), so the page can show its side
 * column whole (src/app/dom.ts revealBuilt); but no later than `GUIDE_WAIT_MS`, so on a slow
 * network the rest of the column (Copy link, the numbers) is not held back by the guide.
 */
import { el } from '../dom';
import { showNotice } from '../notice';
import type { GuideHost } from './host';
import './guide.css';

type Mount = typeof import('./mount');

/**
 * The longest a page waits for a `?guide=` step before it shows its side column without it.
 * Long enough that a guide from the site's own server or the offline cache lands first even
 * on a busy 2-core machine, so nothing moves; short enough that on a slow network Copy link
 * and the numbers are not held back for long (the guide then moves the column once).
 */
export const GUIDE_WAIT_MS = 3000;

export function mountGuideOnDemand(
  into: HTMLElement,
  load: () => Promise<readonly [Mount, GuideHost]>,
  search: string,
): Promise<void> {
  const open = el('button', {
    className: 'primary',
    text: 'Open',
    attrs: { type: 'button', 'aria-expanded': 'false' },
  });
  const stub = el(
    'section',
    { className: 'panel guide', attrs: { 'data-open': 'false', 'aria-label': 'Worksheet guide' } },
    [el('div', { className: 'guide-head' }, [el('h2', { text: 'Worksheet guide' }), open])],
  );
  into.prepend(stub);
  const hook = window.ricochet as unknown as Record<string, unknown> | undefined;
  const wanted = new URLSearchParams(search).has('guide');
  if (hook && !wanted) hook.guide = { step: () => null, setup: () => null };

  let loading = false;
  const fetchGuide = (openFirst: boolean): Promise<void> => {
    if (loading) return Promise.resolve();
    loading = true;
    open.disabled = true;
    open.textContent = 'Loading…';
    return load().then(
      ([{ mountGuide }, host]) => {
        const panel = mountGuide({ replace: stub }, host, search);
        if (openFirst && panel.step() === null) panel.openFirst();
        if (openFirst) panel.element.querySelector('button')?.focus(); // the Open pressed is gone
      },
      (e: unknown) => {
        loading = false;
        open.disabled = false;
        open.textContent = 'Open';
        const why = e instanceof Error ? e.message : String(e);
        showNotice(
          `The worksheet guide could not be loaded (${why}). The page works without it; press Open to try again.`,
          { kind: 'warning' },
        );
      },
    );
  };
  open.addEventListener('click', () => void fetchGuide(true));
  if (!wanted) return Promise.resolve();
  const mounted = fetchGuide(false);
  return Promise.race([mounted, new Promise<void>((done) => setTimeout(done, GUIDE_WAIT_MS))]);
}
