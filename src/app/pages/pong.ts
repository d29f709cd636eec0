/**
 * pong.html: wiring only. The rules live in src/sim/pong, the drawing in src/render/pong and
 * src/render/overlays/pongDebug.ts, the sound in src/audio. This file connects the fixed-step
 * loop, the keyboard and pointers, the menu and win screens, the debugger (lil-gui), saved
 * settings, announcements and `window.ricochet`.
 */
import GUI from 'lil-gui';
import {
  type AiState,
  BUG_INFO,
  BUG_NAMES,
  type BugName,
  DIFFICULTIES,
  type Difficulty,
  NO_BUGS,
  type PaddleInput,
  type PongBugs,
  type PongEvent,
  type PongState,
  PONG_DT,
  type Side,
  type StepTrace,
  bugDemo,
  createAi,
  createPongConfig,
  createPongState,
  describePongModel,
  stepAi,
  stepPong,
  withBallSpeed,
} from '../../sim/pong';
import { createSoundBank, playCues, pongEventSound } from '../../audio';
import { createCrispCanvas, fitView, type View } from '../../render/canvas';
import { fmt, fmtVec } from '../../render/overlays/draw';
import { drawPongDebug } from '../../render/overlays/pongDebug';
import { drawPongFrame, interpolatePose } from '../../render/pong/pongRender';
import { type HookPoint, hookForLoop, installRicochet } from '../automation';
import { createKeyboard, keyBelongsToControl } from '../input';
import { createLoop, pauseWhenHidden } from '../loop';
import { installGlobalErrorHandler, showNotice } from '../notice';
import { ParamReader } from '../params';
import { prefersReducedMotion } from '../reducedMotion';
import { loadSettings, saveSettings, settingsKey } from '../storage';
import { exercisesFor } from '../../student/exercises';
import { mountStudentCode } from '../student';
import { createStudentPong } from '../student/pongPlay';

installGlobalErrorHandler();

// ---------------------------------------------------------------------------------------------
// Elements

function el<T extends HTMLElement>(id: string): T {
  const found = document.getElementById(id);
  if (!found) throw new Error(`pong.html is missing #${id}`);
  return found as T;
}
const canvas = el<HTMLCanvasElement>('canvas');
const stage = el<HTMLDivElement>('stage');
const menuEl = el<HTMLElement>('menu');
const winEl = el<HTMLElement>('win');
const pausedEl = el<HTMLElement>('paused');
const sideEl = el<HTMLElement>('side');
const numbersEl = el<HTMLElement>('numbers');
const bugListEl = el<HTMLElement>('bug-list');
const modelEl = el<HTMLElement>('model');
const announceEl = el<HTMLElement>('announce');
const soundStatusEl = el<HTMLElement>('sound-status');
const btnPause = el<HTMLButtonElement>('btn-pause');
const btnDebug = el<HTMLButtonElement>('btn-debug');
const btnMute = el<HTMLButtonElement>('btn-mute');
const btnMusic = el<HTMLButtonElement>('btn-music');
const volumeEl = el<HTMLInputElement>('volume');
const targetEl = el<HTMLSelectElement>('target');

// ---------------------------------------------------------------------------------------------
// Settings (versioned and validated; corrupt data → defaults with a notice) and URL parameters

type Settings = {
  muted: boolean;
  volume: number;
  music: boolean;
  difficulty: Difficulty;
  target: number;
  debug: boolean;
};
const SETTINGS_VERSION = 1;
const SETTINGS_KEY = settingsKey('pong');
const DEFAULT_SETTINGS: Settings = {
  muted: false,
  volume: 0.8,
  music: true,
  difficulty: 'medium',
  target: 11,
  debug: false,
};
const TARGETS = [3, 5, 7, 11, 21];

function validateSettings(raw: unknown): Settings | undefined {
  if (typeof raw !== 'object' || raw === null) return undefined;
  const r = raw as Record<string, unknown>;
  if (
    typeof r.muted !== 'boolean' ||
    typeof r.music !== 'boolean' ||
    typeof r.debug !== 'boolean'
  ) {
    return undefined;
  }
  if (typeof r.volume !== 'number' || !(r.volume >= 0 && r.volume <= 1)) return undefined;
  if (!DIFFICULTIES.includes(r.difficulty as Difficulty)) return undefined;
  if (typeof r.target !== 'number' || !TARGETS.includes(r.target)) return undefined;
  return {
    muted: r.muted,
    volume: r.volume,
    music: r.music,
    difficulty: r.difficulty as Difficulty,
    target: r.target,
    debug: r.debug,
  };
}

