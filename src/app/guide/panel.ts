/**
 * The "Worksheet" guide panel: one step at a time in the worksheet's order,
 * with what to do, a "why", the step's link and its "Your code" exercise. A step of this page sets
 * the scene up (through the page's GuideHost); a step of the other page is shown with a link to
 * it. Built with text nodes only (src/app/dom.ts `el`), so nothing from the address becomes markup.
 */
import { EXERCISE_INFO } from '../../student/exercises';
import { el } from '../dom';
import { type GuideHost, openExercise } from './host';
import { GUIDE_STEPS, type GuideStep, stepHref } from './steps';
import { mountStepForm } from './stepForms';

export type GuidePanel = Readonly<{
  /** Opens the panel on a step (and sets the scene up when the step is this page's). */
  open(step: GuideStep): void;
  close(): void;
  /** Opens the panel on this page's first step (what its Open button does). */
  openFirst(): void;
  /** The step shown, or null while the guide is closed. */
  step(): string | null;
  readonly element: HTMLElement;
}>;

const PAGE_NAME = { pool: 'Pool page (worksheet wall)', pong: 'Pong page' } as const;

export function createGuidePanel(host: GuideHost, doc: Document = document): GuidePanel {
  let current: GuideStep | null = null;
  const root = el('section', {
    className: 'panel guide',
    attrs: { 'aria-labelledby': 'guide-title', 'data-open': 'false' },
  });
  const toggle = el('button', {
    className: 'primary',
    text: 'Open',
    attrs: { type: 'button', 'aria-expanded': 'false' },
  });
  const select = el('select', { attrs: { 'aria-label': 'Guide step', id: 'guide-step' } });
  for (const s of GUIDE_STEPS) {
    select.append(el('option', { text: `${s.where}: ${s.title}`, attrs: { value: s.id } }));
  }
  const where = el('p', { className: 'guide-where muted' });
  const title = el('h3', { className: 'guide-title' });
  const todo = el('ol', { className: 'guide-todo' });
  const elsewhere = el('p', { className: 'guide-elsewhere' });
  const why = el('p', { className: 'guide-why-text' });
  const whyBox = el('details', { className: 'guide-why' }, [
    el('summary', { text: 'Why? (open to read)' }),
    why,
  ]);
  const extras = el('div', { className: 'guide-extras' });
  const back = el('button', { text: '◀ Back', attrs: { type: 'button' } });
  const again = el('button', { text: 'Set up again', attrs: { type: 'button' } });
  const next = el('button', { className: 'primary', text: 'Next ▶', attrs: { type: 'button' } });
  const code = el('button', { attrs: { type: 'button' } });
  const codeStatus = el('span', { className: 'muted', attrs: { 'aria-live': 'polite' } });
  const codeRow = el('p', { className: 'guide-code' }, [code, ' ', codeStatus]);
  const link = el('a', { className: 'guide-link' });
  const body = el('div', { className: 'guide-body', attrs: { hidden: '' } }, [
    el('label', { className: 'guide-select' }, ['Step ', select]),
    where,
    title,
    elsewhere,
    todo,
    extras,
    whyBox,
    el('div', { className: 'toolbar guide-nav' }, [back, again, next]),
    codeRow,
    el('p', { className: 'guide-share muted' }, ['Link to this step: ', link]),
  ]);
  root.append(
    el('div', { className: 'guide-head' }, [
      el('h2', { text: 'Worksheet guide', attrs: { id: 'guide-title' } }),
      toggle,
    ]),
    body,
  );

  const here = (s: GuideStep): boolean => s.setup.page === host.page;
  const show = (s: GuideStep, setUp: boolean): void => {
    current = s;
    host.shown?.(s.id);
    root.dataset.open = 'true';
    root.dataset.step = s.id;
    body.hidden = false;
    toggle.textContent = 'Close';
    toggle.setAttribute('aria-expanded', 'true');
    select.value = s.id;
    where.textContent = s.where;
    title.textContent = s.title;
    todo.replaceChildren(...s.todo.map((t) => el('li', { text: t })));
    why.textContent = s.why;
    const href = stepHref(s);
    link.href = `./${href}`;
    link.textContent = href;
    const i = GUIDE_STEPS.indexOf(s);
    back.disabled = i <= 0;
    next.disabled = i >= GUIDE_STEPS.length - 1;
    again.hidden = !here(s);
    extras.replaceChildren();
    codeStatus.textContent = '';
    if (here(s)) {
      elsewhere.hidden = true;
      elsewhere.replaceChildren();
      if (setUp) host.apply(s);
      host.extras?.(s, extras);
      mountStepForm(s, extras, host);
    } else {
      host.release();
      elsewhere.hidden = false;
      elsewhere.replaceChildren(
        `This step is on the ${PAGE_NAME[s.setup.page]}: `,
        el('a', { text: `open it there`, attrs: { href: `./${href}` } }),
        '.',
      );
    }
    const ex = s.exercise;
    codeRow.hidden =
      !ex || EXERCISE_INFO[ex].scene !== (host.page === 'pool' ? 'worksheet' : 'pong');
    if (ex) code.textContent = `Your code: open “${EXERCISE_INFO[ex].title}”`;
  };
  const close = (): void => {
    current = null;
    root.dataset.open = 'false';
    delete root.dataset.step;
    body.hidden = true;
    toggle.textContent = 'Open';
    toggle.setAttribute('aria-expanded', 'false');
    extras.replaceChildren();
    host.release();
    host.shown?.(null);
  };
  const go = (delta: number): void => {
    const i = current ? GUIDE_STEPS.indexOf(current) : -1;
    const s = GUIDE_STEPS[Math.min(GUIDE_STEPS.length - 1, Math.max(0, i + delta))];
    if (s) show(s, true);
  };

  const openFirst = (): void => show(GUIDE_STEPS.find(here) ?? GUIDE_STEPS[0]!, true);
  toggle.addEventListener('click', () => (current ? close() : openFirst()));
  select.addEventListener('change', () => {
    const s = GUIDE_STEPS.find((g) => g.id === select.value);
    if (s) show(s, true);
  });
  back.addEventListener('click', () => go(-1));
  next.addEventListener('click', () => go(1));
  again.addEventListener('click', () => current && show(current, true));
  code.addEventListener('click', () => {
    const ex = current?.exercise;
    if (!ex) return;
    codeStatus.textContent = 'Opening the code editor…';
    void openExercise(doc, ex).then((ok) => {
      codeStatus.textContent = ok ? '' : 'The code editor did not open; try its own button below.';
    });
  });

  return {
    open: (s) => show(s, true),
    close,
    openFirst,
    step: () => current?.id ?? null,
    element: root,
  };
}
