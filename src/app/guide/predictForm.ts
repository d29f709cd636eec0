/**
 * Predict, then reveal: boxes for n, P and vf, checked by
 * src/sim/worksheet/predict.ts with a hint per wrong field, then a Reveal that runs the bounce.
 */
import { type Prediction, type WorksheetState, checkPrediction } from '../../sim/worksheet';
import { fmtVec } from '../../render/overlays/draw';
import { el } from '../dom';

export type PredictHost = Readonly<{
  /** The scene now: the ball before its bounce (vi is its velocity) and the wall. */
  state(): WorksheetState;
  /** Shows the construction: runs the bounce and turns the overlays on. */
  reveal(): void;
}>;

const FIELDS = [
  ['n', 'n', 'normalVec n'],
  ['P', 'P', 'P = proj(−vi, n)'],
  ['vf', 'vf', 'vf = vi + 2P'],
] as const;

function num(text: string): number {
  const t = text.trim().replace(/\u2212/g, '-');
  return t === '' ? NaN : Number(t);
}

export function mountPredictForm(into: HTMLElement, host: PredictHost): void {
  const s = host.state();
  const vi = s.ball.velocity;
  const given = el('p', { className: 'guide-given' }, [
    el('span', { text: `vi = ${fmtVec(vi)}` }),
    el('span', { text: `a (bottom) = ${fmtVec(s.wall.a)}` }),
    el('span', { text: `b (top) = ${fmtVec(s.wall.b)}` }),
  ]);
  const inputs = new Map<string, { x: HTMLInputElement; y: HTMLInputElement; out: HTMLElement }>();
  const rows = FIELDS.map(([key, short, name]) => {
    const box = (axis: string) =>
      el('input', {
        attrs: {
          type: 'text',
          inputmode: 'decimal',
          autocomplete: 'off',
          size: '6',
          'aria-label': `${name}, ${axis}`,
          'data-predict': `${key}.${axis}`,
        },
      });
    const x = box('x');
    const y = box('y');
    const out = el('span', { className: 'guide-verdict', attrs: { 'data-verdict': key } });
    inputs.set(key, { x, y, out });
    return el('div', { className: 'guide-predict-row' }, [
      el('span', { className: 'guide-predict-name', text: short, attrs: { title: name } }),
      el('span', { className: 'guide-predict-boxes' }, ['(', x, ', ', y, ')']),
      out,
    ]);
  });
  const check = el('button', {
    className: 'primary',
    text: 'Check',
    attrs: { type: 'button', 'data-predict-action': 'check' },
  });
  const reveal = el('button', {
    text: 'Reveal',
    attrs: { type: 'button', 'data-predict-action': 'reveal' },
  });
  const summary = el('p', { className: 'guide-predict-summary', attrs: { 'aria-live': 'polite' } });
  const form = el(
    'form',
    { className: 'guide-predict', attrs: { 'aria-label': 'Your prediction' } },
    [given, ...rows, el('div', { className: 'toolbar' }, [check, reveal]), summary],
  );
  form.addEventListener('submit', (e) => e.preventDefault());
  const read = (key: string) => {
    const r = inputs.get(key)!;
    return { x: num(r.x.value), y: num(r.y.value) };
  };
  check.addEventListener('click', () => {
    const now = host.state();
    const guess: Prediction = { n: read('n'), P: read('P'), vf: read('vf') };
    const v = checkPrediction(now.ball.velocity, now.wall, guess);
    for (const [key] of FIELDS) {
      const f = v[key];
      const r = inputs.get(key)!;
      r.out.textContent = f.ok ? '✓ right' : `✗ ${f.hint ?? ''}`;
      r.out.dataset.ok = String(f.ok);
    }
    summary.dataset.ok = String(v.ok);
    summary.textContent = v.ok
      ? 'All three right. Press Reveal to watch the bounce.'
      : 'Not yet: read the hints, change your numbers and check again (or Reveal).';
  });
  reveal.addEventListener('click', () => {
    const now = host.state();
    const v = checkPrediction(now.ball.velocity, now.wall, {
      n: read('n'),
      P: read('P'),
      vf: read('vf'),
    });
    host.reveal();
    reveal.disabled = true;
    summary.textContent = `The answers: n = ${fmtVec(v.expected.n, 3)}, P = ${fmtVec(v.expected.P)}, vf = ${fmtVec(v.expected.vf)}.`;
  });
  into.append(form);
}
