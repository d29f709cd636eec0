/**
 * pool.html: wiring only. The worksheet scene (src/sim/worksheet) and the table (src/sim/pool)
 * hold the rules; src/render/pool and src/render/overlays draw; this file connects the loop,
 * the pointer, the debugger panel (lil-gui), the URL, saved settings and `window.ricochet`.
 */
import GUI, { type Controller } from 'lil-gui';
import {
  type SoundCue,
  createSoundBank,
  impactToPlayOptions,
  panForPosition,
  playCues,
  poolEventSound,
} from '../../audio';
import type { Method, Vec2 } from '../../physics';
import { aimPreview } from '../../sim/pool/aim';
import { POOL_MODEL, POOL_PHYSICS } from '../../sim/pool/model';
import {
  type PoolEvent,
  type TableState,
  applyPoolAction,
  isSettled,
  kineticEnergy,
  rackBreak,
  stepTable,
} from '../../sim/pool';
import { poolSnapshot } from '../snapshots/pool';
import { aimCue, type CueSettings } from '../../sim/worksheet/cue';
import { type SceneModel, WORKSHEET_MODEL } from '../../sim/worksheet/model';
import {
  type WorksheetEvent,
  type WorksheetState,
  applyWorksheetAction,
  createWorksheet,
  stepWorksheet,
  worksheetOverlay,
  worksheetSnapshot,
  worksheetSpecOf,
} from '../../sim/worksheet/worksheetScene';
import { type View, createCrispCanvas, fitView } from '../../render/canvas';
import { fmt, fmtVec } from '../../render/overlays/draw';
import type { ContactMark } from '../../render/overlays/layers';
import { drawTable } from '../../render/pool/tableRender';
import {
  ALL_WORKSHEET_LAYERS,
  type CueDrawing,
  type WorksheetLayers,
  drawBounceInset,
  drawWorksheet,
  worksheetBounceData,
} from '../../render/pool/worksheetRender';
import { type HookPoint, type RicochetHook, installRicochet } from '../automation';
import { type Grab, attachPointer, dragTo, startGrab } from '../input';
import { type Loop, TIME_SCALES, createLoop, pauseWhenHidden } from '../loop';
import { installGlobalErrorHandler, showNotice } from '../notice';
import { encodeWorksheetUrl, parseWorksheetUrl, type PoolScene } from '../poolUrl';
import { prefersReducedMotion } from '../reducedMotion';
import { loadSettings, saveSettings, settingsKey } from '../storage';

installGlobalErrorHandler();

// ---------------------------------------------------------------------------------------------
// Saved settings (versioned, validated; corrupt data → defaults with a notice)

type Settings = {
  muted: boolean;
  layers: WorksheetLayers;
  aim: boolean;
  timeScale: number;
  worksheetMaxSpeed: number;
};

const SETTINGS_VERSION = 1;
const SETTINGS_KEY = settingsKey('pool');
const DEFAULT_SETTINGS: Settings = {
  muted: false,
  layers: { ...ALL_WORKSHEET_LAYERS },
  aim: true,
  timeScale: 1,
  worksheetMaxSpeed: 20,
};

function validateSettings(raw: unknown): Settings | undefined {
  if (typeof raw !== 'object' || raw === null) return undefined;
  const r = raw as Record<string, unknown>;
  const layers = r.layers as Record<string, unknown> | undefined;
  if (typeof layers !== 'object' || layers === null) return undefined;
  const out: Record<string, boolean> = {};
  for (const k of Object.keys(ALL_WORKSHEET_LAYERS)) {
    if (typeof layers[k] !== 'boolean') return undefined;
    out[k] = layers[k] as boolean;
  }
  const ts = r.timeScale;
  const ms = r.worksheetMaxSpeed;
  if (typeof r.aim !== 'boolean') return undefined;
  if (typeof ts !== 'number' || !(TIME_SCALES as readonly number[]).includes(ts)) return undefined;
  if (typeof ms !== 'number' || !Number.isFinite(ms) || ms < 1 || ms > 500) return undefined;
  if (r.muted !== undefined && typeof r.muted !== 'boolean') return undefined;
  return {
    muted: r.muted === true,
    layers: out as WorksheetLayers,
    aim: r.aim,
    timeScale: ts,
    worksheetMaxSpeed: ms,
  };
}

const loaded = loadSettings(SETTINGS_KEY, SETTINGS_VERSION, validateSettings, DEFAULT_SETTINGS);
if (loaded.notice) showNotice(loaded.notice, { kind: 'warning' });
const settings: Settings = structuredClone(loaded.value);
function persist(): void {
  const result = saveSettings(SETTINGS_KEY, SETTINGS_VERSION, settings);
  if (result.notice) showNotice(result.notice, { kind: 'warning' });
}