const loaded = loadSettings(SETTINGS_KEY, SETTINGS_VERSION, validateSettings, DEFAULT_SETTINGS);
if (loaded.notice) showNotice(loaded.notice, { kind: 'warning' });
const settings: Settings = { ...loaded.value };
const save = (): void => {
  const result = saveSettings(SETTINGS_KEY, SETTINGS_VERSION, settings);
  if (result.notice) showNotice(result.notice, { kind: 'warning' });
};

const params = new ParamReader(location.search);
const urlSeed = params.has('seed')
  ? params.number('seed', 1, { min: 0, max: 2 ** 31, integer: true })
  : null;
settings.debug = params.boolean('debug', settings.debug);
const urlTarget = params.number('target', settings.target, { min: 1, max: 99, integer: true });
/** The score to play to this visit: the URL's, else the saved one (only menu choices are saved). */
let matchTarget = urlTarget;
settings.difficulty = params.oneOf('difficulty', DIFFICULTIES, settings.difficulty);
params.reportUnknown();
for (const problem of params.problems) showNotice(problem, { kind: 'warning' });

// ---------------------------------------------------------------------------------------------
// Sound: events → sounds; a sound that fails never stops the game, and the page says so

const sound = createSoundBank({
  muted: settings.muted,
  volume: settings.volume,
  music: settings.music,
});
let soundOffShown = false;
function showSoundStatus(): void {
  const status = sound.status;
  soundStatusEl.dataset.status = status;
  soundStatusEl.textContent =
    status === 'off'
      ? 'Sound is off'
      : status === 'locked'
        ? 'Sound starts after a click or key'
        : status === 'loading'
          ? 'Loading sound…'
          : '';
  soundStatusEl.title = sound.reason ?? '';
  if (status === 'off' && !soundOffShown) {
    soundOffShown = true;
    const reason = sound.reason ?? 'sound off';
    showNotice(
      `${reason.charAt(0).toUpperCase()}${reason.slice(1)}. The game goes on without sound.`,
      {
        kind: 'warning',
      },
    );
  }
}
sound.onStatus(showSoundStatus);
showSoundStatus();

function syncSoundButtons(): void {
  btnMute.setAttribute('aria-pressed', String(sound.muted));
  btnMute.firstChild!.textContent = sound.muted ? 'Unmute ' : 'Mute ';
  btnMusic.setAttribute('aria-pressed', String(sound.musicOn));
  volumeEl.value = String(sound.volume);
}
syncSoundButtons();
function toggleMute(): void {
  sound.setMuted(!sound.muted);
  settings.muted = sound.muted;
  save();
  syncSoundButtons();
  announce(sound.muted ? 'Sound muted' : 'Sound on');
}
btnMute.addEventListener('click', toggleMute);
btnMusic.addEventListener('click', () => {
  sound.setMusic(!sound.musicOn);
  settings.music = sound.musicOn;
  save();
  syncSoundButtons();
});
volumeEl.addEventListener('input', () => {
  sound.setVolume(Number(volumeEl.value));
  settings.volume = sound.volume;
  save();
});

// ---------------------------------------------------------------------------------------------
// The match

/** demo: the menu's attract mode; watch: computer vs computer on screen (for a class). */
type Mode = 'demo' | 'watch' | '1p' | '2p';
type Screen = 'menu' | 'game';

let mode: Mode = 'demo';
let screen: Screen = 'menu';
let bugs: PongBugs = { ...NO_BUGS };
let seedCounter = urlSeed ?? Math.floor(Date.now() % 1_000_000);
let game: PongState = createPongState({ seed: seedCounter, config: { targetScore: urlTarget } });
let prev: PongState = game;
let ai: { left: AiState | null; right: AiState | null } = {
  left: createAi('left', 'medium', seedCounter + 1),
  right: createAi('right', 'hard', seedCounter + 2),
};
let traces: StepTrace[] = [];
let restartRequested = false;
let demoWatch: string | null = null;
const reducedMotion = prefersReducedMotion();
const TRACE_KEEP = reducedMotion ? 6 : 30;

