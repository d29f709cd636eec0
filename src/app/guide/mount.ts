/**
 * Mounts the Worksheet guide on a page, fetched on demand by ./onDemand.ts: the
 * panel at the start of `into`, after `after` or in place of `replace`, opened on the `?guide=STEP` step when the address has one (an unknown id: a
 * notice and the first step). Adds `window.ricochet.guide` (docs/hook.md).
 */
import { showNotice } from '../notice';
import type { GuideHost } from './host';
import { type GuidePanel, createGuidePanel } from './panel';
import { readGuideLink } from './url';

export type GuidePlace = Readonly<
  { into: HTMLElement } | { after: HTMLElement } | { replace: HTMLElement }
>;

export function mountGuide(
  place: GuidePlace,
  host: GuideHost,
  search = location.search,
): GuidePanel {
  const panel = createGuidePanel(host);
  if ('into' in place) place.into.prepend(panel.element);
  else if ('after' in place) place.after.after(panel.element);
  else place.replace.replaceWith(panel.element);
  const link = readGuideLink(search);
  if (link.notice) showNotice(link.notice, { kind: 'warning' });
  if (link.step) panel.open(link.step);
  const hook = window.ricochet as unknown as Record<string, unknown> | undefined;
  if (hook) {
    hook.guide = {
      /** The step shown, or null while the guide is closed. */
      step: () => panel.step(),
      /** What the page set up for it (the pool page: the overlays shown, whether n, P, vf are hidden). */
      setup: () => (panel.step() ? (host.describe?.() ?? null) : null),
    };
  }
  return panel;
}
