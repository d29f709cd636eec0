/**
 * The lab's method glossary: what each method does, in a sentence a student can read, with its
 * pseudo-code beside it (the same steps as src/physics/advance.ts, src/lab/auto.ts and the
 * engines' own documentation, written in the worksheet's terms: v = velocity, dt = time step,
 * r = radius, n = the wall's unit normal, e = restitution, 1 for a perfect bounce).
 */
import type { MethodName } from '../../lab/methods';
import { el } from '../dom';

export type GlossaryEntry = Readonly<{
  title: string;
  methods: readonly MethodName[];
  /** One or two plain sentences: what it does. */
  idea: string;
  /** When it goes wrong, in plain words. */
  catch: string;
  /** Pseudo-code lines. */
  code: readonly string[];
}>;

export const GLOSSARY: readonly GlossaryEntry[] = [
  {
    title: 'discrete (the worksheet’s way)',
    methods: ['discrete'],
    idea: 'Move the ball a whole step, then look: if it now overlaps a wall and is heading into it, bounce.',
    catch:
      'A fast ball can jump right over a thin wall between two looks (a “tunnel”), and a bounce is always found a little late.',
    code: [
      'position += v * dt',
      'for each wall:',
      '  if distance(position, wall) <= r',
      '     and v · n < 0:        # heading in',
      '    v = v - (1 + e)(v · n) n',
    ],
  },
  {
    title: 'pushout',
    methods: ['pushout'],
    idea: 'Discrete, and after a bounce also push the ball back out so it just touches the wall.',
    catch:
      'The ball no longer sinks into walls, but it still tunnels at the same speeds as discrete.',
    code: [
      'position += v * dt',
      'for each wall:',
      '  if distance(position, wall) <= r',
      '     and v · n < 0:',
      '    v = v - (1 + e)(v · n) n',
      '    position = closest point + r n',
    ],
  },
  {
    title: 'substep-2, -4, -8, -16',
    methods: ['substep-2', 'substep-4', 'substep-8', 'substep-16'],
    idea: 'Discrete, done k times per frame with a step k times shorter.',
    catch:
      'It tunnels only at about k times the speed, but it still tunnels, and costs more the bigger k is.',
    code: [
      'h = dt / k',
      'repeat k times:',
      '  position += v * h',
      '  bounce off walls as in discrete',
    ],
  },
  {
    title: 'swept (continuous, exact)',
    methods: ['swept'],
    idea: 'Before moving, work out exactly when the ball would first touch each wall; move to the earliest touch, bounce there, and carry on with the time left.',
    catch:
      'Never tunnels. Costs more when a ball bounces many times in one step (the lab stops after 256 bounces in a step).',
    code: [
      'time_left = dt',
      'repeat (at most 256 times):',
      '  t = earliest time of impact with any wall',
      '  if t > time_left:',
      '    position += v * time_left; stop',
      '  position += v * t      # exactly touching',
      '  v = v - (1 + e)(v · n) n',
      '  time_left -= t',
    ],
  },
  {
    title: 'auto',
    methods: ['auto'],
    idea: 'Cheap when nothing is near, exact when something is: a plain move if the ball cannot reach any wall this step, swept otherwise.',
    catch:
      'Exact like swept. Saves nothing where balls are always close to something (a narrow wedge, a packed rack).',
    code: [
      'gap = distance to nearest wall - r',
      'if |v| * dt < gap:',
      '  position += v * dt     # cannot touch anything',
      '  gap -= |v| * dt',
      'else:',
      '  swept step; measure gap again',
    ],
  },
  {
    title: 'matter-js (a real game engine)',
    methods: ['matter-js', 'matter-js-substep'],
    idea: 'A popular JavaScript physics engine: move, find overlaps, then push bodies apart over a few solver passes. “-substep” runs it 8 times per frame.',
    catch:
      'No continuous collision, so it tunnels like discrete; its solver also changes the energy of touching balls.',
    code: [
      'position += v * dt',
      'find overlapping pairs (broad phase grid)',
      'repeat solver iterations:',
      '  push overlapping bodies apart',
      '  adjust velocities for the bounce',
    ],
  },
  {
    title: 'planck (Box2D, a real game engine)',
    methods: ['planck', 'planck-bullet'],
    idea: 'A JavaScript port of Box2D: a solver like matter-js plus a time-of-impact pass that stops fast bodies at walls. “-bullet” also does it between moving balls.',
    catch:
      'The best engine at not tunnelling, but it is slower, and slow bounces lose energy on purpose (its “velocity threshold”).',
    code: [
      'solve contacts (like matter-js)',
      'for each fast body:',
      '  t = time of impact with static walls',
      '  move it to t, then continue the frame',
    ],
  },
  {
    title: 'Rapier (a real game engine, in Rust)',
    methods: ['rapier', 'rapier-ccd'],
    idea: 'A modern engine written in Rust and compiled to WebAssembly: soft contacts that start a little before the bodies touch, solved a few times per frame. “-ccd” turns on its continuous collision for every ball. Tick “Also run: Rapier” to download it (once).',
    catch:
      'Fast in big scenes, but its contacts are springs, not bounces: balls overlap and a perfect bounce loses energy.',
    code: [
      'predict contacts a little ahead (prediction distance)',
      'repeat 4 solver iterations:',
      '  push contacts apart like stiff springs',
      'position += v * dt',
      'with CCD: stop fast bodies at their first hit',
    ],
  },
  {
    title: 'Box2D (the original, in C++)',
    methods: ['box2d', 'box2d-bullet'],
    idea: 'Box2D itself, compiled from C++ to WebAssembly: the engine planck copies, at the speed of compiled code. “-bullet” adds continuous collision between moving balls. Tick “Also run: Box2D” to download it (once).',
    catch:
      'Like planck, plus a speed limit built in: a ball faster than 2 m per step (240 radii per second at 60 steps) is slowed down.',
    code: [
      'solve contacts: 8 velocity, 3 position iterations',
      'speed = min(speed, 2 m per step)',
      'for each fast body:',
      '  t = time of impact with static walls',
      '  move it to t, then continue the frame',
    ],
  },
];

/** The glossary as a list of definition cards, each with its pseudo-code beside it. */
export function glossaryElement(): HTMLElement {
  const list = el('div', { className: 'glossary' });
  for (const g of GLOSSARY) {
    const code = el(
      'pre',
      { className: 'pseudo', attrs: { 'aria-label': `${g.title}, pseudo-code` } },
      [el('code', { text: g.code.join('\n') })],
    );
    const words = el('div', { className: 'glossary-words' }, [
      el('h3', { text: g.title }),
      el('p', { text: g.idea }),
      el('p', { className: 'glossary-catch' }, [el('strong', { text: 'Catch: ' }), g.catch]),
    ]);
    const card = el(
      'article',
      { className: 'glossary-entry', attrs: { 'data-methods': g.methods.join(' ') } },
      [words, code],
    );
    list.append(card);
  }
  return list;
}
