/**
 * The Pong page as one object with a lifetime, built in stages where nothing calls a part that
 * does not exist yet: the settings, the address and the session (./pageBase.ts); the loop and
 * the page's flow (./pageFlow.ts); the debugger column (./pageDebugger.ts); the buttons and keys
 * (./pageControls.ts); the side-by-side view and `window.ricochet`; then it starts.
 */
import { byId, revealBuilt } from '../dom';
import { pauseWhenHidden } from '../pauseWhenHidden';
import { watchReducedMotion } from '../reducedMotion';
import { wakeOnInput } from '../wakeOnInput';
import { attachCompare } from './compare';
import { attachPongGuide } from './guide';
import { installPongHook } from './hook';
import { openPongBase } from './pageBase';
import { attachPongControls } from './pageControls';
import { attachPongDebugger } from './pageDebugger';
import { createPongFlow } from './pageFlow';

/** Builds and starts pong.html's game; `search` is the address as the page was opened. */
export function startPongPage(doc: Document, search: string): void {
  const b = openPongBase(doc, search);
  const flow = createPongFlow(b);
  const { session, loop } = { session: b.session, loop: flow.loop };
  const physics = attachPongDebugger(b, flow);
  if (b.params.physics === 'engine') void physics.set('engine');
  attachPongControls(doc, b, flow);

  // Side by side (./compare.ts): the same serve under both physics; the game waits.
  const compare = attachCompare({
    config: () => session.game.config,
    opened: () => flow.pauseFor('Paused for the side-by-side view.'),
    closed: () => flow.syncScreens(),
    notice: b.warn,
  });
  // window.ricochet (docs/hook.md): ./hook.ts.
  installPongHook({
    loop,
    session,
    canvas: b.canvas,
    view: b.view,
    studentCode: flow.studentCode,
    sound: b.sound,
    physics,
    start: flow.start,
    toMenu: flow.toMenu,
    debugLabels: flow.debugLabels,
    compare: compare.automation,
  });

  flow.start('demo');
  // A guide link opens the debugger column before the first frame, not when the guide has
  // loaded, so the field is laid out once and does not shrink under the student half a second
  // later.
  if (new URLSearchParams(search).has('guide')) flow.showDebug(true);
  pauseWhenHidden(loop, doc);
  wakeOnInput(doc, () => loop);
  b.crisp.onResize(() => loop.wake());
  watchReducedMotion(() => loop.wake());
  loop.start();
  // The Worksheet guide (./guide.ts): a step's set-up is never saved. The menu and the debugger
  // column (pong.html marks them `data-building`) are shown once the guide is in its place, so
  // a guide link's column does not grow, and the menu over a field that has just made room for
  // it does not jump, under the student.
  void attachPongGuide({
    into: byId('side'),
    search,
    watch: () => flow.start('watch'),
    showDebug: flow.showDebug,
    showDemo: (n) => b.announcer.say(flow.showDemo(n)),
  }).finally(() => revealBuilt());
}
