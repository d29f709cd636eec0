/**
 * The worksheet's reflection (its last part): three prompts of at least 150 words each, the
 * answers saved in the page's safe storage as `ricochet:reflection` = JSON { version: 1, answers:
 * [three strings] }. Nothing saved is lost: an entry that cannot be read is kept as it is under
 * `…:unreadable` before anything is written, and the form offers it back. DOM-free.
 */
import type { KeyValueStore } from '../storage';

export const REFLECTION_KEY = 'ricochet:reflection';
export const MIN_WORDS = 150;

export type Prompt = Readonly<{ title: string; text: string }>;

export const PROMPTS: readonly Prompt[] = [
  {
    title: 'The most difficult part',
    text: 'What was the most difficult part of this worksheet? Explain why you found it difficult, and how you managed to overcome this (if at all). You might like to reference specific lecture slides and lines of code, give some URLs and diagrams as references, etc.',
  },
  {
    title: 'A topic you are still unsure about',
    text: 'Choose a collision topic that you are still unsure about. Explain that topic, and the steps you will take to clarify your doubts. If you are confident about all the topics, select what you consider the most difficult topic and explain ONE more advanced concept related to it.',
  },
  {
    title: 'Your reflection on the worksheet',
    text: 'Write a reflection about this worksheet. You may like to include how effective it is to motivate and help you learn, how well it relates to games development, etc.',
  },
];

/** Words as a teacher counts them: runs of text with at least one letter or digit. */
export function countWords(text: string): number {
  return text.split(/\s+/).filter((w) => /[\p{L}\p{N}]/u.test(w)).length;
}

export type LoadedReflection = Readonly<{
  answers: readonly string[];
  /** The saved text when it could not be read (kept aside, offered back). */
  unreadable?: string;
}>;

const empty = (): string[] => PROMPTS.map(() => '');

export function loadReflection(storage: KeyValueStore): LoadedReflection {
  let raw: string | null;
  try {
    raw = storage.getItem(REFLECTION_KEY);
  } catch {
    return { answers: empty() };
  }
  if (raw === null) return { answers: empty() };
  try {
    const p = JSON.parse(raw) as { version?: unknown; answers?: unknown };
    if (p.version === 1 && Array.isArray(p.answers) && p.answers.length === PROMPTS.length) {
      if (p.answers.every((a) => typeof a === 'string')) return { answers: p.answers as string[] };
    }
  } catch {
    // kept aside below
  }
  const aside = `${REFLECTION_KEY}:unreadable`;
  try {
    if (storage.getItem(aside) === null) storage.setItem(aside, raw);
  } catch {
    // the text is still offered back from `unreadable`
  }
  return { answers: empty(), unreadable: raw };
}

/** Saves the answers; false when the storage refused (the form says so). */
export function saveReflection(storage: KeyValueStore, answers: readonly string[]): boolean {
  try {
    storage.setItem(REFLECTION_KEY, JSON.stringify({ version: 1, answers }));
    return storage.getItem(REFLECTION_KEY) !== null;
  } catch {
    return false;
  }
}
