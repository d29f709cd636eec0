/**
 * One Pong session: the mode (the menu's attract game, watch, 1 or 2 players), the screen, the
 * match, the computer players, the debugger's traces and the classic-bug switches, as one object
 * with a lifetime. No DOM, no clock, no audio: `tick(input, dt)` runs one fixed step from a plain
 * input and returns the rule events and the sentences to announce, so unit tests drive it
 * (tests/app/pong/session.test.ts) exactly as the page does.
 */
import {
  type AiState,
  type BallMover,
  BUG_INFO,
  type BugName,
  type Difficulty,
  NO_BUGS,
  type PaddleInput,
  type PongInput,
  type PongBugs,
  type PongEvent,
  type PongState,
  type Side,
  type StepTrace,
  ENGINE_DEMO_INFO,
  type EngineDemo,
  type EngineDemoName,
  bugDemo,
  createAi,
  createPongConfig,
  createPongState,
  stepAi,
  stepPong,
  withBallSpeed,
} from '../../sim/pong';
import { eventSentences, startSentence } from './announcer';

/** demo: the menu's attract mode; watch: computer vs computer on screen (for a class). */
export type Mode = 'demo' | 'watch' | '1p' | '2p';
export type Screen = 'menu' | 'game';

/** A pointer dragging a paddle toward world height `y`. */
export type PaddleDrag = Readonly<{ side: Side; y: number }>;

export type TickInput = Readonly<{
  /** Keyboard codes held now (KeyboardEvent.code). */
  down: ReadonlySet<string>;
  /** Pointer drags in progress. */
  drags?: Iterable<PaddleDrag>;
  /** Reduced motion: the attract game behind the menu holds still. */
  stillDemo?: boolean;
}>;

export type TickResult = Readonly<{
  events: readonly PongEvent[];
  /** Sentences for the screen reader's live region, in order. */
  announcements: readonly string[];
  /** False when nothing ran (the attract game held still). */
  stepped: boolean;
}>;

export type SessionOptions = Readonly<{
  /** The first seed; each new game takes the next. */
  seed: number;
  /** First to this many points (1p, 2p and watch; the attract game plays to 11). */
  target: number;
  difficulty: Difficulty;
  /** How many step traces the debugger keeps (fewer with reduced motion). */
  traceKeep: number;
}>;

type Ai = Readonly<{ left: AiState | null; right: AiState | null }>;
/** Which physics moves the ball: the hand-written sweep (src/sim/pong/ball.ts) or a real engine
 * (a BallMover, src/sim/pong/engine.ts, loaded on demand by src/app/pong/physics.ts). */
export type Physics = 'hand-written' | 'engine';
type Engine = Readonly<{ physics: Physics; mover: BallMover | null }>;
type Saved = Readonly<{
  mode: Mode;
  screen: Screen;
  game: PongState;
  ai: Ai;
  bugs: PongBugs;
  engine: Engine;
}>;
const HAND_WRITTEN: Engine = { physics: 'hand-written', mover: null };

export type PongSession = ReturnType<typeof createPongSession>;

function keyAxis(down: ReadonlySet<string>, up: string, dn: string): number {
  return (down.has(up) ? 1 : 0) - (down.has(dn) ? 1 : 0);
}

