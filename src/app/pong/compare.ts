/**
 * The side-by-side view: one serve played under both physics at once
 * (src/sim/pong/compare.ts), each on its own canvas with its trajectory, and under each the
 * counters — speed drift, missed hits, paddle hits. It runs its own fixed-step animation while
 * open; the game underneath is paused. The engine loads on demand (src/app/pong/physics.ts); if
 * it cannot, the engine side says so and the hand-written side still plays.
 */
import {
  type BallMover,
  COMPARE_SERVES,
  type CompareRun,
  type CompareServe,
  PONG_DT,
  type PongConfig,
  compareStart,
  createCompareRun,
  stepCompareRun,
} from '../../sim/pong';
import { createCrispCanvas } from '../../render/canvas';
import { fmt } from '../../render/overlays/draw';
import { drawCompareSide } from '../../render/pong/compareRender';
import { pongView } from '../../render/pong/pongView';
import { byId, el } from '../dom';
import { engineMover } from './physics';

export type CompareHooks = Readonly<{
  config: () => PongConfig;
  /** The view opens (the page pauses its game). */
  opened(): void;
  closed(): void;
  notice(text: string): void;
}>;

type Side = Readonly<{
  crisp: ReturnType<typeof createCrispCanvas>;
  stat: HTMLElement;
}>;

/** The counters under one side, as text. */
export function statText(run: CompareRun | null): string {
  if (run === null) return 'engine not loaded';
  const end = run.done ? ` · ended after ${run.steps} steps` : '';
  return `speed drift ${fmt(run.speedDrift, 3)} units/s · missed hits ${run.missedHits} · paddle hits ${run.paddleHits}${end}`;
}

/**
 * Said under the serve's text when the fields are turned (pongView turns a field a quarter on a
 * tall stage: world +y goes to the screen's left, world +x up).
 */
export const TURNED_NOTE =
  'Here each field is turned a quarter to fit: the top wall is on the left, the left player at the bottom.';

