/**
 * The pool page as one object with a lifetime: built in stages, each from parts that already
 * exist (settings, sound → scene controllers → loops → canvas, panels → pointer, keys, hook),
 * started last. Callbacks from the loops reach only listener lists (see runner.ts).
 */
import { aimCue, createWorksheet } from '../../sim/worksheet';
import { rackBreak } from '../../sim/pool';
import { createSoundBank, playCues } from '../../audio';
import { type View, createCrispCanvas, fitView } from '../../render/canvas';
import type { CueDrawing, WorksheetLayers } from '../../render/pool/worksheetRender';
import { attachPointer, keyBelongsToControl } from '../input';
import { stepInChunks } from '../loop';
import { attachLiveDescription } from '../liveDescription';
import { conditionNotice, showNotice } from '../notice';
import { type ParsedPoolUrl, type PoolScene, markText } from '../poolUrl';
import { prefersReducedMotion } from '../reducedMotion';
import { type SceneController, frameAround } from './controller';
import * as gestures from './gestures';
import { type Framing, createPanel } from './panel';
import { openPoolSettings } from './settings';
import { installPoolHook } from './hook';
import { createSidePanel } from './sidePanel';
import { createRunner } from './runner';
import { createTableController } from './tableController';
import { createWorksheetController } from './worksheetController';
import { copyLink, linkWriter } from './links';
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

