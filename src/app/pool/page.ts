/**
 * The pool page as one object with a lifetime: built in stages, each from parts that already
 * exist (settings, sound → scene controllers → loops → canvas, panels → pointer, keys, hook),
 * started last. Callbacks from the loops reach only listener lists (see runner.ts).
 */
import { createWorksheet } from '../../sim/worksheet';
import { rackBreak } from '../../sim/pool';
import { createSoundBank, playCues } from '../../audio';
import { type CrispCanvas, createCrispCanvas } from '../../render/canvas';
import type { WorksheetLayers } from '../../render/pool/worksheetRender';
import { stepInChunks } from '../loop';
import { attachLiveDescription } from '../liveDescription';
import { conditionNotice, showNotice } from '../notice';
import { type ParsedPoolUrl, type PoolScene, markText } from '../poolUrl';
import { prefersReducedMotion } from '../reducedMotion';
import type { ControllerDeps, SceneController } from './controller';
import { openPoolSettings } from './settings';
import { installPoolHook } from './hook';
import { type SidePanel, createSidePanel } from './sidePanel';
import { type Runner, createRunner } from './runner';
import { createTableController } from './tableController';
import { createWorksheetController } from './worksheetController';
import { type LinkWriter, copyLink, linkWriter } from './links';
import { type PageView, createPageView } from './pageView';
import { type ScenePointer, attachScenePointer } from './pagePointer';
import { drawFrame } from './pageFrame';
import { attachKeys, attachScreenButtons, createPagePanel, followSound } from './pageControls';
import type { Panel } from './panel';
import type { PoolPage } from './pageApi';

export type { PoolPage };

export type PoolPageElements = Readonly<{
  canvas: HTMLCanvasElement;
  stage: HTMLElement;
  inset: HTMLCanvasElement;
  insetStage: HTMLElement;
  gui: HTMLElement;
  behind: HTMLElement;
  tabs: Readonly<Record<PoolScene, HTMLButtonElement>>;
  projector: HTMLButtonElement;
  fullscreen: HTMLButtonElement;
  side: Parameters<typeof createSidePanel>[0];
}>;

/** The page's services: the link's and the settings' notices, the settings, sound, messages. */
function openServices(link: ParsedPoolUrl) {
  if (link.problems.length > 0) {
    showNotice(link.problems.join(' '), { kind: link.fellBack ? 'warning' : 'info' });
  }
  const settings = openPoolSettings();
  if (settings.notice) showNotice(settings.notice, { kind: 'warning' });
  const sound = createSoundBank({ muted: settings.value.muted, volume: 0.8, music: false });
  const notify = (text: string): void => void showNotice(text, { kind: 'info', timeoutMs: 2500 });
  const deps: ControllerDeps = {
    play: (cues) => playCues(sound, cues),
    notify,
    limits: { trailPoints: prefersReducedMotion() ? 40 : 240, logLines: 40, marks: 30 },
  };
  return { settings, sound, notify, deps };
}

/** The two scenes, opened from the link (the table as linked, or a fresh rack). */
function openScenes(
  link: ParsedPoolUrl,
  deps: ControllerDeps,
  maxSpeed: number,
): Readonly<
  { worksheet: ReturnType<typeof createWorksheetController> } & {
    controllers: Record<PoolScene, SceneController>;
  }
> {
  const worksheet = createWorksheetController(createWorksheet(link.spec), deps, { maxSpeed });
  const table = createTableController(
    link.table ??
      rackBreak({
        method: link.given.method ? link.spec.method : 'swept',
        substeps: link.spec.substeps,
        dt: link.tableDt,
        rules: link.rules,
      }),
    deps,
  );
  return { worksheet, controllers: { worksheet, pool: table } };
}

