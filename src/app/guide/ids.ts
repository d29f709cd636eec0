/**
 * The guide steps' ids, the `?guide=STEP` values, in the worksheet's order. They live apart from
 * steps.ts (the steps' text, fetched on demand by ./onDemand.ts) so a page can read `guide=` and
 * keep it in its address from the first frame, before the guide itself has arrived: a teacher's
 * "Copy link" made while the guide loads still names the step. steps.ts types every step's id
 * with `GuideStepId`; tests/app/guide/steps.test.ts checks the two lists agree. DOM-free.
 */
export const GUIDE_STEP_IDS = [
  'part1',
  'q1',
  'q3a',
  'q3b',
  'q3c',
  'q4a',
  'q4b',
  'q4c',
  'q4d',
  'q5-1',
  'q5-2',
  'q5-3',
  'q5-4',
  'predict',
  'reflection',
] as const;

export type GuideStepId = (typeof GUIDE_STEP_IDS)[number];

export function isGuideStepId(id: string): id is GuideStepId {
  return (GUIDE_STEP_IDS as readonly string[]).includes(id);
}

/** What `guide=` asks for: the step to open, and the raw value when it was not a step id. */
export type GuideParam = Readonly<{ id: GuideStepId; bad: string | null }>;

/**
 * The step an address opens: null without `guide`; the last `guide=` wins, trimmed; an unknown
 * or empty id opens the first step (`bad` keeps what was typed, for the notice, and is never
 * written back into the address).
 */
export function readGuideParam(search: string): GuideParam | null {
  const params = new URLSearchParams(search);
  if (!params.has('guide')) return null;
  const all = params.getAll('guide');
  const id = (all[all.length - 1] ?? '').trim();
  return isGuideStepId(id) ? { id, bad: null } : { id: GUIDE_STEP_IDS[0], bad: id };
}
