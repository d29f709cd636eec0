/**
 * `?guide=STEP` (issue 14, item 3): which guide step a link opens. Parsed here, not in the pages'
 * own parameter readers (they only mark the name as known). DOM-free.
 */
import { GUIDE_STEPS, type GuideStep, stepById } from './steps';

export type GuideLink = Readonly<{
  /** The step to open, or null when the address has no `guide`. */
  step: GuideStep | null;
  /** A sentence when the id was not a step (the first step is opened instead). */
  notice: string | null;
}>;

export function readGuideLink(search: string): GuideLink {
  const params = new URLSearchParams(search);
  if (!params.has('guide')) return { step: null, notice: null };
  const all = params.getAll('guide');
  const id = (all[all.length - 1] ?? '').trim();
  const step = stepById(id);
  if (step) return { step, notice: null };
  const first = GUIDE_STEPS[0]!;
  const shown = id.length > 24 ? `${id.slice(0, 24)}…` : id;
  return {
    step: first,
    notice: `There is no guide step ${JSON.stringify(shown)}; showing the first step (“${first.title}”). Steps: ${GUIDE_STEPS.map((s) => s.id).join(', ')}.`,
  };
}
