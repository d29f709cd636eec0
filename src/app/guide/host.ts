/** What a page gives the guide panel: how to set its scene up for a step, and how to let go. */
import type { Exercise } from '../../student/exercises';
import type { GuidePage, GuideStep } from './steps';

export type GuideHost = Readonly<{
  page: GuidePage;
  /** Sets the scene up for a step of this page. */
  apply(step: GuideStep): void;
  /** The guide closed: the page's own overlays and controls again. */
  release(): void;
  /** What the page set up, for `window.ricochet.guide.setup()` (tests, the console). */
  describe?(): unknown;
  /**
   * The panel now shows step `id` (of this page or another), or was closed (null): the pool page
   * keeps it in its address as `guide=`, so "Copy link" reopens the step.
   */
  shown?(id: string | null): void;
  /** Extra controls for a step (the pool page's predict form), or nothing. */
  extras?(step: GuideStep, into: HTMLElement): void;
}>;

/**
 * Opens the "Your code" exercise for a step through the page's "Your code" box: opens the panel
 * (it loads on demand, src/app/studentLoader.ts), then selects the exercise's tab once it exists.
 * Resolves true when the tab was selected, false when the page has no such exercise or the
 * panel did not load within `timeoutMs`.
 */
export async function openExercise(
  doc: Document,
  ex: Exercise,
  timeoutMs = 15000,
): Promise<boolean> {
  const box = doc.querySelector<HTMLElement>('.student-code-box');
  if (!box) return false;
  const tab = (): HTMLButtonElement | null =>
    box.querySelector<HTMLButtonElement>(`[role="tab"][aria-controls$="-${ex}"]`);
  if (!tab()) box.querySelector<HTMLButtonElement>('button.primary')?.click();
  const start = Date.now();
  while (!tab() && Date.now() - start < timeoutMs) {
    await new Promise((r) => setTimeout(r, 50));
  }
  const t = tab();
  if (!t) return false;
  t.click();
  box.scrollIntoView({ block: 'start', behavior: 'smooth' });
  return true;
}