export function startPoolPage(doc: Document, els: PoolPageElements, link: ParsedPoolUrl): PoolPage {
  // 1. Settings, messages, sound.
  if (link.problems.length > 0) {
    showNotice(link.problems.join(' '), { kind: link.fellBack ? 'warning' : 'info' });
  }
  const settings = openPoolSettings();
  if (settings.notice) showNotice(settings.notice, { kind: 'warning' });
  // `settings.value` is replaced on every update: always read it afresh.
  const cfg = () => settings.value;
  let guideLayers: Partial<WorksheetLayers> | null = null;
  const layers = () => ({ ...cfg().layers, ...guideLayers, aim: cfg().aim });
  const sound = createSoundBank({ muted: cfg().muted, volume: 0.8, music: false });
  const notify = (text: string): void => void showNotice(text, { kind: 'info', timeoutMs: 2500 });
  const limits = { trailPoints: prefersReducedMotion() ? 40 : 240, logLines: 40, marks: 30 };
  const deps = {
    play: (cues: Parameters<typeof playCues>[1]) => playCues(sound, cues),
    notify,
    limits,
  };

  // 2. The scenes.
  const worksheet = createWorksheetController(createWorksheet(link.spec), deps, {
    maxSpeed: cfg().worksheetMaxSpeed,
  });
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
  const controllers: Record<PoolScene, SceneController> = { worksheet, pool: table };

  // 3. The loops.
  const runner = createRunner(
    {
      worksheet: { dt: worksheet.dt, update: (dt) => worksheet.step(dt) },
      pool: { dt: table.dt, update: (dt) => table.step(dt) },
    },
    link.scene,
    { paused: link.spec.paused || link.steps > 0, timeScale: cfg().timeScale },
  );
  const active = (): SceneController => controllers[runner.scene];

  // 4. What the page shows: canvas, view framing, panels.
  const crisp = createCrispCanvas(els.canvas, { container: els.stage });
  const inset = createCrispCanvas(els.inset, { container: els.insetStage });
  let framing: Framing = link.mark ? 'mark' : 'scene';
  let gesture: gestures.Gesture | null = null;
  let hover: gestures.Target | null = null;
  const markFor = (c: SceneController) => (link.mark && c.scene === link.scene ? link.mark : null);
  const fontSize = (): number => {
    const base = crisp.size.width >= 1400 ? 22 : crisp.size.width >= 900 ? 18 : 15;
    return cfg().projector ? Math.round(base * 1.3) : base;
  };
  const view = (): View => {
    const c = active();
    let world = c.world();
    const r = c.radius();
    const m = markFor(c);
    const ball = m?.focus ?? c.cueBall();
    if (framing === 'mark' && m) world = frameAround(ball ? [m.at, ball] : [m.at], 6 * r, 8 * r);
    else if (framing === 'contact') {
      const p = c.lastContact();
      if (p) world = frameAround([p], 0, 4 * r);
    }
    return fitView(world, crisp.size, { yUp: true, margin: c.scene === 'worksheet' ? 24 : 12 });
  };
  const cueDrawing = (v: View): CueDrawing | null => {
    const c = active();
    const ball = c.cueBall();
    if (gesture?.kind !== 'cue' || !ball) return null;
    const aim = aimCue(ball, gesture.press, gesture.pointer, c.cue);
    return {
      ball,
      pointer: gesture.pointer,
      direction: aim.direction,
      power: aim.power,
      speed: Math.hypot(aim.velocity.x, aim.velocity.y),
      aimLength: v.toWorldLength(c.scene === 'worksheet' ? 260 : 160),
    };
  };
  const side = createSidePanel(els.side);
  const live = attachLiveDescription(els.canvas);
  // The guide step shown (or, while the guide is fetched, the one the address asked for): kept
  // in the address so "Copy link" reopens it; the guide reports changes through setGuideStep.
  let guideStep: string | null = link.guide;
  const links = linkWriter(() => {
    const c = active();
    const m = markFor(c);
    const g = guideStep ? `&guide=${encodeURIComponent(guideStep)}` : '';
    return c.url(runner.paused) + (m ? `&mark=${markText(m)}` : '') + g;
  });
  const draw = (): void => {
    const c = active();
    const v = view();
    crisp.clear('#0a111c');
    c.draw({
      ctx: crisp.ctx,
      view: v,
      size: crisp.size,
      font: fontSize(),
      layers: layers(),
      cue: cueDrawing(v),
      hover,
      dragging: gesture?.kind === 'drag' ? gesture.target : null,
      mark: markFor(c),
    });
    if (c.scene === 'worksheet') {
      inset.clear('#0a111c');
      // `data-empty`: no bounce yet, so pool.css may fold the inset to a line beside the guide.
      const empty = String(!worksheet.drawInset(inset.ctx, inset.size, layers()));
      if (els.insetStage.dataset.empty !== empty) els.insetStage.dataset.empty = empty;
    }
    side.update(c);
    live.offer(() => c.describe(runner.paused));
    links.write(false);
  };
  const panel = createPanel(els.gui, {
    scene: () => runner.scene,
    paused: () => runner.paused,
    method: () => active().method(),
    framing: () => framing,
    hasMark: () => markFor(active()) !== null,
    settings: cfg(),
    setPlaying: (on) => (on ? runner.loop.resume() : runner.loop.pause('user')),
    step: () => runner.loop.step(1),
    setTimeScale: (v) => {
      runner.setTimeScale(v);
      settings.update({ timeScale: v });
    },
    setMethod: (method, substeps) => {
      active().setMethod(method, substeps);
      links.write(true);
      draw();
    },
    setMaxSpeed: (v) => {
      worksheet.setMaxSpeed(v);
      settings.update({ worksheetMaxSpeed: v });
    },
    reset: () => {
      active().reset();
      links.write(true);
      draw();
    },
    copyLink: () => copyLink(links),
    setSound: (on) => {
      sound.setMuted(!on);
      settings.update({ muted: !on });
    },
    setFraming: (f) => {
      framing = f;
      draw();
    },
    setLayer: (key, on) => {
      if (key === 'aim') settings.update({ aim: on });
      else settings.update({ layers: { ...cfg().layers, [key]: on } });
      draw();
    },
  });
  let soundOffShown = false;
  const onSound = (): void => {
    if (sound.status === 'off' && !soundOffShown) {
      soundOffShown = true;
      notify(`Sound is off (${sound.reason ?? 'unavailable'}); everything else works.`);
    }
    panel.setSoundLabel(sound.status === 'off' ? 'sound (sound is off)' : 'sound');
  };
  sound.onStatus(onSound);
  onSound();

  const showScene = (): void => {
    const c = active();
    const ws = c.scene === 'worksheet';
    for (const [name, tab] of Object.entries(els.tabs))
      tab.setAttribute('aria-pressed', String(name === c.scene));
    els.insetStage.hidden = !ws;
    els.stage.dataset.scene = c.scene;
    if (ws) inset.resize();
    els.canvas.setAttribute('aria-label', c.ariaLabel);
    if (framing === 'mark' && !markFor(c)) framing = 'scene';
    side.show(c);
    panel.sync();
    links.write(true);
    draw();
  };
  const setScene = (next: PoolScene): void => {
    if (gesture) endGesture(gestures.cancel(gesture));
    runner.setScene(next);
    active().history.clear();
    showScene();
  };
  runner.onFrame(draw);
  runner.onChange(() => {
    panel.sync();
    links.write(true);
  });
  runner.onBehind(conditionNotice("Can't keep up: running slower than real time."));
  crisp.onResize(draw);
  inset.onResize(draw);
  for (const [name, tab] of Object.entries(els.tabs)) {
    tab.addEventListener('click', () => setScene(name as PoolScene));
  }

  // 5. Pointer and keys.
  const apply = (step: gestures.Step): void => {
    gesture = step.gesture;
    for (const e of step.effects) {
      const c = active();
      if (e.type === 'move') c.drag(e.target, e.to);
      else {
        const ball = c.cueBall();
        if (!ball) continue;
        const aim = aimCue(ball, e.press, e.pointer, c.cue);
        if (aim.pull > 0 && (aim.velocity.x !== 0 || aim.velocity.y !== 0)) c.shoot(aim.velocity);
      }
    }
  };
  const endGesture = (step: gestures.Step): void => {
    apply(step);
    active().endDrag();
    links.write(true);
    draw();
    live.now(() => active().describe(runner.paused));
  };
  const pointer = attachPointer(els.canvas, {
    down(sp, info) {
      if (info.button !== 0) return false;
      els.canvas.focus({ preventScroll: true });
      const v = view();
      const p = v.screenToWorld(sp);
      const c = active();
      const r = gestures.press(p, c.hitTest(p, v), c.cueProblem());
      if (r.refused) {
        notify(r.refused);
        return false;
      }
      apply(r);
      draw();
      return true;
    },
    move(sp) {
      apply(gestures.move(gesture, view().screenToWorld(sp)));
      draw();
    },
    up(sp) {
      endGesture(gestures.release(gesture, view().screenToWorld(sp)));
    },
    cancel() {
      endGesture(gestures.cancel(gesture));
    },
    hover(sp) {
      const v = view();
      const hit = active().hitTest(v.screenToWorld(sp), v);
      const next = hit?.target.kind === 'handle' ? hit.target : null;
      if (
        next?.kind !== hover?.kind ||
        (next?.kind === 'handle' && hover?.kind === 'handle' && next.end !== hover.end)
      ) {
        hover = next;
        els.canvas.style.cursor = hover ? 'grab' : 'crosshair';
        draw();
      }
    },
  });
  // A second button during a drag cancels it (Chromium reports a chord only through `buttons`).
  els.canvas.addEventListener('pointermove', (e) => {
    if (pointer.active && gestures.isChord(e.buttons)) pointer.cancel();
  });
  doc.addEventListener('keydown', (e) => {
    if (keyBelongsToControl(e.target, e.code)) return;
    if (e.key === 'Escape' && pointer.active) {
      pointer.cancel();
      e.preventDefault();
    } else if (e.code === 'Space') {
      runner.togglePause();
      e.preventDefault();
    } else if (e.key === '.') {
      runner.loop.step(1);
      e.preventDefault();
    }
  });
  els.projector.addEventListener('click', () => {
    settings.update({ projector: !cfg().projector });
    applyProjector();
  });
  const applyProjector = (): void => {
    doc.body.classList.toggle('projector', cfg().projector);
    els.projector.setAttribute('aria-pressed', String(cfg().projector));
    crisp.resize();
    inset.resize();
    draw();
  };
  els.fullscreen.addEventListener('click', () => {
    if (doc.fullscreenElement) void doc.exitFullscreen();
    else
      void doc.documentElement
        .requestFullscreen?.()
        .catch(() => notify('This browser refused full screen.'));
  });

  // 6. The automation hook (./hook.ts), then go.
  const hook = installPoolHook({
    loop: () => runner.loop,
    scene: () => runner.scene,
    active,
    paused: () => runner.paused,
    view,
    canvas: els.canvas,
    setScene,
  });
  applyProjector();
  showScene();
  runner.start(doc);
  if (link.steps > 0) {
    const run = stepInChunks(runner.loop, link.steps, {
      onProgress: (done, total) => {
        els.behind.hidden = done >= total;
        els.behind.textContent = `Advancing to step ${done} of ${total}…`;
      },
    });
    void run.done.then(() => {
      panel.sync();
      links.write(true);
    });
  }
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
      links.write(true);
      draw();
    },
    canvas: els.canvas,
    inset: els.inset,
    attachStudentCode: hook.attachStudent,
  };
}
