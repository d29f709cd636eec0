/**
 * teacher.html: the step links and the models are written from the same data the pages use
 * (the guide's steps, each scene's declared model), so they cannot drift from the site.
 */
import { describePongModel, createPongConfig } from '../../sim/pong';
import { POOL_MODEL } from '../../sim/pool';
import { WORKSHEET_MODEL } from '../../sim/worksheet';
import { GUIDE_STEPS, stepById, stepHref } from '../guide/steps';
import { byId, el } from '../dom';
import { installGlobalErrorHandler } from '../notice';
import { offerOffline } from '../offline';

offerOffline();
installGlobalErrorHandler();

const NAMES: Record<string, string> = {
  wallVec: 'wallVec',
  perp: 'perp',
  wallCentre: 'the centre',
  normal: 'n',
  distance: 'the distance',
  vi: 'vi',
  negVi: '−vi',
  projection: 'P',
  twoP: '2P',
  vf: 'vf',
  contacts: 'the contact point',
};
const names = (keys: readonly string[]): string => keys.map((k) => NAMES[k] ?? k).join(', ');

const setupText = (id: string): string => {
  const s = stepById(id)?.setup;
  if (!s) return '';
  if (s.page === 'pong')
    return s.demo
      ? `Pong, debugger open, the demo paused on the moment`
      : `Pong${s.physics === 'engine' ? ' on the engine' : ''}, computer vs computer, debugger open`;
  if (s.predict)
    return 'Pool: the ball about to bounce, n, P and vf hidden for the class to predict';
  if (s.toBounce) return `Pool: just after a bounce, showing ${names(s.layers)}`;
  return `Pool: the ball at rest, paused, showing ${names(s.layers)}`;
};

for (const a of document.querySelectorAll<HTMLAnchorElement>('a[data-step]')) {
  const step = stepById(a.dataset.step ?? '');
  if (step) a.href = `./${stepHref(step)}`;
}

byId('step-links').replaceChildren(
  ...GUIDE_STEPS.map((s) => {
    const href = stepHref(s);
    return el('tr', {}, [
      el('td', {}, [el('strong', { text: s.where }), el('br'), s.title]),
      el('td', { text: setupText(s.id) }),
      el('td', {}, [el('a', { text: href, attrs: { href: `./${href}` } })]),
    ]);
  }),
);

const pong = describePongModel(createPongConfig());
const engine = describePongModel(createPongConfig(), 'engine');
const models = [
  {
    title: 'Pong (hand-written)',
    shapes: pong.shapes,
    effects: pong.effects,
    not: pong.notModelled,
  },
  {
    title: 'Pong on the engine (?physics=engine)',
    shapes: engine.shapes,
    effects: [engine.method, ...engine.effects],
    not: engine.notModelled,
  },
  {
    title: 'Pool: the worksheet wall',
    shapes: WORKSHEET_MODEL.shapes,
    effects: WORKSHEET_MODEL.effects,
    not: WORKSHEET_MODEL.notModelled,
  },
  {
    title: 'Pool: the full table',
    shapes: POOL_MODEL.shapes,
    effects: POOL_MODEL.effects,
    not: POOL_MODEL.notModelled,
  },
];
byId('models').replaceChildren(
  ...models.map((m) =>
    el('section', { className: 'teacher-model' }, [
      el('h3', { text: m.title }),
      el('h4', { text: 'Shapes' }),
      el(
        'ul',
        {},
        m.shapes.map((t) => el('li', { text: t })),
      ),
      el('h4', { text: 'Modelled' }),
      el(
        'ul',
        {},
        m.effects.map((t) => el('li', { text: t })),
      ),
      el('h4', { text: 'Not modelled' }),
      el(
        'ul',
        {},
        m.not.map((t) => el('li', { text: t })),
      ),
    ]),
  ),
);
