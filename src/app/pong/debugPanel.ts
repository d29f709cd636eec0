/**
 * The debugger's side panel (key D): the classic-bug switches and "Show me" demos (lil-gui), the
 * live numbers, what goes wrong and the model. It holds no game state: it calls `actions` and
 * draws what `sync` is given.
 */
import GUI from 'lil-gui';
import {
  BUG_INFO,
  BUG_NAMES,
  type BugName,
  ENGINE_DEMO_INFO,
  ENGINE_DEMO_NAMES,
  type EngineDemoName,
  NO_BUGS,
  type PongBugs,
  type PongState,
} from '../../sim/pong';
import { el } from '../dom';
import { bugRows, engineRows, modelSections, numberRows } from './debugRows';
import type { Physics } from './session';

export type DebugActions = Readonly<{
  setBugs(bugs: PongBugs): void;
  showDemo(name: BugName): void;
  showEngineDemo(name: EngineDemoName): void;
  fastBall(): void;
  allOff(): void;
  step(): void;
  setTimeScale(scale: number): void;
}>;

export type DebugParts = Readonly<{
  guiHost: HTMLElement;
  bugList: HTMLElement;
  model: HTMLElement;
  numbers: HTMLElement;
}>;

export type DebugPanel = Readonly<{
  /** Redraws the lists and switches for these bugs, demo and game. */
  sync(
    game: PongState,
    bugs: PongBugs,
    demoWatch: string | null,
    paused: boolean,
    physics?: Physics,
  ): void;
  /** Redraws the live numbers only (cheap; the page calls it a few times a second). */
  numbers(game: PongState, bugs: PongBugs, paused: boolean): void;
}>;

export function createDebugPanel(parts: DebugParts, actions: DebugActions): DebugPanel {
  const gui = new GUI({ container: parts.guiHost, title: 'Classic bugs (worksheet Part 2, Q3)' });
  const model: Record<BugName, boolean> = { ...NO_BUGS };
  for (const name of BUG_NAMES) {
    gui
      .add(model, name)
      .name(BUG_INFO[name].label)
      .onChange(() => actions.setBugs({ ...model }));
  }
  const tools = {
    showCheckBeforeMove: () => actions.showDemo('checkBeforeMove'),
    showNoApproachCheck: () => actions.showDemo('noApproachCheck'),
    showNoPositionCorrection: () => actions.showDemo('noPositionCorrection'),
    showDiscreteStep: () => actions.showDemo('discreteStep'),
    fastBall: () => actions.fastBall(),
    allOff: () => actions.allOff(),
    slowMotion: 1,
    step: () => actions.step(),
  };
  const show = gui.addFolder('Show me (loads a moment and pauses; Resume brings your game back)');
  show.add(tools, 'showCheckBeforeMove').name('Check, then move');
  show.add(tools, 'showNoApproachCheck').name('No approach check');
  show.add(tools, 'showNoPositionCorrection').name('No position correction');
  show.add(tools, 'showDiscreteStep').name('Discrete step, fast ball');
  const engineShow = gui.addFolder('Engine: show me (Box2D via planck.js)');
  const engineTools = Object.fromEntries(
    ENGINE_DEMO_NAMES.map((name) => [name, () => actions.showEngineDemo(name)]),
  );
  for (const name of ENGINE_DEMO_NAMES) {
    engineShow.add(engineTools, name).name(ENGINE_DEMO_INFO[name].label);
  }
  const folder = gui.addFolder('Tools');
  folder.add(tools, 'fastBall').name('Fast ball (150 units/s)');
  folder
    .add(tools, 'slowMotion', { '1×': 1, '¼×': 0.25, '1/16×': 0.0625 })
    .name('Speed')
    .onChange((v: number) => actions.setTimeScale(v));
  folder.add(tools, 'step').name('Step one (.)');
  folder.add(tools, 'allOff').name('All bugs off');

  const numbers = (game: PongState, bugs: PongBugs, paused: boolean): void => {
    parts.numbers.replaceChildren(
      ...numberRows(game, bugs, paused).flatMap(([k, v]) => [
        el('dt', { text: k }),
        el('dd', { text: v }),
      ]),
    );
  };

  return {
    sync(game, bugs, demoWatch, paused, physics = 'hand-written') {
      Object.assign(model, bugs);
      for (const c of gui.controllersRecursive()) c.updateDisplay();
      parts.bugList.replaceChildren(
        ...bugRows(bugs).map((r) =>
          el('li', { className: r.on ? 'on' : '' }, [el('strong', { text: r.title }), r.why]),
        ),
        ...(physics === 'engine'
          ? engineRows().map((r) =>
              el('li', { className: 'engine' }, [el('strong', { text: r.title }), r.why]),
            )
          : []),
        ...(demoWatch ? [el('p', { text: demoWatch })] : []),
      );
      parts.model.replaceChildren(
        ...modelSections(game, physics).flatMap(([title, items]) => [
          el('strong', { text: title }),
          el(
            'ul',
            {},
            items.map((t) => el('li', { text: t })),
          ),
        ]),
      );
      numbers(game, bugs, paused);
    },
    numbers,
  };
}