/** Pointer drags: which paddle each pointer moves, and the target y (world). */
const drags = new Map<number, { side: Side; y: number }>();

function playerName(side: Side): string {
  if (mode === '1p') return side === 'left' ? 'You' : 'The computer';
  return side === 'left' ? 'Left' : 'Right';
}

function announce(text: string): void {
  // Re-set the text so the same words are announced again.
  announceEl.textContent = '';
  requestAnimationFrame(() => {
    announceEl.textContent = text;
  });
}

function startGame(next: Mode, difficulty: Difficulty = settings.difficulty): void {
  mode = next;
  screen = next === 'demo' ? 'menu' : 'game';
  seedCounter++;
  game = createPongState({
    seed: seedCounter,
    config: { targetScore: next === 'demo' ? 11 : matchTarget, bugs },
  });
  prev = game;
  traces = [];
  demoWatch = null;
  ai =
    next === 'demo' || next === 'watch'
      ? {
          left: createAi('left', 'medium', seedCounter + 1),
          right: createAi('right', 'hard', seedCounter + 2),
        }
      : next === '1p'
        ? { left: null, right: createAi('right', difficulty, seedCounter + 1) }
        : { left: null, right: null };
  drags.clear();
  if (loop.paused) loop.resume();
  if (next !== 'demo') {
    announce(
      next === '1p'
        ? `Game on against the ${difficulty} computer, first to ${matchTarget}. Move with W and S or the arrow keys.`
        : next === 'watch'
          ? `Computer against computer, first to ${matchTarget}.`
          : `Two-player game, first to ${matchTarget}. Left: W and S. Right: arrow keys.`,
    );
    canvas.focus({ preventScroll: true });
  }
  syncScreens();
  renderSide();
}

function toMenu(): void {
  startGame('demo');
  const first = document.getElementById('start-1p');
  first?.focus();
}

// ---------------------------------------------------------------------------------------------
// Input → one step of the rules

const keyboard = createKeyboard(
  document,
  { preventDefault: ['ArrowUp', 'ArrowDown', 'Space'] },
  window,
);

function keyAxis(down: ReadonlySet<string>, up: string, dn: string): number {
  return (down.has(up) ? 1 : 0) - (down.has(dn) ? 1 : 0);
}

function humanInput(side: Side, down: ReadonlySet<string>): PaddleInput {
  for (const drag of drags.values()) if (drag.side === side) return { axis: 0, target: drag.y };
  let axis: number;
  if (mode === '1p') {
    axis = Math.max(
      -1,
      Math.min(1, keyAxis(down, 'KeyW', 'KeyS') + keyAxis(down, 'ArrowUp', 'ArrowDown')),
    );
  } else {
    axis = side === 'left' ? keyAxis(down, 'KeyW', 'KeyS') : keyAxis(down, 'ArrowUp', 'ArrowDown');
  }
  return { axis, target: null };
}

function handleEvents(events: readonly PongEvent[]): void {
  if (mode !== 'demo') {
    const field = { width: game.config.width, maxSpeed: game.config.maxSpeed };
    playCues(
      sound,
      events.map((e) => pongEventSound(e, field)),
    );
  }
  for (const e of events) {
    if (mode === 'demo') continue;
    if (e.type === 'score' && game.phase !== 'win') {
      const who = playerName(e.side);
      announce(
        `${who} ${mode === '1p' ? (e.side === 'left' ? 'score' : 'scores') : 'scores'}. ${e.score[0]} – ${e.score[1]}.`,
      );
    } else if (e.type === 'win') {
      const who = playerName(e.side);
      announce(
        `${who} ${mode === '1p' && e.side === 'left' ? 'win' : 'wins'} ${e.score[0]} – ${e.score[1]}! Press Enter to play again.`,
      );
    }
  }
}

