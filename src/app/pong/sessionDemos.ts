/**
 * The "Show me" demos of a Pong session: a demo loads a staged moment (a classic bug, or an
 * engine's failure) and keeps the game under way aside; ending it brings that game back as it
 * was (mode, computer, score, switches, physics). A demo never turns a 1-player game into a
 * 2-player one, resets the score, or leaves its bug or its engine on.
 */
import {
  type BallMover,
  BUG_INFO,
  type BugName,
  ENGINE_DEMO_INFO,
  type EngineDemo,
  type EngineDemoName,
  NO_BUGS,
  type PongBugs,
  type PongState,
  type StepTrace,
  bugDemo,
} from '../../sim/pong';
import type { Ai, Mode } from './paddleInputs';
import { type Engine, HAND_WRITTEN } from './sessionRules';

export type Screen = 'menu' | 'game';

/** What a demo keeps aside and gives back. */
export type Play = {
  mode: Mode;
  screen: Screen;
  game: PongState;
  ai: Ai;
  bugs: PongBugs;
  engine: Engine;
};

/** The session's play and the demo on screen; the session owns one and passes it here. */
export type DemoHost = Play & {
  /** The state one step before `game` (for drawing between steps). */
  prev: PongState;
  traces: StepTrace[];
  demo: { name: BugName | EngineDemoName; watch: string; before: Play } | null;
};

/** The play a demo would keep aside (a demo on screen keeps the one from before it). */
export function playUnderway(s: DemoHost): Play {
  return (
    s.demo?.before ?? {
      mode: s.mode,
      screen: s.screen,
      game: s.game,
      ai: s.ai,
      bugs: s.bugs,
      engine: s.engine,
    }
  );
}

function load(s: DemoHost, name: BugName | EngineDemoName, watch: string, state: PongState): void {
  s.demo = { name, watch, before: playUnderway(s) };
  if (s.screen === 'menu') {
    s.mode = '2p';
    s.screen = 'game';
  }
  s.game = state;
  s.prev = state;
  s.traces = [];
}

/** Loads the classic bug `name`'s moment; returns what to announce. */
export function showBugDemo(s: DemoHost, name: BugName): string {
  const d = bugDemo(name, playUnderway(s).game.config);
  load(s, name, d.watch, d.state);
  s.bugs = { ...d.bugs };
  // The classic bugs are the hand-written rules' (the discrete path of ball.ts).
  s.engine = HAND_WRITTEN;
  return `${BUG_INFO[name].label}: ${d.watch}`;
}

/** Loads an engine demo moved by `mover` (null: the same moment on the hand-written rules). */
export function showEngineDemo(s: DemoHost, d: EngineDemo, mover: BallMover | null): string {
  load(s, d.name, d.watch, d.state);
  s.bugs = { ...NO_BUGS };
  s.engine = mover ? { physics: 'engine', mover } : HAND_WRITTEN;
  return `${ENGINE_DEMO_INFO[d.name].label}: ${d.watch}`;
}

/** Ends a demo: the game kept aside comes back. False when no demo was on. */
export function endDemo(s: DemoHost): boolean {
  if (!s.demo) return false;
  const b = s.demo.before;
  s.demo = null;
  Object.assign(s, b);
  s.prev = b.game;
  s.traces = [];
  return true;
}
