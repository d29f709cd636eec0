/**
 * The reflection (guide step `reflection`, on Pool): the three prompts, each with a text box, a
 * live word count against the worksheet's 150, and its answer saved as it is typed
 * (reflection.ts). A save the browser refuses is said at once, so the student copies their text
 * out before leaving. The Report prints the answers (reflectionReport.ts).
 */
import { el } from '../dom';
import type { SafeStorage } from '../storage';
import { MIN_WORDS, PROMPTS, countWords, loadReflection, saveReflection } from './reflection';
import './stepForms.css';

export function mountReflection(into: HTMLElement, storage: SafeStorage): void {
  const loaded = loadReflection(storage);
  const answers = [...loaded.answers];
  const status = el('p', {
    className: 'guide-reflect-status muted',
    attrs: { 'aria-live': 'polite' },
  });
  const saved = () => {
    const ok = saveReflection(storage, answers);
    status.dataset.ok = String(ok && storage.kind === 'local');
    status.textContent =
      ok && storage.kind === 'local'
        ? 'Saved in this browser. The Report (in “Your code”) prints it.'
        : `Not saved: this browser will not keep it (${storage.problem ?? 'storage refused'}). Copy your text somewhere safe before you leave.`;
  };
  const boxes = PROMPTS.map((p, i) => {
    const id = `reflect-${i + 1}`;
    const count = el('span', {
      className: 'guide-reflect-count',
      attrs: { 'aria-live': 'polite', 'data-count': String(i + 1) },
    });
    const area = el('textarea', {
      attrs: {
        id,
        rows: '7',
        'data-reflect': String(i + 1),
        'aria-describedby': `${id}-prompt ${id}-count`,
      },
    }) as HTMLTextAreaElement;
    count.id = `${id}-count`;
    area.value = answers[i]!;
    const show = () => {
      const n = countWords(area.value);
      count.textContent = n >= MIN_WORDS ? `✓ ${n} words` : `${n} / ${MIN_WORDS} words`;
      count.dataset.enough = String(n >= MIN_WORDS);
    };
    area.addEventListener('input', () => {
      answers[i] = area.value;
      show();
      saved();
    });
    show();
    return el('div', { className: 'guide-reflect-item' }, [
      el('label', {
        className: 'guide-reflect-title',
        text: `${i + 1}. ${p.title}`,
        attrs: { for: id },
      }),
      el('p', { className: 'guide-reflect-prompt', text: p.text, attrs: { id: `${id}-prompt` } }),
      area,
      count,
    ]);
  });
  const extra: HTMLElement[] = [];
  if (loaded.unreadable !== undefined) {
    const raw = loaded.unreadable;
    const back = el('button', { text: 'Show the saved text', attrs: { type: 'button' } });
    back.addEventListener('click', () => {
      const area = boxes[0]!.querySelector('textarea')!;
      area.value = raw;
      area.dispatchEvent(new Event('input'));
    });
    extra.push(
      el('p', {
        className: 'code-warning',
        text: 'Your saved reflection could not be read, so the boxes are empty. It is kept as it was: “Show the saved text” puts it in the first box.',
      }),
      back,
    );
  }
  const form = el('form', { className: 'guide-reflect', attrs: { 'aria-label': 'Reflection' } }, [
    ...extra,
    ...boxes,
    status,
  ]);
  form.addEventListener('submit', (e) => e.preventDefault());
  into.append(form);
}