function update(dt: number): void {
  const keys = keyboard.sample();
  let left: PaddleInput;
  let right: PaddleInput;
  let nextAi = ai;
  if (ai.left) {
    const a = stepAi(ai.left, game, dt);
    left = a.input;
    nextAi = { ...nextAi, left: a.ai };
  } else {
    left = humanInput('left', keys.down);
  }
  if (ai.right) {
    const a = stepAi(ai.right, game, dt);
    right = a.input;
    nextAi = { ...nextAi, right: a.ai };
  } else {
    right = humanInput('right', keys.down);
  }
  ai = nextAi;
  const restart = game.phase === 'win' && (restartRequested || mode === 'demo');
  restartRequested = false;
  if (studentPong.queue({ left, right, restart }, dt)) return; // the code worker steps it
  const out = stepPong(game, { left, right, restart }, dt);
  prev = game;
  game = out.state;
  if (game.trace) {
    traces.push(game.trace);
    if (traces.length > TRACE_KEEP) traces.splice(0, traces.length - TRACE_KEEP);
  }
  if (out.events.some((e) => e.type === 'score' || e.type === 'serve')) traces = [];
  if (restart) announce(`New game: first to ${game.config.targetScore}.`);
  handleEvents(out.events);
}

// ---------------------------------------------------------------------------------------------
// Drawing

const crisp = createCrispCanvas(canvas, { container: stage });
function currentView(): View {
  const { width, height } = game.config;
  const m = 0.35;
  return fitView(
    {
      min: { x: -width / 2 - m, y: -height / 2 - m },
      max: { x: width / 2 + m, y: height / 2 + m },
    },
    crisp.size,
    { margin: 12, yUp: true },
  );
}

function countdownText(): { center: string | null; sub: string | null } {
  if (screen === 'menu') return { center: null, sub: null };
  if (game.phase === 'countdown') {
    const third = game.config.countdown / 3;
    const n = Math.max(1, Math.ceil(game.countdown / Math.max(third, 1e-9)));
    return {
      center: String(Math.min(3, n)),
      sub: `${playerName(game.server)} ${mode === '1p' && game.server === 'left' ? 'serve' : 'serves'}`,
    };
  }
  return { center: null, sub: null };
}

let lastSide = 0;
function render(alpha: number): void {
  studentPong.flush(game);
  crisp.clear('#0a111c');
  const view = currentView();
  const pose = interpolatePose(prev, game, alpha);
  const text = countdownText();
  drawPongFrame(crisp.ctx, view, game, pose, {
    centerText: text.center,
    subText: text.sub,
    hideBall: game.phase === 'win',
    dimScores: settings.debug,
  });
  if (settings.debug) {
    drawPongDebug(
      {
        ctx: crisp.ctx,
        view,
        font: Math.round(Math.max(15, Math.min(24, crisp.size.height / 36))),
      },
      { state: game, ball: pose.ball, paddles: pose.paddles, traces },
    );
    const now = performance.now();
    if (now - lastSide > 100 || loop.paused) {
      lastSide = now;
      renderNumbers();
    }
  }
  syncScreens();
}

// Student code (issue 11): the "Your code" panel under the game; with "Play with my code" on,
// the code worker steps the game with the student's boundary / update order.
const studentBox = el<HTMLElement>('layout').insertAdjacentElement(
  'afterend',
  document.createElement('section'),
)!;
studentBox.className = 'panel student-code-box';
const studentCode = mountStudentCode(studentBox as HTMLElement, {
  scene: 'pong',
  exercises: exercisesFor('pong'),
  onUse: (fns) => studentPong.use(fns),
  pause: (reason) => {
    loop.pause('user');
    announce(`Paused: ${reason}`);
  },
});
const studentPong = createStudentPong(
  (state, events) => {
    prev = game;
    game = state;
    handleEvents(events);
  },
  (fault) => studentCode.fault(fault),
);

const loop = createLoop({
  dt: PONG_DT,
  update,
  render,
  onPausedChange: () => syncScreens(),
});

// ---------------------------------------------------------------------------------------------
// Screens (menu, win, pause) and the header buttons

