/**
 * `?guide=STEP`: which guide step a link opens. Parsed here (through
 * ./ids.ts `readGuideParam`, which the pool page also uses to keep the step in its address), not
 * in the pages' own parameter readers (they only mark the name as known). DOM-free.
 */
import { readGuideParam } from './ids';
import { GUIDE_STEPS, type GuideStep, stepById } from './steps';

export type GuideLink = Readonly<{
  /** The step to open, or null when the address has no `guide`. */
  step: GuideStep | null;
  /** A sentence when the id was not a step (the first step is opened instead). */
  notice: string | null;
}>;

export function readGuideLink(search: string): GuideLink {
  const param = readGuideParam(search);
  if (!param) return { step: null, notice: null };
  const step = stepById(param.id) ?? GUIDE_STEPS[0]!;
  if (param.bad === null) return { step, notice: null };
  const id = param.bad;
  const shown = id.length > 24 ? `${id.slice(0, 24)}…` : id;
  return {
    step,
    notice: `There is no guide step ${JSON.stringify(shown)}; showing the first step (“${step.title}”). Steps: ${GUIDE_STEPS.map((s) => s.id).join(', ')}.`,
  };
}