/** A new session showing the menu with its attract game running. */
export function createPongSession(options: SessionOptions) {
  let seed = options.seed;
  let target = options.target;
  let difficulty = options.difficulty;
  let mode: Mode = 'demo';
  let screen: Screen = 'menu';
  let bugs: PongBugs = { ...NO_BUGS };
  let game: PongState = createPongState({ seed, config: { targetScore: 11 } });
  let prev: PongState = game;
  let ai: Ai = {
    left: createAi('left', 'medium', seed + 1),
    right: createAi('right', 'hard', seed + 2),
  };
  let traces: StepTrace[] = [];
  let restartRequested = false;
  let stepper: ((input: PongInput, dt: number) => boolean) | null = null;
  let demo: { name: BugName | EngineDemoName; watch: string; before: Saved } | null = null;
  let engine: Engine = HAND_WRITTEN;
  const saved = (): Saved => demo?.before ?? { mode, screen, game, ai, bugs, engine };
  /** Loads a demo's moment (the game under way is kept aside; endDemo brings it back). */
  const loadDemo = (name: BugName | EngineDemoName, watch: string, state: PongState): void => {
    demo = { name, watch, before: saved() };
    if (screen === 'menu') {
      mode = '2p';
      screen = 'game';
    }
    game = state;
    prev = game;
    traces = [];
  };

  const playerName = (side: Side): string =>
    mode === '1p' ? (side === 'left' ? 'You' : 'The computer') : side === 'left' ? 'Left' : 'Right';

  /** The bookkeeping after a step: state, traces and the sentences to announce. */
  const record = (
    out: Readonly<{ state: PongState; events: readonly PongEvent[] }>,
    restart: boolean,
  ): TickResult => {
    prev = game;
    game = out.state;
    if (game.trace) {
      traces.push(game.trace);
      if (traces.length > options.traceKeep) traces.splice(0, traces.length - options.traceKeep);
    }
    if (out.events.some((e) => e.type === 'score' || e.type === 'serve')) traces = [];
    const announcements: string[] = [];
    if (mode !== 'demo') {
      if (restart) announcements.push(`New game: first to ${game.config.targetScore}.`);
      announcements.push(...eventSentences(out.events, mode, playerName));
    }
    return { events: out.events, announcements, stepped: true };
  };

  const humanInput = (side: Side, input: TickInput): PaddleInput => {
    for (const d of input.drags ?? []) if (d.side === side) return { axis: 0, target: d.y };
    const down = input.down;
    const axis =
      mode === '1p'
        ? Math.max(
            -1,
            Math.min(1, keyAxis(down, 'KeyW', 'KeyS') + keyAxis(down, 'ArrowUp', 'ArrowDown')),
          )
        : side === 'left'
          ? keyAxis(down, 'KeyW', 'KeyS')
          : keyAxis(down, 'ArrowUp', 'ArrowDown');
    return { axis, target: null };
  };

  const session = {
    get mode(): Mode {
      return mode;
    },
    get screen(): Screen {
      return screen;
    },
    get game(): PongState {
      return game;
    },
    /** The state one step before `game` (for drawing between steps). */
    get prev(): PongState {
      return prev;
    },
    get traces(): readonly StepTrace[] {
      return traces;
    },
    get bugs(): PongBugs {
      return bugs;
    },
    get difficulty(): Difficulty {
      return difficulty;
    },
    get target(): number {
      return target;
    },
    /** The physics moving the ball now. */
    get physics(): Physics {
      return engine.physics;
    },
    /** The "Show me" demo on screen (its bug and what to watch), or null. */
    get demo(): Readonly<{ name: BugName | EngineDemoName; watch: string }> | null {
      return demo && { name: demo.name, watch: demo.watch };
    },
    playerName,

    /** Starts a game (or, with 'demo', the menu's attract game). Returns what to announce. */
    start(next: Mode, level: Difficulty = difficulty): string | null {
      // A demo's own engine (e.g. the tunnelling demo's dynamic paddles) never outlives it.
      if (demo) engine = demo.before.engine;
      demo = null;
      mode = next;
      difficulty = level;
      screen = next === 'demo' ? 'menu' : 'game';
      seed++;
      game = createPongState({
        seed,
        config: { targetScore: next === 'demo' ? 11 : target, bugs },
      });
      prev = game;
      traces = [];
      restartRequested = false;
      ai =
        next === 'demo' || next === 'watch'
          ? {
              left: createAi('left', 'medium', seed + 1),
              right: createAi('right', 'hard', seed + 2),
            }
          : next === '1p'
            ? { left: null, right: createAi('right', level, seed + 1) }
            : { left: null, right: null };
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
      if (mode === 'demo' && input.stillDemo)
        return { events: [], announcements: [], stepped: false };
      let left: PaddleInput;
      let right: PaddleInput;
      let nextAi = ai;
      if (ai.left && !demo) {
        const a = stepAi(ai.left, game, dt);
        left = a.input;
        nextAi = { ...nextAi, left: a.ai };
      } else {
        left = ai.left ? { axis: 0, target: null } : humanInput('left', input);
      }
      if (ai.right && !demo) {
        const a = stepAi(ai.right, game, dt);
        right = a.input;
        nextAi = { ...nextAi, right: a.ai };
      } else {
        right = ai.right ? { axis: 0, target: null } : humanInput('right', input);
      }
      ai = nextAi;
      const restart = game.phase === 'win' && (restartRequested || mode === 'demo');
      restartRequested = false;
      if (stepper?.({ left, right, restart }, dt)) {
        // The code worker takes this step (student code); its answer comes back
        // through applyStep, which does the same bookkeeping as a local step.
        return { events: [], announcements: [], stepped: true };
      }
      const options = engine.mover ? { mover: engine.mover } : {};
      return record(stepPong(game, { left, right, restart }, dt, options), restart);
    },

    /**
     * Lets another stepper take the match's fixed steps (the student-code worker): `take`
     * returns true when it takes the step; null gives the steps back to the built-in rules.
     */
    setStepper(take: ((input: PongInput, dt: number) => boolean) | null): void {
      stepper = take;
    },

    /** A step run elsewhere (see setStepper) becomes the session's state, with its events. */
    applyStep(state: PongState, events: readonly PongEvent[]): TickResult {
      return record({ state, events }, false);
    },

    /** Turns the classic-bug switches to `next` (the match goes on with them). */
    setBugs(next: PongBugs): void {
      bugs = { ...next };
      // The classic bugs live in the hand-written rules: switching one on leaves the engine.
      if (Object.values(bugs).some(Boolean)) engine = HAND_WRITTEN;
      game = { ...game, config: createPongConfig({ ...game.config, bugs }) };
      prev = { ...prev, config: game.config };
    },

    /**
     * Loads the "Show me" moment for `name`, paused by the page. The game under way is kept aside
     * and comes back as it was (mode, computer, score, switches) when the demo ends (the page
     * calls endDemo when play resumes): a demo never turns a 1-player game into a 2-player one,
     * resets the score or leaves the demo's bug on.
     */
    showDemo(name: BugName): string {
      const d = bugDemo(name, saved().game.config);
      loadDemo(name, d.watch, d.state);
      bugs = { ...d.bugs };
      // The classic bugs are the hand-written rules' (the discrete path of ball.ts).
      engine = HAND_WRITTEN;
      return `${BUG_INFO[name].label}: ${d.watch}`;
    },

    /**
     * Loads an engine "Show me" moment (src/sim/pong/engineDemos.ts) moved by `mover` (built by
     * the page with the demo's engine options), paused by the page; kept aside and brought back
     * as showDemo's are. With `mover` null the same moment runs on the hand-written rules.
     */
    showEngineDemo(d: EngineDemo, mover: BallMover | null): string {
      loadDemo(d.name, d.watch, d.state);
      bugs = { ...NO_BUGS };
      engine = mover ? { physics: 'engine', mover } : HAND_WRITTEN;
      return `${ENGINE_DEMO_INFO[d.name].label}: ${d.watch}`;
    },

    /**
     * Switches the physics for the match under way (and the next ones): `mover` null is the
     * hand-written rules. The engine takes the ball as it is now. The classic-bug switches are
     * the hand-written rules' own, so the engine turns them off.
     */
    setPhysics(mover: BallMover | null): void {
      engine = mover ? { physics: 'engine', mover } : HAND_WRITTEN;
      if (mover && Object.values(bugs).some(Boolean)) session.setBugs(NO_BUGS);
    },

    /** Ends a demo: the game kept aside comes back. Returns false when no demo was on. */
    endDemo(): boolean {
      if (!demo) return false;
      const b = demo.before;
      demo = null;
      mode = b.mode;
      screen = b.screen;
      game = b.game;
      prev = game;
      ai = b.ai;
      bugs = b.bugs;
      engine = b.engine;
      traces = [];
      return true;
    },

    /** The "fast ball" tool: the ball at 150 units/s in its direction. */
    fastBall(): void {
      game = withBallSpeed(game, 150);
      prev = game;
    },
  };
  return session;
}