function syncScreens(): void {
  const inGame = screen === 'game';
  menuEl.hidden = inGame;
  const won = inGame && game.phase === 'win';
  winEl.hidden = !won;
  if (won && game.winner) {
    const title = el<HTMLElement>('win-title');
    const text =
      mode === '1p'
        ? game.winner === 'left'
          ? 'You win!'
          : 'The computer wins'
        : `${playerName(game.winner)} player wins!`;
    if (title.textContent !== text) title.textContent = text;
    const score = `${game.score[0]} – ${game.score[1]}`;
    const scoreEl = el<HTMLElement>('win-score');
    if (scoreEl.textContent !== score) scoreEl.textContent = score;
  }
  const paused = loop.paused && inGame && !won;
  pausedEl.hidden = !paused;
  if (paused) {
    const why = el<HTMLElement>('paused-why');
    const reason =
      loop.pauseReason === 'hidden' || loop.pauseReason === 'blur'
        ? 'Paused while the page was in the background. '
        : loop.pauseReason === 'step'
          ? 'Stepping one fixed step (1/120 s) at a time. '
          : '';
    const text = `${reason}P or Esc plays on; . steps.`;
    if (why.textContent !== text) why.textContent = text;
  }
  btnPause.firstChild!.textContent = loop.paused ? 'Resume ' : 'Pause ';
  btnPause.setAttribute('aria-pressed', String(loop.paused));
  btnDebug.setAttribute('aria-pressed', String(settings.debug));
  sideEl.hidden = !settings.debug;
}

function togglePause(): void {
  if (screen !== 'game' || game.phase === 'win') return;
  if (loop.paused) {
    loop.resume();
    announce('Playing');
  } else {
    loop.pause('user');
    announce('Paused');
  }
}

function toggleDebug(): void {
  settings.debug = !settings.debug;
  save();
  syncScreens();
  renderSide();
}

function chooseDifficulty(d: Difficulty): void {
  settings.difficulty = d;
  save();
  for (const b of document.querySelectorAll<HTMLButtonElement>('[data-difficulty]')) {
    b.setAttribute('aria-pressed', String(b.dataset.difficulty === d));
  }
}
for (const b of document.querySelectorAll<HTMLButtonElement>('[data-difficulty]')) {
  b.addEventListener('click', () => chooseDifficulty(b.dataset.difficulty as Difficulty));
}
chooseDifficulty(settings.difficulty);
if (!TARGETS.includes(urlTarget)) {
  const opt = document.createElement('option');
  opt.value = String(urlTarget);
  opt.textContent = String(urlTarget);
  targetEl.append(opt);
}
targetEl.value = String(urlTarget);
targetEl.addEventListener('change', () => {
  const n = Number(targetEl.value);
  matchTarget = n;
  if (TARGETS.includes(n)) {
    settings.target = n;
    save();
  }
});

el('start-1p').addEventListener('click', () => startGame('1p'));
el('start-2p').addEventListener('click', () => startGame('2p'));
el('start-watch').addEventListener('click', () => startGame('watch'));
el('again').addEventListener('click', () => {
  restartRequested = true;
  if (loop.paused) loop.resume();
  canvas.focus({ preventScroll: true });
});
el('to-menu').addEventListener('click', toMenu);
el('paused-menu').addEventListener('click', toMenu);
el('resume').addEventListener('click', () => {
  loop.resume();
  canvas.focus({ preventScroll: true });
});
el('step').addEventListener('click', () => loop.step(1));
btnPause.addEventListener('click', togglePause);
btnDebug.addEventListener('click', toggleDebug);

document.addEventListener('keydown', (e) => {
  const t = e.target as HTMLElement | null;
  if (keyBelongsToControl(t, e.code)) return;
  if (e.repeat) return;
  switch (e.code) {
    case 'KeyP':
    case 'Escape':
      togglePause();
      break;
    case 'KeyD':
      toggleDebug();
      break;
    case 'KeyM':
      toggleMute();
      break;
    case 'Period':
      if (screen === 'game') loop.step(1);
      break;
    case 'Enter':
    case 'Space':
      if (screen === 'game' && game.phase === 'win' && t?.tagName !== 'BUTTON') {
        e.preventDefault();
        restartRequested = true;
      }
      break;
  }
});

