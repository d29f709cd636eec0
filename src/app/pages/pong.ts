/**
 * pong.html: wiring only. The parts, each an object with a lifetime, are built in an order where
 * nothing calls a part that does not exist yet: settings and the address, the session (the game,
 * src/app/pong/session.ts), the screens, the sound, the announcer, the canvas; then the loop,
 * whose callbacks use only those; then what needs the loop (the debug panel, the keys, the
 * buttons, `window.ricochet`). Rules are in src/sim/pong, drawing in src/render/pong.
 */
import { type BugName, type Difficulty, NO_BUGS, PONG_DT } from '../../sim/pong';
import { createCrispCanvas } from '../../render/canvas';
import type { DebugLabel } from '../../render/overlays/pongDebug';
import { drawField } from '../pong/drawField';
import { type PongView, pongView } from '../../render/pong/pongView';
import { byId, revealBuilt } from '../dom';
import { attachLiveDescription } from '../liveDescription';
import { describePong } from '../pong/describe';
import { createKeyboard, keyBelongsToControl } from '../input';
import { createLoop, pauseWhenHidden } from '../loop';
import { wakeOnInput } from '../wakeOnInput';
import { conditionNotice, installGlobalErrorHandler, showNotice } from '../notice';
import { watchReducedMotion } from '../reducedMotion';
import { pageStorage } from '../storage';
import { createAnnouncer, startSentence } from '../pong/announcer';
import { createDebugPanel } from '../pong/debugPanel';
import { attachPaddleDrags } from '../pong/drags';
import { effectiveSettings, openPongSettings, readPongParams } from '../pong/pageConfig';
import { createScreens, screenModel } from '../pong/screens';
import { createPongSession, type Mode } from '../pong/session';
import { installPongHook } from '../pong/hook';
import { createSoundControls } from '../pong/soundControls';
import { attachPongStudentCode } from '../pong/studentCode';
import { attachProjectorButton } from '../pong/projector';
import { attachPhysicsSwitch, demoNote, physicsSentence } from '../pong/physics';
import { attachCompare } from '../pong/compare';
import { attachMenuChoices } from '../pong/menuChoices';
import { offerOffline } from '../offline';
import { attachPongGuide } from '../pong/guide';

offerOffline();
// Read before the page can rewrite its address (the physics switch does).
const search = location.search;

installGlobalErrorHandler();

// Settings (saved choices) and the address (this visit only; never saved).
const settings = openPongSettings(pageStorage());
if (settings.notice) showNotice(settings.notice, { kind: 'warning' });
const params = readPongParams(location.search, settings.value);
if (params.notice) showNotice(params.notice, { kind: 'warning' });
const visit = effectiveSettings(settings.value, params);
let debugOpen = visit.debug;
const save = (patch: Parameters<typeof settings.update>[0]): void => {
  const before = settings.notice;
  settings.update(patch);
  if (settings.notice && settings.notice !== before) {
    showNotice(settings.notice, { kind: 'warning' });
  }
};

// Touch devices get touch hints, not key hints.
const touch = matchMedia('(pointer: coarse)').matches && !matchMedia('(pointer: fine)').matches;
document.documentElement.dataset.input = touch ? 'touch' : 'keys';
let reducedMotion = false;
watchReducedMotion((reduce) => {
  reducedMotion = reduce;
});

const session = createPongSession({
  seed: params.seed ?? Math.floor(Date.now() % 1_000_000),
  target: visit.target,
  difficulty: visit.difficulty,
  traceKeep: 30,
});
const screens = createScreens();
const announcer = createAnnouncer(byId('announce'));
const sound = createSoundControls(settings.value, (choice) => save(choice));
const canvas = byId<HTMLCanvasElement>('canvas');
const crisp = createCrispCanvas(canvas, { container: byId('stage') });
const live = attachLiveDescription(canvas);
// Room under the field for the pause bar, used only when the stage has spare height: a paused
// rally's lower wall is then not under the bar.
const view = (): PongView => pongView(session.game.config, crisp.size, 12, true, screens.barRoom());
let pauseNote: string | null = null;
const frameListeners = new Set<(paused: boolean) => void>();
const behindNotice = conditionNotice("Can't keep up: running slower than real time.");
let debugLabels: DebugLabel[] = [];

const keyboard = createKeyboard(
  document,
  { preventDefault: ['ArrowUp', 'ArrowDown', 'Space'] },
  window,
);
const drags = attachPaddleDrags(canvas, {
  screen: () => session.screen,
  mode: () => session.mode,
  toWorld: (p) => view().screenToWorld(p),
  onPress: () => canvas.focus({ preventScroll: true }),
});

