/**
 * The practice quiz (guide step `q1`, on Pong): every question of quizQuestions.ts with its
 * choices as radio buttons; choosing one checks it at once and says why, and the score line
 * counts the questions answered right. A question that can be seen on Pong has a "Show me"
 * button that sets Pong up for it (the page's guide host, as a step would). Text nodes only.
 */
import { el } from '../dom';
import { QUIZ, type ShowMe, checkAnswer } from './quizQuestions';
import './stepForms.css';

export function mountQuiz(into: HTMLElement, showMe: ((s: ShowMe) => void) | null): void {
  const right = new Set<string>();
  const score = el('p', { className: 'guide-quiz-score', attrs: { 'aria-live': 'polite' } });
  const sync = () => {
    score.textContent = `${right.size} of ${QUIZ.length} right`;
  };
  const items = QUIZ.map((q, i) => {
    const verdict = el('p', { className: 'guide-quiz-verdict', attrs: { 'aria-live': 'polite' } });
    const name = `quiz-${q.id}`;
    const choices = q.choices.map((text, c) => {
      const input = el('input', {
        attrs: { type: 'radio', name, value: String(c), 'data-choice': String(c) },
      }) as HTMLInputElement;
      input.addEventListener('change', () => {
        const v = checkAnswer(q, c);
        verdict.textContent = v.text;
        verdict.dataset.ok = String(v.ok);
        if (v.ok) right.add(q.id);
        else right.delete(q.id);
        sync();
      });
      return el('label', { className: 'guide-quiz-choice' }, [input, ` ${text}`]);
    });
    const extra: HTMLElement[] = [];
    if (q.showMe && showMe) {
      const s = q.showMe;
      const b = el('button', { text: s.label, attrs: { type: 'button', 'data-show-me': q.id } });
      b.addEventListener('click', () => showMe(s));
      extra.push(b);
    }
    return el('li', { className: 'guide-quiz-item', attrs: { 'data-question': q.id } }, [
      el('fieldset', {}, [
        el('legend', { text: `${i + 1}. ${q.question}` }),
        el('p', { className: 'guide-quiz-topic muted', text: q.topic }),
        ...choices,
      ]),
      verdict,
      ...extra,
    ]);
  });
  sync();
  const form = el('form', { className: 'guide-quiz', attrs: { 'aria-label': 'Practice quiz' } }, [
    score,
    el('ol', { className: 'guide-quiz-list' }, items),
  ]);
  form.addEventListener('submit', (e) => e.preventDefault());
  into.append(form);
}