// Touch and mouse: drag on the field moves a paddle (in 2 players, the half you press on).
canvas.addEventListener('pointerdown', (e) => {
  if (screen !== 'game') return;
  const rect = canvas.getBoundingClientRect();
  const local = { x: e.clientX - rect.left, y: e.clientY - rect.top };
  const side: Side = mode === '2p' && local.x > rect.width / 2 ? 'right' : 'left';
  if (mode === '1p' && side !== 'left') return;
  e.preventDefault();
  try {
    canvas.setPointerCapture(e.pointerId);
  } catch {
    // Synthetic pointers may not be capturable; dragging still works over the canvas.
  }
  drags.set(e.pointerId, { side, y: currentView().screenToWorld(local).y });
  canvas.focus({ preventScroll: true });
});
canvas.addEventListener('pointermove', (e) => {
  const drag = drags.get(e.pointerId);
  if (!drag) return;
  const rect = canvas.getBoundingClientRect();
  drag.y = currentView().screenToWorld({ x: e.clientX - rect.left, y: e.clientY - rect.top }).y;
});
const endDrag = (e: PointerEvent): void => {
  drags.delete(e.pointerId);
};
canvas.addEventListener('pointerup', endDrag);
canvas.addEventListener('pointercancel', endDrag);
canvas.addEventListener('lostpointercapture', endDrag);
canvas.addEventListener('contextmenu', (e) => e.preventDefault());

// ---------------------------------------------------------------------------------------------
// The debugger: classic-bugs panel (lil-gui), live numbers, the model

const gui = new GUI({ container: el('gui'), title: 'Classic bugs (worksheet Part 2, Q3)' });
const bugModel: Record<BugName, boolean> = { ...NO_BUGS };
function setBugs(next: PongBugs): void {
  bugs = { ...next };
  Object.assign(bugModel, bugs);
  game = { ...game, config: createPongConfig({ ...game.config, bugs }) };
  for (const c of gui.controllersRecursive()) c.updateDisplay();
  renderSide();
}
for (const name of BUG_NAMES) {
  gui
    .add(bugModel, name)
    .name(BUG_INFO[name].label)
    .onChange(() => setBugs({ ...bugModel }));
}
const actions = {
  showCheckBeforeMove: () => showDemo('checkBeforeMove'),
  showNoApproachCheck: () => showDemo('noApproachCheck'),
  showNoPositionCorrection: () => showDemo('noPositionCorrection'),
  showDiscreteStep: () => showDemo('discreteStep'),
  fastBall: () => {
    game = withBallSpeed(game, 150);
    prev = game;
  },
  allOff: () => {
    demoWatch = null;
    setBugs(NO_BUGS);
  },
  slowMotion: 1,
  step: () => loop.step(1),
};
const show = gui.addFolder('Show me (loads a moment and pauses)');
show.add(actions, 'showCheckBeforeMove').name('Check, then move');
show.add(actions, 'showNoApproachCheck').name('No approach check');
show.add(actions, 'showNoPositionCorrection').name('No position correction');
show.add(actions, 'showDiscreteStep').name('Discrete step, fast ball');
const tools = gui.addFolder('Tools');
tools.add(actions, 'fastBall').name('Fast ball (150 units/s)');
tools
  .add(actions, 'slowMotion', { '1×': 1, '¼×': 0.25, '1/16×': 0.0625 })
  .name('Speed')
  .onChange((v: number) => {
    loop.timeScale = v;
  });
tools.add(actions, 'step').name('Step one (.)');
tools.add(actions, 'allOff').name('All bugs off');

function showDemo(name: BugName): void {
  const demo = bugDemo(name, game.config);
  if (screen !== 'game' || mode !== '2p') {
    mode = '2p';
    screen = 'game';
    ai = { left: null, right: null };
  }
  setBugs(demo.bugs);
  game = demo.state;
  prev = game;
  traces = [];
  demoWatch = demo.watch;
  loop.pause('step');
  syncScreens();
  renderSide();
  announce(`${BUG_INFO[name].label}: ${demo.watch}`);
}

function renderSide(): void {
  if (!settings.debug) return;
  bugListEl.replaceChildren(
    ...BUG_NAMES.map((name) => {
      const li = document.createElement('li');
      li.className = bugs[name] ? 'on' : '';
      const strong = document.createElement('strong');
      strong.textContent = `${BUG_INFO[name].label}${bugs[name] ? ' (on)' : ''}: `;
      li.append(strong, BUG_INFO[name].why);
      return li;
    }),
  );
  if (demoWatch) {
    const p = document.createElement('p');
    p.textContent = demoWatch;
    bugListEl.append(p);
  }
  const model = describePongModel(game.config);
  const section = (title: string, items: readonly string[]): HTMLElement[] => {
    const h = document.createElement('strong');
    h.textContent = title;
    const ul = document.createElement('ul');
    for (const item of items) {
      const li = document.createElement('li');
      li.textContent = item;
      ul.append(li);
    }
    return [h, ul];
  };
  modelEl.replaceChildren(
    ...section('Shapes', model.shapes),
    ...section('Method', [model.method]),
    ...section('Effects', model.effects),
    ...section('Not modelled', model.notModelled),
    ...section('Units', [model.units]),
  );
  renderNumbers();
}