// Student code: the "Your code" panel under the game (src/app/pong/studentCode.ts).
const studentCode = attachPongStudentCode({
  session,
  after: byId('layout'),
  onStep(out) {
    if (session.mode !== 'demo') sound.play(out.events, session.game);
    for (const text of out.announcements) announcer.say(text);
  },
  pause: (reason) => {
    loop.pause('user');
    announcer.say(`Paused: ${reason}`);
  },
});

const loop = createLoop({
  dt: PONG_DT,
  // Paused, the field sleeps (no frames) until an input wakes it (wakeOnInput below).
  settled: () => loop.paused,
  update(dt) {
    const keys = keyboard.sample();
    const out = session.tick(
      { down: keys.down, drags: drags.current(), stillDemo: reducedMotion },
      dt,
    );
    if (session.mode !== 'demo') sound.play(out.events, session.game);
    for (const text of out.announcements) announcer.say(text);
  },
  render(alpha) {
    studentCode.flush();
    debugLabels = drawField(crisp, view(), session, alpha, debugOpen);
    const game = session.game;
    for (const f of frameListeners) f(loop.paused);
    live.offer(() =>
      describePong(game, session.screen, session.mode, loop.paused, session.playerName),
    );
    syncScreens();
  },
  // The loop caps the steps per frame; say so rather than let the game crawl unexplained.
  onBehind: (behind) => behindNotice(behind),
  onPausedChange(paused) {
    if (!paused) {
      pauseNote = null;
      // Resuming after a "Show me" demo brings the game under way back as it was.
      if (session.endDemo()) syncDebug();
    }
    syncScreens();
  },
});

function syncScreens(): void {
  loop.wake(); // what the screens show may change the field's picture too
  screens.sync(
    screenModel({
      screen: session.screen,
      mode: session.mode,
      game: session.game,
      playerName: session.playerName,
      paused: loop.paused,
      pauseReason: loop.pauseReason,
      pauseNote,
      debug: debugOpen,
      touch,
    }),
  );
}

// The debugger panel (it needs the loop for stepping and slow motion).
const panel = createDebugPanel(
  {
    guiHost: byId('gui'),
    bugList: byId('bug-list'),
    model: byId('model'),
    numbers: byId('numbers'),
  },
  {
    setBugs: (b) => {
      session.setBugs(b);
      syncDebug();
    },
    showDemo: (name: BugName) => {
      const text = session.showDemo(name);
      loop.pause('step');
      syncDebug();
      syncScreens();
      announcer.say(text);
    },
    showEngineDemo: (name) => {
      loop.pause('step');
      void physics.showDemo(name).then((text) => {
        syncDebug();
        syncScreens();
        announcer.say(text);
      });
    },
    fastBall: () => session.fastBall(),
    allOff: () => {
      session.setBugs(NO_BUGS);
      syncDebug();
    },
    step: () => loop.step(1),
    setTimeScale: (v) => {
      loop.timeScale = v;
    },
  },
);
// The physics switch (src/app/pong/physics.ts): the engine loads on demand.
const warn = (text: string): void => void showNotice(text, { kind: 'warning' });
const physics = attachPhysicsSwitch({
  session,
  select: byId<HTMLSelectElement>('physics'),
  note: byId('physics-note'),
  notice: warn,
  changed: (p) => {
    announcer.say(physicsSentence(p));
    syncDebug();
  },
});
if (params.physics === 'engine') void physics.set('engine');
function syncDebug(): void {
  loop.wake(); // the debug overlay is drawn on the field
  physics.sync();
  if (debugOpen) {
    panel.sync(session.game, session.bugs, demoNote(session.demo), loop.paused, session.physics);
  }
}
let lastNumbers = 0;
frameListeners.add((paused) => {
  const now = performance.now();
  if (debugOpen && (now - lastNumbers > 100 || paused)) {
    lastNumbers = now;
    panel.numbers(session.game, session.bugs, paused);
  }
});