// ---------------------------------------------------------------------------------------------
// Scene state, from the URL

const parsed = parseWorksheetUrl(location.search);
if (parsed.problems.length > 0) {
  showNotice(parsed.problems.join(' '), { kind: parsed.fellBack ? 'warning' : 'info' });
}

let worksheet: WorksheetState = createWorksheet(parsed.spec);
let table: TableState = rackBreak({
  method: parsed.given.method ? parsed.spec.method : 'swept',
  substeps: parsed.spec.substeps,
  ...(parsed.scene === 'pool' && parsed.given.dt ? { dt: parsed.spec.dt } : {}),
});
let scene: PoolScene = parsed.scene;

const reduceMotion = prefersReducedMotion();
const TRAIL_POINTS = reduceMotion ? 40 : 240;
const LOG_LINES = 40;

/** Recent positions per ball id (worksheet uses id 0). */
let trails = new Map<number, Vec2[]>();
/** Recent contacts for the contact-point layer, with the scene time they happened. */
let marks: Array<{ point: Vec2; normal: Vec2; time: number }> = [];
const logItems: Array<{ text: string; energy: boolean }> = [];

const wsCue: { -readonly [K in keyof CueSettings]: CueSettings[K] } = {
  speedPerUnit: 3,
  maxSpeed: settings.worksheetMaxSpeed,
};
const poolCue: CueSettings = { speedPerUnit: 14, maxSpeed: POOL_PHYSICS.maxCueSpeed };

// ---------------------------------------------------------------------------------------------
// DOM

function byId<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`pool.html is missing #${id}`);
  return el as T;
}

const canvas = byId<HTMLCanvasElement>('canvas');
const crisp = createCrispCanvas(canvas, { container: byId('stage') });
const insetStage = byId('inset-stage');
const inset = createCrispCanvas(byId<HTMLCanvasElement>('inset'), { container: insetStage });
const statusEl = byId('status');
const numbersEl = byId('numbers');
const logEl = byId('log');
const modelEl = byId('model');
const helpEl = byId('help');
const tabWs = byId<HTMLButtonElement>('tab-worksheet');
const tabPool = byId<HTMLButtonElement>('tab-pool');

function fontSize(): number {
  return crisp.size.width >= 1400 ? 22 : crisp.size.width >= 900 ? 18 : 15;
}

function currentView(): View {
  if (scene === 'worksheet') {
    return fitView(worksheet.table, crisp.size, { yUp: true, margin: 24 });
  }
  const hx = table.table.dimensions.length / 2;
  const hy = table.table.dimensions.width / 2;
  const m = 0.17;
  return fitView(
    { min: { x: -hx - m, y: -hy - m - 0.12 }, max: { x: hx + m, y: hy + m + 0.04 } },
    crisp.size,
    { yUp: true, margin: 12 },
  );
}

// ---------------------------------------------------------------------------------------------
// Sound: scene events → sounds; a sound that fails never stops the page, and it says so

const sound = createSoundBank({ muted: settings.muted, volume: 0.8, music: false });
let soundCtrl: Controller | null = null;
let soundOffShown = false;
function onSoundStatus(): void {
  if (sound.status === 'off' && !soundOffShown) {
    soundOffShown = true;
    showNotice(`Sound is off (${sound.reason ?? 'unavailable'}); everything else works.`, {
      kind: 'info',
    });
  }
  soundCtrl?.name(sound.status === 'off' ? 'sound (sound is off)' : 'sound');
}
sound.onStatus(onSoundStatus);

/** The worksheet's sounds: the cue on a shot, a cushion knock on each wall contact. */
function worksheetSound(e: WorksheetEvent): SoundCue | null {
  if (e.type === 'shot') {
    return {
      name: 'cue',
      options: impactToPlayOptions(Math.hypot(e.velocity.x, e.velocity.y), 20),
    };
  }
  if (e.type !== 'contact') return null;
  const t = worksheet.table;
  return {
    name: 'cushion',
    options: {
      ...impactToPlayOptions(e.speedIn, 20),
      pan: panForPosition(e.point.x, t.min.x, t.max.x),
    },
  };
}

// ---------------------------------------------------------------------------------------------
// Events → trails, contact marks, log

