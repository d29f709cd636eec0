/**
 * The pool page's controls outside the canvas: the debugger panel's actions (./panel.ts), the
 * keys (Space, ".", Esc), the projector and full-screen buttons, and the sound's status line.
 * Each takes the parts it acts on; none holds scene state.
 */
import type { SoundBank } from '../../audio';
import type { CrispCanvas } from '../../render/canvas';
import { type PointerControl, keyBelongsToControl } from '../input';
import type { Settings } from '../settings';
import type { SceneController } from './controller';
import { type Panel, createPanel } from './panel';
import type { PageView } from './pageView';
import type { Runner } from './runner';
import type { PoolSettings } from './settings';
import type { WorksheetController } from './worksheetController';

type SettingsStore = Settings<PoolSettings>;

export type PanelParts = Readonly<{
  runner: Runner;
  active(): SceneController;
  worksheet: WorksheetController;
  view: PageView;
  settings: SettingsStore;
  sound: SoundBank;
  /** The scene changed for good: write the address now and redraw. */
  changed(): void;
  draw(): void;
  copyLink(): void;
}>;

/** The debugger panel, wired to the page. */
export function createPagePanel(container: HTMLElement, p: PanelParts): Panel {
  const { runner, settings } = p;
  return createPanel(container, {
    scene: () => runner.scene,
    paused: () => runner.paused,
    method: () => p.active().method(),
    framing: () => p.view.framing,
    hasMark: () => p.view.markFor(p.active()) !== null,
    settings: settings.value,
    setPlaying: (on) => (on ? runner.loop.resume() : runner.loop.pause('user')),
    step: () => runner.loop.step(1),
    setTimeScale: (v) => {
      runner.setTimeScale(v);
      settings.update({ timeScale: v });
    },
    setMethod: (method, substeps) => {
      p.active().setMethod(method, substeps);
      p.changed();
    },
    setMaxSpeed: (v) => {
      p.worksheet.setMaxSpeed(v);
      settings.update({ worksheetMaxSpeed: v });
    },
    reset: () => {
      p.active().reset();
      p.changed();
    },
    copyLink: p.copyLink,
    setSound: (on) => {
      p.sound.setMuted(!on);
      settings.update({ muted: !on });
    },
    setFraming: (f) => {
      p.view.framing = f;
      p.draw();
    },
    setLayer: (key, on) => {
      if (key === 'aim') settings.update({ aim: on });
      else settings.update({ layers: { ...settings.value.layers, [key]: on } });
      p.draw();
    },
  });
}

/** Says once that sound is off (and why), and keeps the panel's sound row named for it. */
export function followSound(sound: SoundBank, panel: Panel, notify: (text: string) => void): void {
  let offShown = false;
  const onStatus = (): void => {
    if (sound.status === 'off' && !offShown) {
      offShown = true;
      notify(`Sound is off (${sound.reason ?? 'unavailable'}); everything else works.`);
    }
    panel.setSoundLabel(sound.status === 'off' ? 'sound (sound is off)' : 'sound');
  };
  sound.onStatus(onStatus);
  onStatus();
}

/** Space pauses, "." steps, Esc cancels a drag; keys that belong to a focused control do not. */
export function attachKeys(doc: Document, pointer: PointerControl, runner: Runner): void {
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
}

/**
 * The projector button (larger text, saved) and the full-screen button. Returns the function
 * that applies the saved projector choice (the page calls it once at the start).
 */
export function attachScreenButtons(
  doc: Document,
  buttons: Readonly<{ projector: HTMLButtonElement; fullscreen: HTMLButtonElement }>,
  p: Readonly<{
    settings: SettingsStore;
    canvases: readonly CrispCanvas[];
    draw(): void;
    notify(text: string): void;
  }>,
): () => void {
  const applyProjector = (): void => {
    const on = p.settings.value.projector;
    doc.body.classList.toggle('projector', on);
    buttons.projector.setAttribute('aria-pressed', String(on));
    for (const c of p.canvases) c.resize();
    p.draw();
  };
  buttons.projector.addEventListener('click', () => {
    p.settings.update({ projector: !p.settings.value.projector });
    applyProjector();
  });
  buttons.fullscreen.addEventListener('click', () => {
    if (doc.fullscreenElement) void doc.exitFullscreen();
    else
      void doc.documentElement
        .requestFullscreen?.()
        .catch(() => p.notify('This browser refused full screen.'));
  });
  return applyProjector;
}