export function attachCompare(h: CompareHooks) {
  const section = byId('compare');
  const game = byId('layout');
  const button = byId<HTMLButtonElement>('btn-compare');
  const serveSelect = byId<HTMLSelectElement>('compare-serve');
  const speedSelect = byId<HTMLSelectElement>('compare-speed');
  const look = byId('compare-look');
  for (const s of COMPARE_SERVES) {
    serveSelect.append(el('option', { text: s.label, attrs: { value: s.id } }));
  }
  const side = (id: string, stat: string): Side => {
    const canvas = byId<HTMLCanvasElement>(id);
    return {
      crisp: createCrispCanvas(canvas, { container: canvas.parentElement! }),
      stat: byId(stat),
    };
  };
  const sides = {
    hand: side('compare-hand', 'compare-stat-hand'),
    engine: side('compare-engine', 'compare-stat-engine'),
  };
  let open = false;
  let held = false;
  let hand: CompareRun | null = null;
  let engine: CompareRun | null = null;
  let mover: BallMover | null = null;
  let serve: CompareServe = 'shallow';
  let last = 0;
  let acc = 0;
  let ticket = 0;

  let lookText = '';
  let turned: boolean | null = null;
  const render = (): void => {
    // The look-for text names walls as the game has them; a turned field needs saying so.
    const rotated = pongView(h.config(), sides.hand.crisp.size, 8).rotated;
    if (rotated !== turned) {
      turned = rotated;
      look.textContent = rotated ? `${lookText} ${TURNED_NOTE}` : lookText;
    }
    for (const [key, run] of [
      ['hand', hand],
      ['engine', engine],
    ] as const) {
      const s = sides[key];
      s.crisp.clear('#0a111c');
      if (run) {
        // Turned a quarter when the stage is tall (two columns on an upright phone), as the game.
        const v = pongView(run.state.config, s.crisp.size, 8);
        const font = Math.round(Math.max(13, Math.min(18, s.crisp.size.width / 40)));
        drawCompareSide(s.crisp.ctx, v, run, key === 'hand' ? 'hand-written' : 'engine', font);
      }
      s.stat.textContent = statText(key === 'hand' ? hand : engine);
    }
  };
  const step = (n: number): void => {
    for (let k = 0; k < n; k++) {
      if (hand) hand = stepCompareRun(hand, PONG_DT);
      if (engine && mover) engine = stepCompareRun(engine, PONG_DT, { mover });
    }
  };
  const frame = (now: number): void => {
    if (!open) return;
    const dt = Math.min(0.1, Math.max(0, (now - last) / 1000));
    last = now;
    if (!held) {
      acc += dt * Number(speedSelect.value || 1);
      const n = Math.min(8, Math.floor(acc / PONG_DT));
      acc -= n * PONG_DT;
      if (acc > PONG_DT) acc = 0; // behind: drop time rather than pile it up
      step(n);
    }
    render();
    requestAnimationFrame(frame);
  };

  /** Starts the serve under both physics (the engine may need loading first). */
  const start = async (id: CompareServe): Promise<void> => {
    const mine = ++ticket;
    serve = id;
    serveSelect.value = id;
    lookText = `One serve, both physics, the same computer players. ${COMPARE_SERVES.find((s) => s.id === id)?.look ?? ''}`;
    turned = null; // the next render writes the text, with the note if the fields are turned
    const st = compareStart(id, h.config());
    hand = createCompareRun(st.state);
    engine = null;
    mover = null;
    acc = 0;
    try {
      const m = await engineMover(st.engine);
      if (mine !== ticket) return;
      mover = m;
      engine = createCompareRun(st.state);
    } catch (e) {
      h.notice(
        `The physics engine (planck.js) could not load (${e instanceof Error ? e.message : String(e)}); only the hand-written side runs.`,
      );
    }
    render();
  };

  const show = async (id: CompareServe = serve): Promise<void> => {
    if (!open) {
      open = true;
      section.hidden = false;
      // One main landmark at a time: the side-by-side view is the page's main while it is open.
      game.hidden = true;
      document.body.classList.add('comparing');
      button.setAttribute('aria-pressed', 'true');
      h.opened();
      for (const s of Object.values(sides)) s.crisp.resize();
      last = performance.now();
      requestAnimationFrame(frame);
    }
    await start(id);
  };
  const hide = (): void => {
    if (!open) return;
    open = false;
    section.hidden = true;
    game.hidden = false;
    document.body.classList.remove('comparing');
    button.setAttribute('aria-pressed', 'false');
    h.closed();
  };

  button.addEventListener('click', () => (open ? hide() : void show()));
  serveSelect.addEventListener('change', () => void show(serveSelect.value as CompareServe));
  byId('compare-replay').addEventListener('click', () => void show());
  byId('compare-close').addEventListener('click', hide);

  return {
    get open(): boolean {
      return open;
    },
    show,
    hide,
    /** For tests and the console: hold still, step n, and read both runs. */
    automation: {
      open: (id: CompareServe = 'shallow') => {
        if (!COMPARE_SERVES.some((s) => s.id === id))
          throw new RangeError(
            `compare.open(serve): one of ${COMPARE_SERVES.map((s) => s.id).join(', ')}`,
          );
        return show(id);
      },
      close: hide,
      hold: (on = true) => {
        held = on;
      },
      step: (n = 1) => {
        step(Math.max(0, Math.floor(n)));
        render();
      },
      state: () => ({
        open,
        serve,
        held,
        runs: [hand, engine].map((run, i) =>
          run
            ? {
                physics: i === 0 ? 'hand-written' : 'engine',
                ball: run.state.ball,
                score: run.state.score,
                steps: run.steps,
                done: run.done,
                speedDrift: run.speedDrift,
                missedHits: run.missedHits,
                paddleHits: run.paddleHits,
                pathPoints: run.path.length,
              }
            : null,
        ),
      }),
    },
  };
}