function pushTrail(id: number, p: Vec2): void {
  let t = trails.get(id);
  if (!t) {
    t = [];
    trails.set(id, t);
  }
  const last = t[t.length - 1];
  if (last && last.x === p.x && last.y === p.y) return;
  t.push(p);
  if (t.length > TRAIL_POINTS) t.splice(0, t.length - TRAIL_POINTS);
}

function log(text: string, energy = false): void {
  logItems.push({ text, energy });
  if (logItems.length > LOG_LINES) logItems.splice(0, logItems.length - LOG_LINES);
  logDirty = true;
}

function onWorksheetEvents(events: readonly WorksheetEvent[]): void {
  playCues(sound, events.map(worksheetSound));
  for (const e of events) {
    if (e.type === 'contact') {
      marks.push({ point: e.point, normal: e.normal, time: e.time });
      log(
        `t ${fmt(e.time, 3)} s · wall ${e.wallIndex} · n ${fmtVec(e.normal)} · in ${fmt(e.speedIn)} → out ${fmt(e.speedOut)} · e ${fmt(e.restitution)}${e.addsEnergy ? ' · ⚠ adds energy' : ''}`,
        e.addsEnergy,
      );
    } else if (e.type === 'reset') {
      trails = new Map();
      log(e.reason);
    } else if (e.type === 'refused') {
      showNotice(e.reason, { kind: 'info', timeoutMs: 2500 });
    }
  }
  if (marks.length > 30) marks = marks.slice(-30);
}

function onPoolEvents(events: readonly PoolEvent[]): void {
  const hx = table.table.dimensions.length / 2;
  playCues(
    sound,
    events.map((e) => poolEventSound(e, { minX: -hx, maxX: hx, refSpeed: 6 })),
  );
  for (const e of events) {
    if (e.type === 'contact') {
      marks.push({ point: e.point, normal: e.normal, time: e.time });
      const other = e.kind === 'ball' ? `ball ${e.b}` : `cushion ${e.b}`;
      log(
        `t ${fmt(e.time, 3)} s · ball ${e.a}–${other} · n ${fmtVec(e.normal)} · in ${fmt(e.speedIn)} → out ${fmt(e.speedOut)} · e ${fmt(e.restitution)}${e.addsEnergy ? ' · ⚠ adds energy' : ''}`,
        e.addsEnergy,
      );
    } else if (e.type === 'pocket') {
      log(
        `t ${fmt(e.time, 3)} s · ball ${e.id} potted (${table.table.pockets[e.pocket]?.name ?? 'pocket'})`,
      );
      trails.delete(e.id);
    } else if (e.type === 'escape') {
      log(`t ${fmt(e.time, 3)} s · ball ${e.id} ESCAPED through a cushion (${table.method})`, true);
    } else if (e.type === 'settled') {
      log(e.scratch ? 'scratch: ball in hand' : `settled · potted ${e.pottedThisShot} this shot`);
    } else if (e.type === 'capped') {
      log(`t ${fmt(e.time, 3)} s · too many impacts in one step: balls waited`, true);
    } else if (e.type === 'refused') {
      showNotice(e.reason, { kind: 'info', timeoutMs: 2500 });
    }
  }
  if (marks.length > 60) marks = marks.slice(-60);
}

// ---------------------------------------------------------------------------------------------
// Loops (one per scene: each has its own fixed dt)

function updateWorksheet(dt: number): void {
  const r = stepWorksheet(worksheet, dt);
  worksheet = r.state;
  onWorksheetEvents(r.events);
  if (worksheet.ball.velocity.x !== 0 || worksheet.ball.velocity.y !== 0) {
    pushTrail(0, worksheet.ball.position);
  }
}

function updateTable(dt: number): void {
  const r = stepTable(table, dt);
  table = r.state;
  onPoolEvents(r.events);
  for (const b of table.balls) {
    if (!b.pocketed && (b.velocity.x !== 0 || b.velocity.y !== 0)) pushTrail(b.id, b.position);
  }
}

const onPausedChange = (): void => {
  controls.playing = !activeLoop().paused;
  playCtrl?.updateDisplay();
};

const behindEl = byId('behind');
const onBehind = (behind: boolean): void => {
  behindEl.hidden = !behind;
};
const loops: Record<PoolScene, Loop> = {
  worksheet: createLoop({
    dt: worksheet.dt,
    update: updateWorksheet,
    render,
    onPausedChange,
    onBehind,
  }),
  pool: createLoop({ dt: table.dt, update: updateTable, render, onPausedChange, onBehind }),
};
for (const l of Object.values(loops)) l.timeScale = settings.timeScale;
function activeLoop(): Loop {
  return loops[scene];
}

