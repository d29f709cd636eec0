/**
 * The debugger panel (lil-gui): play, step, slow motion, method, substeps, cue speed, reset,
 * copy link, sound, view framing and the overlay switches. It holds no scene state: it reads the
 * page through `PanelHost` and is told to `sync` whenever the page changed.
 */
import GUI, { type Controller } from 'lil-gui';
import type { Method } from '../../physics';
import type { WorksheetLayers } from '../../render/pool/worksheetRender';
import type { PoolScene } from '../poolUrl';
import type { PoolSettings } from './settings';

export type Framing = 'scene' | 'mark' | 'contact';

export type PanelHost = Readonly<{
  scene(): PoolScene;
  paused(): boolean;
  method(): Readonly<{ method: Method; substeps: number }>;
  framing(): Framing;
  hasMark(): boolean;
  settings: Readonly<PoolSettings>;
  setPlaying(playing: boolean): void;
  step(): void;
  setTimeScale(scale: number): void;
  setMethod(method: Method, substeps: number): void;
  setMaxSpeed(speed: number): void;
  reset(): void;
  copyLink(): void;
  setSound(on: boolean): void;
  setFraming(f: Framing): void;
  setLayer(key: keyof WorksheetLayers | 'aim', on: boolean): void;
}>;

export type Panel = {
  /** Reads everything shown back from the host (after a pause, a scene switch, a key). */
  sync(): void;
  /** The sound row's name, e.g. "sound (sound is off)". */
  setSoundLabel(text: string): void;
};

const LAYER_NAMES: Record<keyof WorksheetLayers, string> = {
  wallVec: 'wallVec (b − a)',
  perp: 'perp = Perpendicular(wallVec)',
  wallCentre: 'wall centre',
  normal: 'normalVec n',
  distance: 'distance vs radius',
  vi: 'vi',
  negVi: '−vi',
  projection: 'P = proj(−vi, n)',
  twoP: '2P (tip to tail)',
  vf: 'vf = vi + 2P',
  trails: 'trails',
  contacts: 'contact points + normals',
  capsule: 'swept capsule (last step)',
};

const WORKSHEET_ONLY = new Set<keyof WorksheetLayers>([
  'wallVec',
  'perp',
  'wallCentre',
  'normal',
  'distance',
  'vi',
  'negVi',
  'projection',
  'twoP',
  'vf',
]);

export function createPanel(container: HTMLElement, host: PanelHost): Panel {
  const s = host.settings;
  const m = host.method();
  const controls = {
    playing: !host.paused(),
    step: () => host.step(),
    speed: s.timeScale,
    method: m.method,
    substeps: m.substeps,
    maxSpeed: s.worksheetMaxSpeed,
    reset: () => host.reset(),
    copyLink: () => host.copyLink(),
    sound: !s.muted,
    framing: host.framing(),
  };
  const layers: Record<keyof WorksheetLayers | 'aim', boolean> = { ...s.layers, aim: s.aim };

  const gui = new GUI({ container, title: 'Debugger' });
  gui
    .add(controls, 'playing')
    .name('play (Space)')
    .onChange((v: boolean) => host.setPlaying(v));
  gui.add(controls, 'step').name('step one fixed step (.)');
  gui
    .add(controls, 'speed', { '1×': 1, '¼×': 0.25, '1/16×': 0.0625 })
    .name('slow motion')
    .onChange((v: number) => host.setTimeScale(v));
  gui
    .add(controls, 'method', ['discrete', 'pushout', 'substep', 'swept'])
    .name('method')
    .onChange(() => host.setMethod(controls.method, controls.substeps));
  gui
    .add(controls, 'substeps', 1, 16, 1)
    .name('substeps')
    .onChange(() => host.setMethod(controls.method, controls.substeps));
  const speedCtrl = gui
    .add(controls, 'maxSpeed', 5, 400, 5)
    .name('cue max speed')
    .onChange((v: number) => host.setMaxSpeed(v));
  const resetCtrl = gui.add(controls, 'reset').name('reset ball');
  const framingCtrl = gui
    .add(controls, 'framing', {
      'whole scene': 'scene',
      'last contact (zoom)': 'contact',
      'the marked failure': 'mark',
    })
    .name('view')
    .onChange((v: Framing) => host.setFraming(v));
  gui.add(controls, 'copyLink').name('copy link to this scene');
  const soundCtrl: Controller = gui
    .add(controls, 'sound')
    .name('sound')
    .onChange((on: boolean) => host.setSound(on));

  const folder = gui.addFolder('Overlays');
  const layerCtrls: Array<[keyof WorksheetLayers | 'aim', Controller]> = [];
  for (const key of Object.keys(LAYER_NAMES) as Array<keyof WorksheetLayers>) {
    layerCtrls.push([
      key,
      folder
        .add(layers, key)
        .name(LAYER_NAMES[key])
        .onChange((on: boolean) => host.setLayer(key, on)),
    ]);
  }
  layerCtrls.push([
    'aim',
    folder
      .add(layers, 'aim')
      .name('ghost-ball aim line')
      .onChange((on: boolean) => host.setLayer('aim', on)),
  ]);

  const panel: Panel = {
    sync() {
      const ws = host.scene() === 'worksheet';
      const now = host.method();
      controls.playing = !host.paused();
      controls.method = now.method;
      controls.substeps = now.substeps;
      controls.framing = host.framing();
      speedCtrl.show(ws);
      resetCtrl.name(ws ? 'reset ball' : 're-rack');
      const options: Record<string, Framing> = {
        'whole scene': 'scene',
        'last contact (zoom)': 'contact',
      };
      if (host.hasMark()) options['the marked failure'] = 'mark';
      framingCtrl
        .options(options)
        .name('view')
        .onChange((v: Framing) => host.setFraming(v));
      for (const [key, c] of layerCtrls) {
        c.show(key === 'aim' ? !ws : ws || !WORKSHEET_ONLY.has(key));
      }
      gui.controllersRecursive().forEach((c) => c.updateDisplay());
    },
    setSoundLabel(text) {
      soundCtrl.name(text);
    },
  };
  return panel;
}
