/**
 * One Pong session: the mode (the menu's attract game, watch, 1 or 2 players), the screen, the
 * match, the computer players, the debugger's traces and the classic-bug switches, as one object
 * with a lifetime. No DOM, no clock, no audio: `tick(input, dt)` runs one fixed step from a plain
 * input and returns the rule events and the sentences to announce, so unit tests drive it
 * (tests/app/pong/session.test.ts) exactly as the page does. Who moves the paddles is
 * ./paddleInputs.ts; the "Show me" demos are ./sessionDemos.ts.
 */
import {
  type BallMover,
  type BugName,
  type Difficulty,
  type EngineDemo,
  type EngineDemoName,
  NO_BUGS,
  type PongInput,
  type PongBugs,
  type PongEvent,
  type PongState,
  type Side,
  type StepTrace,
  createPongState,
  stepPong,
  withBallSpeed,
} from '../../sim/pong';
import { playerName, startSentence } from './announcer';
import { type TickResult, recordStep } from './stepRecord';
import { type HumanInput, type Mode, aiFor, paddleInputs } from './paddleInputs';
import { type DemoHost, type Screen, endDemo, showBugDemo, showEngineDemo } from './sessionDemos';
import { HAND_WRITTEN, type Physics, setBugs, setPhysics } from './sessionRules';

export type { Mode, PaddleDrag } from './paddleInputs';
export type { Screen } from './sessionDemos';
export type { Physics } from './sessionRules';

export type TickInput = HumanInput &
  Readonly<{
    /** Reduced motion: the attract game behind the menu holds still. */
    stillDemo?: boolean;
  }>;

export type { TickResult } from './stepRecord';

export type SessionOptions = Readonly<{
  /** The first seed; each new game takes the next. */
  seed: number;
  /** First to this many points (1p, 2p and watch; the attract game plays to 11). */
  target: number;
  difficulty: Difficulty;
  /** How many step traces the debugger keeps (fewer with reduced motion). */
  traceKeep: number;
}>;

export type PongSession = ReturnType<typeof createPongSession>;

/** Another stepper for the match's steps (the student-code worker); true when it takes one. */
type Stepper = (input: PongInput, dt: number) => boolean;

const NOTHING_RAN: TickResult = { events: [], announcements: [], stepped: false };

/** True when a tick in `mode` with `stillDemo` runs nothing: the menu's attract game held still. */
export function attractHeldStill(mode: Mode, stillDemo: boolean): boolean {
  return mode === 'demo' && stillDemo;
}