// ---------------------------------------------------------------------------------------------
// Pointer: drag a ball, drag a wall end, or cue (DESIGN.md "Pointer in the pool scenes")

type Gesture =
  | { kind: 'ball'; id: number; grab: Grab; start: Vec2 }
  | { kind: 'handle'; end: 'a' | 'b'; grab: Grab; start: Vec2 }
  | { kind: 'cue'; press: Vec2; pointer: Vec2 };

let gesture: Gesture | null = null;
let hoverHandle: 'a' | 'b' | null = null;
let refused: { at: Vec2; reason: string } | null = null;

const HANDLE_PX = 18;
const BALL_SLOP_PX = 6;

function handleAt(view: View, p: Vec2): 'a' | 'b' | null {
  const reach = view.toWorldLength(HANDLE_PX);
  for (const end of ['a', 'b'] as const) {
    const h = worksheet.wall[end];
    if (Math.hypot(h.x - p.x, h.y - p.y) <= reach) return end;
  }
  return null;
}

function ballAt(view: View, p: Vec2): number | null {
  const slop = view.toWorldLength(BALL_SLOP_PX);
  if (scene === 'worksheet') {
    const b = worksheet.ball;
    return Math.hypot(b.position.x - p.x, b.position.y - p.y) <= b.radius + slop ? 0 : null;
  }
  let best: number | null = null;
  let bestD = Infinity;
  for (const b of table.balls) {
    if (b.pocketed) continue;
    const d = Math.hypot(b.position.x - p.x, b.position.y - p.y);
    if (d <= b.radius + slop && d < bestD) {
      best = b.id;
      bestD = d;
    }
  }
  return best;
}

function cueBallPosition(): Vec2 | null {
  if (scene === 'worksheet') return worksheet.ball.position;
  const cue = table.balls.find((b) => b.id === 0);
  return cue && !cue.pocketed ? cue.position : null;
}

function placeBall(id: number, to: Vec2): void {
  if (scene === 'worksheet') {
    worksheet = applyWorksheetAction(worksheet, { type: 'moveBall', to }).state;
    trails = new Map();
    return;
  }
  const r = applyPoolAction(table, { type: 'placeBall', id, to });
  const no = r.events.find((e) => e.type === 'refused');
  refused = no && no.type === 'refused' ? { at: to, reason: no.reason } : null;
  table = r.state;
  trails.delete(id);
}

function endGesture(cancelled: boolean): void {
  const g = gesture;
  gesture = null;
  refused = null;
  if (!g) return;
  if (cancelled) {
    if (g.kind === 'ball') placeBall(g.id, g.start);
    if (g.kind === 'handle') {
      worksheet = applyWorksheetAction(worksheet, {
        type: 'moveHandle',
        end: g.end,
        to: g.start,
      }).state;
    }
  }
  updateUrl();
  render();
}

attachPointer(canvas, {
  down(sp, info) {
    if (info.button !== 0) return false;
    canvas.focus({ preventScroll: true });
    const view = currentView();
    const p = view.screenToWorld(sp);
    const id = ballAt(view, p);
    if (id !== null) {
      const b = scene === 'worksheet' ? worksheet.ball : table.balls.find((x) => x.id === id);
      if (!b) return false;
      gesture = { kind: 'ball', id, grab: startGrab(p, b.position), start: b.position };
      placeBall(id, b.position); // grabbing stops the ball: a drag never gives velocity
      return true;
    }
    if (scene === 'worksheet') {
      const end = handleAt(view, p);
      if (end) {
        const h = worksheet.wall[end];
        gesture = { kind: 'handle', end, grab: startGrab(p, h), start: h };
        return true;
      }
    } else if (table.phase === 'rolling') {
      showNotice('Wait until the balls stop, then shoot.', { kind: 'info', timeoutMs: 2000 });
      return false;
    }
    if (!cueBallPosition()) return false;
    gesture = { kind: 'cue', press: p, pointer: p };
    return true;
  },
  move(sp) {
    const g = gesture;
    if (!g) return;
    const p = currentView().screenToWorld(sp);
    if (g.kind === 'ball') placeBall(g.id, dragTo(g.grab, p));
    else if (g.kind === 'handle') {
      const r = applyWorksheetAction(worksheet, {
        type: 'moveHandle',
        end: g.end,
        to: dragTo(g.grab, p),
      });
      worksheet = r.state;
    } else g.pointer = p;
    render();
  },
  up(sp) {
    const g = gesture;
    if (g && g.kind === 'cue') {
      g.pointer = currentView().screenToWorld(sp);
      const ball = cueBallPosition();
      if (ball) {
        const aim = aimCue(ball, g.press, g.pointer, scene === 'worksheet' ? wsCue : poolCue);
        if (aim.pull > 0 && (aim.velocity.x !== 0 || aim.velocity.y !== 0)) shoot(aim.velocity);
      }
    }
    endGesture(false);
  },
  cancel() {
    endGesture(true);
  },
  hover(sp) {
    if (scene !== 'worksheet') return;
    const h = handleAt(currentView(), currentView().screenToWorld(sp));
    if (h !== hoverHandle) {
      hoverHandle = h;
      canvas.style.cursor = h ? 'grab' : 'crosshair';
      render();
    }
  },
});