// Starting, pausing, the debugger, the menu's choices.
function start(mode: Mode, level: Difficulty = session.difficulty): void {
  const text = session.start(mode, level);
  drags.clear();
  pauseNote = null;
  if (loop.paused) loop.resume();
  if (text !== null && mode !== 'demo') {
    announcer.say(touch ? startSentence(mode, level, session.target, true) : text);
    canvas.focus({ preventScroll: true });
  }
  syncScreens();
  syncDebug();
}
function toMenu(): void {
  start('demo');
  byId('start-1p').focus();
}
function togglePause(): void {
  if (session.screen !== 'game' || session.game.phase === 'win') return;
  if (loop.paused) {
    loop.resume();
    announcer.say('Playing');
  } else {
    loop.pause('user');
    announcer.say('Paused');
  }
}
/** The D key and button: the user's choice, so it is saved. */
function toggleDebug(): void {
  showDebug(!debugOpen);
  save({ debug: debugOpen });
}
/** Opens or closes the debugger for this visit (a guide step's set-up: never saved). */
function showDebug(open: boolean): void {
  if (open === debugOpen) return;
  debugOpen = open;
  // Opening the debugger mid-rally pauses it, so no point is lost while the panel opens (at
  // projector widths the panel can push the field out of view).
  if (debugOpen && session.screen === 'game' && session.game.phase === 'play' && !loop.paused) {
    loop.pause('user');
    pauseNote = 'Paused while the debugger opened.';
    announcer.say('Debugger open; paused. P plays on.');
  }
  syncScreens();
  syncDebug();
}
attachMenuChoices(session, save);

byId('start-1p').addEventListener('click', () => start('1p'));
byId('start-2p').addEventListener('click', () => start('2p'));
byId('start-watch').addEventListener('click', () => start('watch'));
byId('again').addEventListener('click', () => {
  session.requestRestart();
  if (loop.paused) loop.resume();
  canvas.focus({ preventScroll: true });
});
byId('to-menu').addEventListener('click', toMenu);
byId('paused-menu').addEventListener('click', toMenu);
byId('resume').addEventListener('click', () => {
  loop.resume();
  canvas.focus({ preventScroll: true });
});
byId('step').addEventListener('click', () => loop.step(1));
byId('btn-pause').addEventListener('click', togglePause);
byId('btn-debug').addEventListener('click', toggleDebug);

attachProjectorButton(byId<HTMLButtonElement>('btn-projector'));

// Keys at the document: a focused control keeps the keys it uses (src/app/input.ts).
// Capture phase, as createKeyboard does: lil-gui stops key events from bubbling out of its panel.
document.addEventListener(
  'keydown',
  (e) => {
    if (e.repeat || keyBelongsToControl(e.target, e.code)) return;
    switch (e.code) {
      case 'KeyP':
      case 'Escape':
        togglePause();
        break;
      case 'KeyD':
        toggleDebug();
        break;
      case 'KeyM':
        announcer.say(sound.toggleMute() ? 'Sound muted' : 'Sound on');
        break;
      case 'Period':
        if (session.screen === 'game') loop.step(1);
        break;
      case 'Enter':
      case 'Space':
        if (session.screen === 'game' && session.game.phase === 'win') {
          e.preventDefault();
          session.requestRestart();
        }
        break;
    }
  },
  true,
);
byId('btn-mute').addEventListener('click', () => {
  // soundControls toggled it; keep the announcement in one place.
  announcer.say(sound.bank.muted ? 'Sound muted' : 'Sound on');
});

// Side by side (src/app/pong/compare.ts): the same serve under both physics; the game waits.
const compare = attachCompare({
  config: () => session.game.config,
  opened: () => {
    if (!loop.paused) loop.pause('user');
    pauseNote = 'Paused for the side-by-side view.';
    syncScreens();
  },
  closed: () => syncScreens(),
  notice: warn,
});

// window.ricochet (docs/architecture.md): src/app/pong/hook.ts.
installPongHook({
  loop,
  session,
  canvas,
  view,
  studentCode,
  sound,
  physics,
  start,
  toMenu,
  debugLabels: () => ({ labels: debugOpen ? debugLabels : [], canvas: crisp.size }),
  compare: compare.automation,
});

start('demo');
// A guide link opens the debugger column before the first frame, not when the guide has loaded,
// so the field is laid out once and does not shrink under the student half a second later.
if (new URLSearchParams(search).has('guide')) showDebug(true);
pauseWhenHidden(loop, document);
wakeOnInput(document, () => loop);
crisp.onResize(() => loop.wake());
loop.start();
// The Worksheet guide (src/app/pong/guide.ts): a step's set-up is never saved. The menu and the
// debugger column (pong.html marks them `data-building`) are shown once the guide is in its
// place, so a guide link's column does not grow, and the menu over a field that has just made
// room for it does not jump, under the student.
void attachPongGuide({
  into: byId('side'),
  search,
  watch: () => start('watch'),
  showDebug,
  showDemo: (n) => {
    announcer.say(session.showDemo(n));
    loop.pause('step');
    syncDebug();
    syncScreens();
  },
}).finally(() => revealBuilt());
