/**
 * The Pong page's flow: the loop (its fixed steps tick the session; each frame draws the field,
 * describes it and syncs the screens), the student's code that can take the steps, and what
 * moves the page between its states: start a mode, back to the menu, pause, the debugger open
 * or closed, a "Show me" demo. Parts built later (the debugger) subscribe to `onDebugSync`
 * and `onFrame` rather than being called by name, so nothing here reaches a part not built yet.
 */
import { type BugName, type Difficulty, PONG_DT } from '../../sim/pong';
import type { DebugLabel } from '../../render/overlays/pongDebug';
import { byId } from '../dom';
import { createLoop } from '../loop';
import { conditionNotice } from '../notice';
import { startSentence } from './announcer';
import { describePong } from './describe';
import { drawField } from './drawField';
import type { PongBase } from './pageBase';
import { screenModel } from './screens';
import { type Mode, attractHeldStill } from './session';
import { attachPongStudentCode } from './studentCode';

export type PongFlow = ReturnType<typeof createPongFlow>;

export function createPongFlow(b: PongBase) {
  const { session, announcer, sound } = b;
  const view = { debugOpen: b.visit.debug, pauseNote: null as string | null };
  let debugLabels: DebugLabel[] = [];
  const frameFns: Array<(paused: boolean) => void> = [];
  const debugFns: Array<() => void> = [];
  const behindNotice = conditionNotice("Can't keep up: running slower than real time.");
  const played = (out: ReturnType<typeof session.tick>): void => {
    if (session.mode !== 'demo') sound.play(out.events, session.game);
    for (const text of out.announcements) announcer.say(text);
  };

  // Student code: the "Your code" panel under the game (./studentCode.ts).
  const studentCode = attachPongStudentCode({
    session,
    after: byId('layout'),
    onStep: played,
    pause: (reason) => {
      loop.pause('user');
      announcer.say(`Paused: ${reason}`);
    },
  });

  const loop = createLoop({
    dt: PONG_DT,
    // Paused, or the menu's attract game held still by reduced motion, the field sleeps (no
    // frames) until an input or a change of the preference wakes it (page.ts).
    settled: () => loop.paused || attractHeldStill(session.mode, b.motion.reduced),
    update(dt) {
      const down = b.keyboard.sample().down;
      played(session.tick({ down, drags: b.drags.current(), stillDemo: b.motion.reduced }, dt));
    },
    render(alpha) {
      studentCode.flush();
      debugLabels = drawField(b.crisp, b.view(), session, alpha, view.debugOpen);
      const game = session.game;
      for (const f of frameFns) f(loop.paused);
      b.live.offer(() =>
        describePong(game, session.screen, session.mode, loop.paused, session.playerName),
      );
      syncScreens();
    },
    // The loop caps the steps per frame; say so rather than let the game crawl unexplained.
    onBehind: (behind) => behindNotice(behind),
    onPausedChange(paused) {
      if (!paused) {
        view.pauseNote = null;
        // Resuming after a "Show me" demo brings the game under way back as it was.
        if (session.endDemo()) syncDebug();
      }
      syncScreens();
    },
  });

  function syncScreens(): void {
    loop.wake(); // what the screens show may change the field's picture too
    b.screens.sync(
      screenModel({
        screen: session.screen,
        mode: session.mode,
        game: session.game,
        playerName: session.playerName,
        paused: loop.paused,
        pauseReason: loop.pauseReason,
        pauseNote: view.pauseNote,
        debug: view.debugOpen,
        touch: b.touch,
      }),
    );
  }
  function syncDebug(): void {
    loop.wake(); // the debug overlay is drawn on the field
    for (const f of debugFns) f();
  }
  /** Opens or closes the debugger for this visit (a guide step's set-up: never saved). */
  function showDebug(open: boolean): void {
    if (open === view.debugOpen) return;
    view.debugOpen = open;
    // Opening the debugger mid-rally pauses it, so no point is lost while the panel opens (at
    // projector widths the panel can push the field out of view).
    if (open && session.screen === 'game' && session.game.phase === 'play' && !loop.paused) {
      loop.pause('user');
      view.pauseNote = 'Paused while the debugger opened.';
      announcer.say('Debugger open; paused. P plays on.');
    }
    syncScreens();
    syncDebug();
  }
  const start = (mode: Mode, level: Difficulty = session.difficulty): void => {
    const text = session.start(mode, level);
    b.drags.clear();
    view.pauseNote = null;
    if (loop.paused) loop.resume();
    if (text !== null && mode !== 'demo') {
      announcer.say(b.touch ? startSentence(mode, level, session.target, true) : text);
      b.canvas.focus({ preventScroll: true });
    }
    syncScreens();
    syncDebug();
  };
  return {
    loop,
    studentCode,
    get debugOpen() {
      return view.debugOpen;
    },
    debugLabels: () => ({ labels: view.debugOpen ? debugLabels : [], canvas: b.crisp.size }),
    /** Called after every frame with whether the loop is paused. */
    onFrame: (fn: (paused: boolean) => void) => void frameFns.push(fn),
    /** Called whenever what the debugger shows may have changed. */
    onDebugSync: (fn: () => void) => void debugFns.push(fn),
    syncScreens,
    syncDebug,
    showDebug,
    /** The D key and button: the user's choice, so it is saved. */
    toggleDebug(): void {
      showDebug(!view.debugOpen);
      b.save({ debug: view.debugOpen });
    },
    /** A reason the game waits (the side-by-side view), shown on the pause bar. */
    pauseFor(note: string): void {
      if (!loop.paused) loop.pause('user');
      view.pauseNote = note;
      syncScreens();
    },
    start,
    toMenu(): void {
      start('demo');
      byId('start-1p').focus();
    },
    togglePause(): void {
      if (session.screen !== 'game' || session.game.phase === 'win') return;
      if (loop.paused) {
        loop.resume();
        announcer.say('Playing');
      } else {
        loop.pause('user');
        announcer.say('Paused');
      }
    },
    /** The classic bug `name`'s "Show me" moment, paused; returns what it says to watch. */
    showDemo(name: BugName): string {
      const text = session.showDemo(name);
      loop.pause('step');
      syncDebug();
      syncScreens();
      return text;
    },
  };
}