function shoot(velocity: Vec2): void {
  if (scene === 'worksheet') {
    const r = applyWorksheetAction(worksheet, { type: 'shoot', velocity });
    worksheet = r.state;
    trails = new Map();
    onWorksheetEvents(r.events);
  } else {
    const r = applyPoolAction(table, { type: 'shoot', velocity });
    table = r.state;
    trails = new Map();
    onPoolEvents(r.events);
  }
  updateUrl();
}

window.addEventListener('keydown', (e) => {
  const target = e.target as HTMLElement | null;
  if (target && (target.tagName === 'INPUT' || target.tagName === 'SELECT')) return;
  if (e.key === 'Escape') {
    if (gesture) {
      endGesture(true);
      e.preventDefault();
    }
  } else if (e.key === ' ') {
    togglePause();
    e.preventDefault();
  } else if (e.key === '.') {
    activeLoop().step(1);
    e.preventDefault();
  }
});

// ---------------------------------------------------------------------------------------------
// URL (so a teacher can share one exact collision)

function updateUrl(): void {
  let search: string;
  if (scene === 'worksheet') {
    // The scene as it is, at rest, or as it was shot: position at the shot and the shot velocity.
    const spec = worksheetSpecOf(worksheet, activeLoop().paused);
    const moving = worksheet.ball.velocity.x !== 0 || worksheet.ball.velocity.y !== 0;
    search = encodeWorksheetUrl(moving ? { ...spec, ball: worksheet.home } : spec);
  } else {
    search = `?scene=pool&method=${table.method}&substeps=${table.substeps}`;
  }
  try {
    history.replaceState(null, '', search);
  } catch {
    // Some sandboxed frames refuse; the page works the same without it.
  }
}

// ---------------------------------------------------------------------------------------------
// Debugger panel (lil-gui)

const controls = {
  playing: !activeLoop().paused,
  step: () => activeLoop().step(1),
  speed: settings.timeScale,
  method: (scene === 'worksheet' ? worksheet.method : table.method) as Method,
  substeps: scene === 'worksheet' ? worksheet.substeps : table.substeps,
  maxSpeed: settings.worksheetMaxSpeed,
  resetBall: () => {
    const r = applyWorksheetAction(worksheet, { type: 'resetBall' });
    worksheet = r.state;
    trails = new Map();
    render();
  },
  rerack: () => {
    table = applyPoolAction(table, { type: 'rerack' }).state;
    trails = new Map();
    marks = [];
    log('re-racked');
    render();
  },
  copyLink: () => {
    updateUrl();
    navigator.clipboard?.writeText(location.href).then(
      () => showNotice('Link copied: it opens this exact scene.', { timeoutMs: 2500 }),
      () => showNotice(`Share this link: ${location.href}`, { timeoutMs: 8000 }),
    );
  },
};

const gui = new GUI({ container: byId('gui'), title: 'Debugger' });
let playCtrl: Controller | null = null;
playCtrl = gui
  .add(controls, 'playing')
  .name('play (Space)')
  .onChange((v: boolean) => {
    if (v) activeLoop().resume();
    else activeLoop().pause('user');
    updateUrl();
  });
gui.add(controls, 'step').name('step one fixed step (.)');
gui
  .add(controls, 'speed', { '1×': 1, '¼×': 0.25, '1/16×': 0.0625 })
  .name('slow motion')
  .onChange((v: number) => {
    for (const l of Object.values(loops)) l.timeScale = v;
    settings.timeScale = v;
    persist();
  });
const methodCtrl = gui
  .add(controls, 'method', ['discrete', 'pushout', 'substep', 'swept'])
  .name('method')
  .onChange(() => setMethod());
const substepCtrl = gui
  .add(controls, 'substeps', 1, 16, 1)
  .name('substeps')
  .onChange(() => setMethod());
