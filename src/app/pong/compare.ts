/**
 * The side-by-side view: one serve played under both physics at once
 * (src/sim/pong/compare.ts), each on its own canvas with its trajectory, and under each the
 * counters — speed drift, missed hits, paddle hits. It runs its own fixed-step animation while
 * open; the game underneath is paused. The engine loads on demand (src/app/pong/physics.ts); if
 * it cannot, the engine side says so and the hand-written side still plays.
 */
import {
  COMPARE_SERVES,
  type CompareRun,
  type CompareServe,
  PONG_DT,
  type PongConfig,
} from '../../sim/pong';
import { createCrispCanvas } from '../../render/canvas';
import { fmt } from '../../render/overlays/draw';
import { drawCompareSide } from '../../render/pong/compareRender';
import { pongView } from '../../render/pong/pongView';
import { byId, el } from '../dom';
import { type CompareRuns, createCompareRuns } from './compareRuns';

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

/** The two canvases and their counters, drawn from the runs; says when the fields are turned. */
function createCompareDrawing(config: () => PongConfig, look: HTMLElement) {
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
  let lookText = '';
  let turned: boolean | null = null;
  return {
    resize: () => {
      for (const s of Object.values(sides)) s.crisp.resize();
    },
    /** The look-for text of a new serve; the next render writes it. */
    setLook(text: string): void {
      lookText = text;
      turned = null;
    },
    render(runs: CompareRuns): void {
      // The look-for text names walls as the game has them; a turned field needs saying so.
      const rotated = pongView(config(), sides.hand.crisp.size, 8).rotated;
      if (rotated !== turned) {
        turned = rotated;
        look.textContent = rotated ? `${lookText} ${TURNED_NOTE}` : lookText;
      }
      for (const key of ['hand', 'engine'] as const) {
        const s = sides[key];
        const run = runs[key];
        s.crisp.clear('#0a111c');
        if (run) {
          // Turned a quarter when the stage is tall (two columns on an upright phone), as the game.
          const v = pongView(run.state.config, s.crisp.size, 8);
          const font = Math.round(Math.max(13, Math.min(18, s.crisp.size.width / 40)));
          drawCompareSide(s.crisp.ctx, v, run, key === 'hand' ? 'hand-written' : 'engine', font);
        }
        s.stat.textContent = statText(run);
      }
    },
  };
}

export function attachCompare(h: CompareHooks) {
  const section = byId('compare');
  const game = byId('layout');
  const button = byId<HTMLButtonElement>('btn-compare');
  const serveSelect = byId<HTMLSelectElement>('compare-serve');
  const speedSelect = byId<HTMLSelectElement>('compare-speed');
  for (const s of COMPARE_SERVES) {
    serveSelect.append(el('option', { text: s.label, attrs: { value: s.id } }));
  }
  const drawing = createCompareDrawing(h.config, byId('compare-look'));
  const runs = createCompareRuns(h.notice);
  let open = false;
  let held = false;
  let last = 0;
  let acc = 0;
  const render = () => drawing.render(runs);
  const frame = (now: number): void => {
    if (!open) return;
    const dt = Math.min(0.1, Math.max(0, (now - last) / 1000));
    last = now;
    if (!held) {
      acc += dt * Number(speedSelect.value || 1);
      const n = Math.min(8, Math.floor(acc / PONG_DT));
      acc -= n * PONG_DT;
      if (acc > PONG_DT) acc = 0; // behind: drop time rather than pile it up
      runs.step(n);
    }
    render();
    requestAnimationFrame(frame);
  };

  /** Starts the serve under both physics (the engine may need loading first). */
  const start = async (id: CompareServe): Promise<void> => {
    serveSelect.value = id;
    drawing.setLook(
      `One serve, both physics, the same computer players. ${COMPARE_SERVES.find((s) => s.id === id)?.look ?? ''}`,
    );
    acc = 0;
    await runs.start(id, h.config());
    render();
  };

  const show = async (id: CompareServe = runs.serve): Promise<void> => {
    if (!open) {
      open = true;
      section.hidden = false;
      // One main landmark at a time: the side-by-side view is the page's main while it is open.
      game.hidden = true;
      document.body.classList.add('comparing');
      button.setAttribute('aria-pressed', 'true');
      h.opened();
      drawing.resize();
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
        runs.step(Math.max(0, Math.floor(n)));
        render();
      },
      state: () => ({ open, serve: runs.serve, held, runs: runs.summary() }),
    },
  };
}