/** A new session showing the menu with its attract game running. */
export function createPongSession(options: SessionOptions) {
  let seed = options.seed;
  let target = options.target;
  let difficulty = options.difficulty;
  let restartRequested = false;
  let stepper: Stepper | null = null;
  const game = createPongState({ seed, config: { targetScore: 11 } });
  const s: DemoHost = {
    mode: 'demo',
    screen: 'menu',
    bugs: { ...NO_BUGS },
    game,
    prev: game,
    ai: aiFor('demo', 'medium', seed),
    traces: [],
    demo: null,
    engine: HAND_WRITTEN,
  };

  const nameOf = (side: Side): string => playerName(s.mode, side);
  const record = (
    out: Readonly<{ state: PongState; events: readonly PongEvent[] }>,
    restart: boolean,
  ): TickResult => recordStep(s, out, { restart, traceKeep: options.traceKeep, nameOf });

  const session = {
    get mode(): Mode {
      return s.mode;
    },
    get screen(): Screen {
      return s.screen;
    },
    get game(): PongState {
      return s.game;
    },
    /** The state one step before `game` (for drawing between steps). */
    get prev(): PongState {
      return s.prev;
    },
    get traces(): readonly StepTrace[] {
      return s.traces;
    },
    get bugs(): PongBugs {
      return s.bugs;
    },
    get difficulty(): Difficulty {
      return difficulty;
    },
    get target(): number {
      return target;
    },
    /** The physics moving the ball now. */
    get physics(): Physics {
      return s.engine.physics;
    },
    /** The "Show me" demo on screen (its bug and what to watch), or null. */
    get demo(): Readonly<{ name: BugName | EngineDemoName; watch: string }> | null {
      return s.demo && { name: s.demo.name, watch: s.demo.watch };
    },
    playerName: nameOf,

    /** Starts a game (or, with 'demo', the menu's attract game). Returns what to announce. */
    start(next: Mode, level: Difficulty = difficulty): string | null {
      // A demo's own engine (e.g. the tunnelling demo's dynamic paddles) never outlives it.
      if (s.demo) s.engine = s.demo.before.engine;
      s.demo = null;
      s.mode = next;
      difficulty = level;
      s.screen = next === 'demo' ? 'menu' : 'game';
      seed++;
      const config = { targetScore: next === 'demo' ? 11 : target, bugs: s.bugs };
      s.game = createPongState({ seed, config });
      s.prev = s.game;
      s.traces = [];
      restartRequested = false;
      s.ai = aiFor(next, level, seed);
      return next === 'demo' ? null : startSentence(next, level, target);
    },

    /** The score to play to in the next game started (not the one under way). */
    setTarget(n: number): void {
      target = n;
    },
    setDifficulty(level: Difficulty): void {
      difficulty = level;
    },

    /** In phase 'win', the next tick starts a new match. */
    requestRestart(): void {
      restartRequested = true;
    },

    tick(input: TickInput, dt: number): TickResult {
      if (attractHeldStill(s.mode, input.stillDemo === true)) return NOTHING_RAN;
      const paddles = paddleInputs(s.ai, s.game, input, s.mode, s.demo !== null, dt);
      s.ai = paddles.ai;
      const restart = s.game.phase === 'win' && (restartRequested || s.mode === 'demo');
      restartRequested = false;
      const step: PongInput = { left: paddles.left, right: paddles.right, restart };
      // The code worker takes this step (student code); its answer comes back through
      // applyStep, which does the same bookkeeping as a local step.
      if (stepper?.(step, dt)) return { events: [], announcements: [], stepped: true };
      const moved = s.engine.mover ? { mover: s.engine.mover } : {};
      return record(stepPong(s.game, step, dt, moved), restart);
    },

    /**
     * Lets another stepper take the match's fixed steps (the student-code worker): `take`
     * returns true when it takes the step; null gives the steps back to the built-in rules.
     */
    setStepper(take: Stepper | null): void {
      stepper = take;
    },

    /** A step run elsewhere (see setStepper) becomes the session's state, with its events. */
    applyStep(state: PongState, events: readonly PongEvent[]): TickResult {
      return record({ state, events }, false);
    },

    /** Turns the classic-bug switches to `next` (the match goes on with them). */
    setBugs: (next: PongBugs): void => setBugs(s, next),

    /** Loads the "Show me" moment for `name`, paused by the page (see ./sessionDemos.ts). */
    showDemo: (name: BugName): string => showBugDemo(s, name),

    /**
     * Loads an engine "Show me" moment (src/sim/pong/engineDemos.ts) moved by `mover` (built by
     * the page with the demo's engine options), paused by the page; kept aside and brought back
     * as showDemo's are. With `mover` null the same moment runs on the hand-written rules.
     */
    showEngineDemo: (d: EngineDemo, mover: BallMover | null): string => showEngineDemo(s, d, mover),

    /**
     * Switches the physics for the match under way (and the next ones): `mover` null is the
     * hand-written rules. The engine takes the ball as it is now. The classic-bug switches are
     * the hand-written rules' own, so the engine turns them off.
     */
    setPhysics: (mover: BallMover | null): void => setPhysics(s, mover),

    /** Ends a demo (the page calls it when play resumes). False when no demo was on. */
    endDemo: (): boolean => endDemo(s),

    /** The "fast ball" tool: the ball at 150 units/s in its direction. */
    fastBall(): void {
      s.game = withBallSpeed(s.game, 150);
      s.prev = s.game;
    },
  };
  return session;
}