export function startPoolPage(doc: Document, els: PoolPageElements, link: ParsedPoolUrl): PoolPage {
  // 1. Settings, messages, sound.
  const { settings, sound, notify, deps } = openServices(link);
  // `settings.value` is replaced on every update: always read it afresh.
  const cfg = () => settings.value;
  let guideLayers: Partial<WorksheetLayers> | null = null;

  // 2. The scenes and their loops.
  const { worksheet, controllers } = openScenes(link, deps, cfg().worksheetMaxSpeed);
  const runner = createRunner(controllers, link.scene, {
    paused: link.spec.paused || link.steps > 0,
    timeScale: cfg().timeScale,
  });
  const active = (): SceneController => controllers[runner.scene];

  // 3. What the page shows: canvas, view, side panel, description, address.
  const crisp = createCrispCanvas(els.canvas, { container: els.stage });
  const inset = createCrispCanvas(els.inset, { container: els.insetStage });
  const view = createPageView(
    () => crisp.size,
    active,
    link,
    () => cfg().projector,
  );
  const side = createSidePanel(els.side);
  const live = attachLiveDescription(els.canvas);
  // The guide step shown (or, while the guide is fetched, the one the address asked for): kept
  // in the address so "Copy link" reopens it; the guide reports changes through setGuideStep.
  let guideStep: string | null = link.guide;
  const links = pageLinks(runner, active, view, () => guideStep);
  const frameParts = {
    active,
    paused: () => runner.paused,
    canvas: crisp,
    inset,
    insetStage: els.insetStage,
    view,
    layers: () => ({ ...cfg().layers, ...guideLayers, aim: cfg().aim }),
    side,
    live,
    links,
  };
  const draw = () => drawFrame({ ...frameParts, pointer });
  // A change from outside the loop (a guide step, the panel, typed values) may set a ball
  // moving in a scene whose loop sleeps at rest: wake it, then draw the change now.
  const changed = (): void => {
    runner.loop.wake();
    links.write(true);
    draw();
  };

  // 4. Pointer, panel, keys and buttons.
  const pointer = attachScenePointer(els.canvas, {
    active,
    view: () => view.view(),
    notify,
    draw,
    ended() {
      links.write(true);
      const frame = draw();
      live.now(() => frame.describe());
    },
  });
  const panel = createPagePanel(els.gui, {
    runner,
    active,
    worksheet,
    view,
    settings,
    sound,
    changed,
    draw,
    copyLink: () => copyLink(links),
  });
  followSound(sound, panel, notify);
  attachKeys(doc, pointer.control, runner);
  const applyProjector = attachScreenButtons(doc, els, {
    settings,
    canvases: [crisp, inset],
    draw,
    notify,
  });

  const { showScene, setScene } = sceneSwitch(els, {
    runner,
    active,
    view,
    inset,
    side,
    panel,
    pointer,
    changed,
  });
  runner.onFrame(draw);
  runner.onChange(() => {
    panel.sync();
    links.write(true);
  });
  runner.onBehind(conditionNotice("Can't keep up: running slower than real time."));
  crisp.onResize(draw);
  inset.onResize(draw);

  // 5. The automation hook (./hook.ts), then go.
  const hook = installPoolHook({
    loop: () => runner.loop,
    scene: () => runner.scene,
    active,
    paused: () => runner.paused,
    view: () => view.view(),
    canvas: els.canvas,
    setScene,
  });
  applyProjector();
  showScene();
  runner.start(doc);
  if (link.steps > 0)
    advanceTo(link.steps, runner, els.behind, () => {
      panel.sync();
      links.write(true);
    });
  return {
    worksheet,
    scene: () => runner.scene,
    setScene,
    get loop() {
      return runner.loop;
    },
    setLayers: (override) => void ((guideLayers = override), draw()),
    setGuideStep(id) {
      guideStep = id;
      links.write(true);
    },
    changed() {
      panel.sync();
      side.show(active());
      changed();
    },
    canvas: els.canvas,
    inset: els.inset,
    attachStudentCode: hook.attachStudent,
  };
}

/** The address as the page writes it: the scene's query, its mark, the guide step shown. */
function pageLinks(
  runner: Runner,
  active: () => SceneController,
  view: PageView,
  guideStep: () => string | null,
): LinkWriter {
  return linkWriter({
    key: () => [runner.scene, active().state, runner.paused, guideStep()],
    search: () => {
      const m = view.markFor(active());
      const step = guideStep();
      const g = step ? `&guide=${encodeURIComponent(step)}` : '';
      return active().url(runner.paused) + (m ? `&mark=${markText(m)}` : '') + g;
    },
  });
}

/** The scene tabs: showing a scene sets its label, its panels and its address, then draws. */
function sceneSwitch(
  els: PoolPageElements,
  p: Readonly<{
    runner: Runner;
    active(): SceneController;
    view: PageView;
    inset: CrispCanvas;
    side: SidePanel;
    panel: Panel;
    pointer: ScenePointer;
    changed(): void;
  }>,
): Readonly<{ showScene(): void; setScene(next: PoolScene): void }> {
  const showScene = (): void => {
    const c = p.active();
    const ws = c.scene === 'worksheet';
    for (const [name, tab] of Object.entries(els.tabs))
      tab.setAttribute('aria-pressed', String(name === c.scene));
    els.insetStage.hidden = !ws;
    els.stage.dataset.scene = c.scene;
    if (ws) p.inset.resize();
    els.canvas.setAttribute('aria-label', c.text.ariaLabel);
    if (p.view.framing === 'mark' && !p.view.markFor(c)) p.view.framing = 'scene';
    p.side.show(c);
    p.panel.sync();
    p.changed();
  };
  const setScene = (next: PoolScene): void => {
    p.pointer.cancelGesture();
    p.runner.setScene(next);
    p.active().history.clear();
    showScene();
  };
  for (const [name, tab] of Object.entries(els.tabs)) {
    tab.addEventListener('click', () => setScene(name as PoolScene));
  }
  return { showScene, setScene };
}

/** Runs a link's `steps=K` in chunks, saying how far it got; `done` when all have run. */
function advanceTo(steps: number, runner: Runner, behind: HTMLElement, done: () => void): void {
  const run = stepInChunks(runner.loop, steps, {
    onProgress: (n, total) => {
      behind.hidden = n >= total;
      behind.textContent = `Advancing to step ${n} of ${total}…`;
    },
  });
  void run.done.then(done);
}
