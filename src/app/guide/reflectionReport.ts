/**
 * The reflection in the printable Report (src/app/student/results.ts): each prompt, the
 * student's answer and its word count, or nothing when no answer has been written.
 */
import { el } from '../dom';
import type { KeyValueStore } from '../storage';
import { MIN_WORDS, PROMPTS, countWords, loadReflection } from './reflection';

export function reflectionReport(storage: KeyValueStore): HTMLElement[] {
  const { answers } = loadReflection(storage);
  if (answers.every((a) => a.trim() === '')) return [];
  return [
    el('h3', { text: 'Reflection' }),
    ...PROMPTS.flatMap((p, i) => {
      const text = answers[i] ?? '';
      const n = countWords(text);
      return [
        el('h4', {
          text: `${i + 1}. ${p.title} (${n} word${n === 1 ? '' : 's'}${n < MIN_WORDS ? `, fewer than ${MIN_WORDS}` : ''})`,
        }),
        el('p', {
          className: 'code-report-reflection',
          text: text.trim() === '' ? '(not written)' : text,
        }),
      ];
    }),
  ];
}