const speedCtrl = gui
  .add(controls, 'maxSpeed', 5, 400, 5)
  .name('cue max speed')
  .onChange((v: number) => {
    wsCue.maxSpeed = v;
    settings.worksheetMaxSpeed = v;
    persist();
  });
const resetCtrl = gui.add(controls, 'resetBall').name('reset ball');
const rerackCtrl = gui.add(controls, 'rerack').name('re-rack');
gui.add(controls, 'copyLink').name('copy link to this scene');
const soundControl = { on: !settings.muted };
soundCtrl = gui
  .add(soundControl, 'on')
  .name('sound')
  .onChange((on: boolean) => {
    sound.setMuted(!on);
    settings.muted = !on;
    persist();
  });
onSoundStatus();

const layersFolder = gui.addFolder('Overlays');
const layerNames: Record<keyof WorksheetLayers, string> = {
  wallVec: 'wallVec (b − a)',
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
const worksheetOnly = new Set<keyof WorksheetLayers>([
  'wallVec',
  'wallCentre',
  'normal',
  'distance',
  'vi',
  'negVi',
  'projection',
  'twoP',
  'vf',
]);
const layerCtrls: Array<[keyof WorksheetLayers, Controller]> = [];
for (const key of Object.keys(layerNames) as Array<keyof WorksheetLayers>) {
  const c = layersFolder
    .add(settings.layers, key)
    .name(layerNames[key])
    .onChange(() => {
      persist();
      render();
    });
  layerCtrls.push([key, c]);
}
const aimCtrl = layersFolder
  .add(settings, 'aim')
  .name('ghost-ball aim line')
  .onChange(() => {
    persist();
    render();
  });

function setMethod(): void {
  const action = {
    type: 'setMethod' as const,
    method: controls.method,
    substeps: controls.substeps,
  };
  if (scene === 'worksheet') worksheet = applyWorksheetAction(worksheet, action).state;
  else table = applyPoolAction(table, action).state;
  log(
    `method → ${controls.method}${controls.method === 'substep' ? ` × ${controls.substeps}` : ''}`,
  );
  updateUrl();
  render();
}

function togglePause(): void {
  const l = activeLoop();
  if (l.paused) l.resume();
  else l.pause('user');
  updateUrl();
}

function showModel(model: SceneModel, method: Method): void {
  const list = (title: string, items: readonly string[]): string =>
    `<h3>${title}</h3><ul>${items.map((i) => `<li>${escapeHtml(i)}</li>`).join('')}</ul>`;
  modelEl.innerHTML =
    list('Shapes', model.shapes) +
    list('Method in use', [method]) +
    list('Modelled', model.effects) +
    list('Deliberately not modelled', model.notModelled) +
    list('Units', [model.units]);
}

function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

function setScene(next: PoolScene): void {
  if (next !== 'worksheet' && next !== 'pool')
    throw new RangeError(`unknown scene ${String(next)}`);
  if (gesture) endGesture(true);
  const wasPaused = activeLoop().paused;
  activeLoop().stop();
  scene = next;
  if (wasPaused) activeLoop().pause('user');
  else activeLoop().resume();
  activeLoop().start();
  trails = new Map();
  marks = [];
  logItems.length = 0;
  logDirty = true;
  tabWs.setAttribute('aria-pressed', String(scene === 'worksheet'));
  tabPool.setAttribute('aria-pressed', String(scene === 'pool'));
  controls.method = scene === 'worksheet' ? worksheet.method : table.method;
  controls.substeps = scene === 'worksheet' ? worksheet.substeps : table.substeps;
  controls.playing = !activeLoop().paused;
  gui.controllersRecursive().forEach((c) => c.updateDisplay());
  const ws = scene === 'worksheet';
  insetStage.hidden = !ws;
  if (ws) inset.resize();
  speedCtrl.show(ws);
  resetCtrl.show(ws);
  rerackCtrl.show(!ws);
  aimCtrl.show(!ws);
  for (const [key, c] of layerCtrls) c.show(ws || !worksheetOnly.has(key));
  methodCtrl.updateDisplay();
  substepCtrl.updateDisplay();
  canvas.setAttribute(
    'aria-label',
    ws
      ? 'Worksheet scene: a ball and an angled wall. Drag the ball or the wall ends; press elsewhere and pull back to shoot.'
      : 'Pool table. Drag a ball to move it; press elsewhere and pull back from the cue ball to shoot.',
  );
  showModel(ws ? WORKSHEET_MODEL : POOL_MODEL, ws ? worksheet.method : table.method);
  helpEl.innerHTML = ws
    ? 'Drag the ball or a wall end (<b>a</b> bottom, <b>b</b> top). Press elsewhere and pull away from the ball to aim; release to shoot; <kbd>Esc</kbd> or a second button cancels. <kbd>Space</kbd> pause, <kbd>.</kbd> step.'
    : 'Press on the cloth and pull away from the cue ball to aim (the ghost ball shows the first contact); release to shoot; <kbd>Esc</kbd> cancels. Drag any ball to move it. Not modelled: spin, throw, jumps — see Model.';
  updateUrl();
  render();
}

tabWs.addEventListener('click', () => setScene('worksheet'));
tabPool.addEventListener('click', () => setScene('pool'));

// ---------------------------------------------------------------------------------------------
// Side panel: status, numbers, log

let logDirty = true;
let lastNumbers = '';
let lastStatus = '';

function row(name: string, value: string, cls = ''): string {
  return `<dt class="${cls}">${name}</dt><dd class="${cls}">${value}</dd>`;
}

function setStatus(text: string, kind: 'ok' | 'hit' | 'info'): void {
  const key = `${kind}|${text}`;
  if (key === lastStatus) return;
  lastStatus = key;
  statusEl.textContent = text;
  statusEl.dataset.kind = kind;
}

function updateSide(colliding: boolean): void {
  let html: string;
  if (scene === 'worksheet') {
    const o = worksheetOverlay(worksheet);
    setStatus(colliding ? 'collision detected' : 'no collision', colliding ? 'hit' : 'ok');
    const speed = (v: Vec2 | null) => (v ? fmt(Math.hypot(v.x, v.y)) : '—');
    html =
      row('wallVec = b − a', fmtVec(o.wallVec), 'c-wallvec') +
      row('wall centre', fmtVec(o.wallCentre), 'c-wallvec') +
      row('normalVec n', o.normal ? fmtVec(o.normal, 3) : '—', 'c-normal') +
      row(
        'distance vs r',
        `${fmt(o.distance)} ${colliding ? '≤' : '>'} ${fmt(o.radius)}`,
        colliding ? 'c-hit' : '',
      ) +
      row('|vi| → |vf|', `${speed(o.vi)} → ${speed(o.vf)}`) +
      row(
        'method · dt',
        `${worksheet.method === 'substep' ? `substep × ${worksheet.substeps}` : worksheet.method} · ${fmt(worksheet.dt, 4)} s`,
      );
  } else {
    const phase = table.phase;
    if (phase === 'ballInHand')
      setStatus('Scratch: ball in hand — drag the cue ball, then shoot', 'info');
    else if (phase === 'rolling') setStatus('Balls rolling…', 'info');
    else if (table.potted === 15) setStatus('Table cleared! Re-rack to play again', 'ok');
    else setStatus('Your shot: press, pull back, release', 'ok');
    const moving = table.balls.filter(
      (b) => !b.pocketed && (b.velocity.x !== 0 || b.velocity.y !== 0),
    ).length;
    html =
      row('shots', String(table.shots)) +
      row('potted', `${table.potted} / 15`) +
      row('escapes', String(table.escapes), table.escapes > 0 ? 'c-hit' : '') +
      row('moving balls', String(moving)) +
      row('kinetic energy', `${fmt(kineticEnergy(table), 3)} J/kg`) +
      row('method', table.method === 'substep' ? `substep × ${table.substeps}` : table.method) +
      row('time', `${fmt(table.time, 2)} s · dt ${fmt(table.dt, 4)}`);
  }
  if (html !== lastNumbers) {
    numbersEl.innerHTML = html;
    lastNumbers = html;
  }
  if (logDirty) {
    logDirty = false;
    logEl.innerHTML =
      logItems.length === 0
        ? '<li class="empty">No contacts yet: shoot the ball.</li>'
        : logItems
            .slice()
            .reverse()
            .map((l) => `<li class="${l.energy ? 'adds-energy' : ''}">${escapeHtml(l.text)}</li>`)
            .join('');
  }
}

// ---------------------------------------------------------------------------------------------
// Rendering

function cueDrawing(view: View): CueDrawing | null {
  const g = gesture;
  if (!g || g.kind !== 'cue') return null;
  const ball = cueBallPosition();
  if (!ball) return null;
  const aim = aimCue(ball, g.press, g.pointer, scene === 'worksheet' ? wsCue : poolCue);
  return {
    ball,
    pointer: g.pointer,
    direction: aim.direction,
    power: aim.power,
    speed: Math.hypot(aim.velocity.x, aim.velocity.y),
    aimLength: view.toWorldLength(scene === 'worksheet' ? 260 : 160),
  };
}

/** Contact marks fade out over `life` seconds of scene time (shorter on the busy table). */
function contactMarks(now: number, life: number): ContactMark[] {
  return marks.map((m) => ({
    point: m.point,
    normal: m.normal,
    age: Math.max(0, now - m.time) / life,
  }));
}

function render(): void {
  const view = currentView();
  crisp.clear('#0a111c');
  const ctx = crisp.ctx;
  const font = fontSize();
  if (scene === 'worksheet') {
    const snap = worksheetSnapshot(worksheet, activeLoop().paused);
    drawWorksheet(ctx, {
      view,
      size: crisp.size,
      table: worksheet.table,
      ball: worksheet.ball,
      wall: worksheet.wall,
      walls: worksheet.walls,
      colliding: snap.colliding,
      overlay: snap.overlay,
      lastBounceCenter: worksheet.lastBounce?.center ?? null,
      trails: [...trails.values()],
      contacts: contactMarks(worksheet.time, 2),
      capsule: worksheet.lastSweep,
      cue: cueDrawing(view),
      hoverHandle,
      dragging: gesture?.kind === 'ball' ? 'ball' : gesture?.kind === 'handle' ? gesture.end : null,
      layers: settings.layers,
      font,
    });
    inset.clear('#0a111c');
    const bounce = worksheetBounceData({
      overlay: snap.overlay,
      lastBounceCenter: worksheet.lastBounce?.center ?? null,
      layers: settings.layers,
      table: worksheet.table,
    });
    drawBounceInset(inset.ctx, inset.size, bounce, inset.size.width >= 460 ? 18 : 15);
    updateSide(snap.colliding);
  } else {
    const cue = cueDrawing(view);
    const cueBall = table.balls.find((b) => b.id === 0);
    let aim = null;
    if (settings.aim && table.phase !== 'rolling' && cueBall && !cueBall.pocketed) {
      const dir = cue ? cue.direction : null;
      if (dir && (dir.x !== 0 || dir.y !== 0)) aim = aimPreview(table, dir);
    }
    drawTable(ctx, {
      view,
      size: crisp.size,
      table: table.table,
      balls: table.balls,
      trails: [...trails.values()],
      contacts: contactMarks(table.time, 0.6),
      capsules: table.lastSweeps,
      aim,
      cue,
      dragId: gesture?.kind === 'ball' ? gesture.id : null,
      refused,
      message:
        table.phase === 'ballInHand'
          ? 'Ball in hand: drag the cue ball to a free spot'
          : isSettled(table) && table.potted === 15
            ? 'Table cleared!'
            : null,
      layers: {
        trails: settings.layers.trails,
        contacts: settings.layers.contacts,
        capsule: settings.layers.capsule,
        aim: settings.aim,
      },
      font,
    });
    updateSide(false);
  }
}

crisp.onResize(() => render());
inset.onResize(() => render());

// ---------------------------------------------------------------------------------------------
// window.ricochet

function pageOffset(): HookPoint {
  const r = canvas.getBoundingClientRect();
  return { x: r.left, y: r.top };
}

const hook: RicochetHook & { setScene(s: PoolScene): void; readonly ticks: number } = {
  get scene() {
    return scene;
  },
  get paused() {
    return activeLoop().paused;
  },
  get ticks() {
    return activeLoop().ticks;
  },
  pause: () => activeLoop().pause('user'),
  resume: () => activeLoop().resume(),
  step: (n = 1) => activeLoop().step(n),
  state: () =>
    JSON.parse(
      JSON.stringify(
        scene === 'worksheet'
          ? worksheetSnapshot(worksheet, activeLoop().paused)
          : poolSnapshot(table, activeLoop().paused),
      ),
    ),
  worldToScreen: (p) => {
    const s = currentView().worldToScreen(p);
    const o = pageOffset();
    return { x: s.x + o.x, y: s.y + o.y };
  },
  screenToWorld: (p) => {
    const o = pageOffset();
    return currentView().screenToWorld({ x: p.x - o.x, y: p.y - o.y });
  },
  settingsKey: SETTINGS_KEY,
  setScene: (s) => setScene(s),
};
installRicochet(hook);

if (parsed.spec.paused) {
  loops.worksheet.pause('user');
  loops.pool.pause('user');
}
setScene(scene);
activeLoop().start();
// Last, once every part exists: a page opened in a background tab pauses at once, and that
// pause updates the panel (attached before the panel existed, it crashed the page).
for (const l of Object.values(loops)) pauseWhenHidden(l, document);