function renderNumbers(): void {
  const b = game.ball;
  const c = game.lastContact;
  const speed = Math.hypot(b.velocity.x, b.velocity.y);
  const stepLength = speed * PONG_DT;
  const gap = game.config.paddleWidth + 2 * b.radius;
  const rows: [string, string][] = [
    [
      'method',
      `${game.trace?.method ?? (Object.values(bugs).some(Boolean) ? 'discrete' : 'swept')}, ${game.phase}${loop.paused ? ' (paused)' : ''}`,
    ],
    ['ball p', fmtVec(b.position)],
    ['ball v', fmtVec(b.velocity)],
    ['|v|', `${fmt(speed)} (cap ${fmt(game.config.maxSpeed, 0)})`],
    ['step |v|·dt', `${fmt(stepLength, 3)} vs w + 2r ${fmt(gap)}`],
    ['last hit', c ? `${c.kind} ${c.target}${c.face ? ` (${c.face})` : ''}` : '—'],
    ['contact', c ? fmtVec(c.point) : '—'],
    ['normal n', c ? fmtVec(c.normal) : '—'],
    ['speed in', c ? `−v·n = ${fmt(c.speed)}` : '—'],
    ['v before', c ? fmtVec(c.velocityBefore) : '—'],
    ['v after', c ? fmtVec(c.velocityAfter) : '—'],
    ['rally', `${game.rally} hits · ${game.trace?.contacts.length ?? 0} contacts this step`],
  ];
  const frag = document.createDocumentFragment();
  for (const [k, v] of rows) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    frag.append(dt, dd);
  }
  numbersEl.replaceChildren(frag);
}

// ---------------------------------------------------------------------------------------------
// window.ricochet and start-up

function pageToWorld(p: HookPoint): HookPoint {
  const rect = canvas.getBoundingClientRect();
  return currentView().screenToWorld({ x: p.x - rect.left, y: p.y - rect.top });
}
function worldToPage(p: HookPoint): HookPoint {
  const rect = canvas.getBoundingClientRect();
  const s = currentView().worldToScreen(p);
  return { x: s.x + rect.left, y: s.y + rect.top };
}

function snapshot(): unknown {
  return {
    scene: 'pong',
    code: studentCode.inUse(),
    mode,
    phase: screen === 'menu' ? 'menu' : game.phase,
    paused: loop.paused,
    ball: game.ball,
    paddles: game.paddles,
    score: game.score,
    server: game.server,
    winner: game.winner,
    countdown: game.countdown,
    rally: game.rally,
    hits: game.hits,
    time: game.time,
    steps: game.steps,
    targetScore: game.config.targetScore,
    field: { width: game.config.width, height: game.config.height },
    bugs,
    lastContact: game.lastContact,
  };
}

installRicochet(
  hookForLoop(loop, {
    scene: 'pong',
    state: snapshot,
    worldToScreen: worldToPage,
    screenToWorld: pageToWorld,
    settingsKey: SETTINGS_KEY,
    extra: {
      /** Starts a game: `start('1p', 'hard')` or `start('2p')`. */
      start: (m: '1p' | '2p' | 'watch' = '1p', d: Difficulty = settings.difficulty) => {
        if (m !== '1p' && m !== '2p' && m !== 'watch')
          throw new RangeError(`start(mode): '1p', '2p' or 'watch' (got ${String(m)})`);
        if (!DIFFICULTIES.includes(d))
          throw new RangeError(`start(mode, difficulty): one of ${DIFFICULTIES.join(', ')}`);
        startGame(m, d);
      },
      menu: () => toMenu(),
      studentCode: studentCode.automation,
      /** The sound bank's status (kept out of state(), which must not change while paused). */
      sound: () => ({
        status: sound.status,
        reason: sound.reason ?? null,
        muted: sound.muted,
        volume: sound.volume,
        music: sound.musicOn,
      }),
    },
  }),
);

pauseWhenHidden(loop, document);
startGame('demo');
loop.start();
