/**
 * Side by side: the same serve played twice, once by the hand-written rules
 * and once by an engine, with the same computer players (same difficulty and seeds), and what
 * each run did counted: the trajectory, the speed drift (how far the ball's speed changed in
 * steps where no paddle touched it — the rules change speed only at a paddle, so by hand it is
 * 0 up to rounding) and the missed hits (the ball's centre crossed a paddle's face between its
 * ends and came out behind it without a front hit: a tunnel; watchPaddle). Pure: the page draws
 * it.
 */
import type { Aabb, Vec2 } from '../../physics';
import { type AiState, createAi, stepAi } from './ai';
import { type PongConfig, createPongConfig } from './config';
import type { EngineDemoOptions } from './engineDemos';
import { type PongStepOptions, stepPong } from './rules';
import {
  type Contact,
  type PongState,
  type Side,
  createPongState,
  paddleBox,
  servePosition,
} from './state';

export type CompareServe = 'shallow' | 'fast' | 'tunnel' | 'seeded';

export const COMPARE_SERVES: readonly Readonly<{
  id: CompareServe;
  label: string;
  /** What to look for, one sentence. */
  look: string;
}>[] = [
  {
    id: 'shallow',
    label: 'Shallow (velocity threshold)',
    look: 'The engine’s ball sticks flat to the top wall (its 0.8 units/s bounce is below Box2D’s 1 unit/s threshold); the hand-written one bounces off.',
  },
  {
    id: 'tunnel',
    label: 'Fast, dynamic paddles (no bullet)',
    look: 'The engine’s ball goes through the left paddle (a missed hit); the hand-written sweep hits it.',
  },
  {
    id: 'fast',
    label: 'Very fast (maxTranslation)',
    look: 'The engine caps the ball at 2 units a step (240 units/s): it falls behind the hand-written ball at once.',
  },
  {
    id: 'seeded',
    label: 'Ordinary serve',
    look: 'An ordinary rally: the two agree closely, until a small difference reaches a paddle.',
  },
];

/** The serve's starting state (phase 'play') and the engine options it is meant for. */
export function compareStart(
  serve: CompareServe,
  config: PongConfig,
  seed = 1,
): Readonly<{ state: PongState; engine: EngineDemoOptions }> {
  // The classic bugs are off: both sides play the correct rules of their physics.
  config = createPongConfig({ ...config, bugs: {} });
  const base = createPongState({ config, seed, firstServer: 'left' });
  const r = config.ballRadius;
  const top = config.height / 2;
  let engine: EngineDemoOptions = { bullet: false, paddleBody: 'kinematic' };
  let position: Vec2;
  let velocity: Vec2;
  switch (serve) {
    case 'shallow':
      position = { x: -4, y: top - r - 0.5 };
      velocity = { x: 7, y: 0.8 };
      break;
    case 'tunnel':
      engine = { bullet: false, paddleBody: 'dynamic' };
      position = { x: 0, y: 0.2 };
      velocity = { x: -150, y: 0 };
      break;
    case 'fast':
      position = { x: -4, y: -1 };
      velocity = { x: 300, y: 20 };
      break;
    case 'seeded':
      position = servePosition(config, 'left');
      velocity = { x: config.serveSpeed * 0.95, y: config.serveSpeed * 0.31 };
      break;
  }
  return {
    engine,
    state: {
      ...base,
      phase: 'play',
      countdown: 0,
      ball: { position, velocity, radius: r },
      paddles: [paddleBox(config, 'left', 0), paddleBox(config, 'right', 0)],
    },
  };
}

/**
 * One paddle's watch for a miss, updated each step: the ball is `armed` once its centre crosses
 * the paddle's front face at a height within the paddle's ends (it should have been hit there)
 * in a step with no front hit by that paddle; an armed ball that then ends more than r behind the
 * back face is a missed hit (a tunnel, whether the engine reported a touch or not); back in
 * front of the face, the watch is cleared. Returns the new watch and whether a miss happened.
 */
export function watchPaddle(
  armed: boolean,
  side: Side,
  box: Aabb,
  from: Vec2,
  to: Vec2,
  r: number,
  contacts: readonly Contact[],
): Readonly<{ armed: boolean; missed: boolean }> {
  const s = side === 'left' ? 1 : -1; // the field is toward +s
  const front = side === 'left' ? box.max.x : box.min.x;
  const back = side === 'left' ? box.min.x : box.max.x;
  const hit = contacts.some((c) => c.kind === 'paddle' && c.target === side && c.face === 'front');
  let next = armed && !hit;
  if (!hit && (from.x - front) * s >= 0 && (to.x - front) * s < 0) {
    const t = (front - from.x) / (to.x - from.x);
    const y = from.y + t * (to.y - from.y);
    if (y >= box.min.y && y <= box.max.y) next = true;
  }
  if (next && (back - to.x) * s > r) return { armed: false, missed: true };
  if ((to.x - front) * s >= 0) next = false;
  return { armed: next, missed: false };
}

/** A run stops after a point or this many steps (10 s at 120 steps a second). */
export const COMPARE_MAX_STEPS = 1200;

export type CompareStats = Readonly<{
  /** Σ (|v| after − |v| before) over steps with no paddle contact (units/s). */
  speedDrift: number;
  missedHits: number;
  paddleHits: number;
  /** The ball's centre through the run: each step's path (with its contact points). */
  path: readonly Vec2[];
  steps: number;
  /** True once a point was scored (the run stops there). */
  done: boolean;
}>;

export type CompareRun = Readonly<{
  state: PongState;
  ai: readonly [AiState, AiState];
  /** Each paddle's miss watch (see watchPaddle). */
  armed: readonly [boolean, boolean];
}> &
  CompareStats;

/** A run from `state` with medium computer players seeded by `seed` (equal in both runs). */
export function createCompareRun(state: PongState, seed = 1): CompareRun {
  return {
    state,
    ai: [createAi('left', 'medium', seed + 1), createAi('right', 'medium', seed + 2)],
    armed: [false, false],
    speedDrift: 0,
    missedHits: 0,
    paddleHits: 0,
    path: [state.ball.position],
    steps: 0,
    done: false,
  };
}

const speedOf = (v: Vec2): number => Math.hypot(v.x, v.y);

/** One fixed step of a run (no-op once done); `options.mover` chooses the physics. */
export function stepCompareRun(
  run: CompareRun,
  dt: number,
  options: PongStepOptions = {},
): CompareRun {
  if (run.done) return run;
  const l = stepAi(run.ai[0], run.state, dt);
  const r = stepAi(run.ai[1], run.state, dt);
  const out = stepPong(run.state, { left: l.input, right: r.input }, dt, options);
  const trace = out.state.trace;
  const before = run.state.ball;
  const scored = out.events.some((e) => e.type === 'score');
  let { speedDrift, missedHits, paddleHits } = run;
  let path = run.path;
  let armed = run.armed;
  if (trace) {
    const contacts = trace.contacts;
    const hits = contacts.filter((c) => c.kind === 'paddle').length;
    paddleHits += hits;
    // (A scoring step is left out: the state's ball is already back at the serve.)
    if (hits === 0 && !scored) {
      speedDrift += speedOf(out.state.ball.velocity) - speedOf(before.velocity);
    }
    const ends = out.state.paddles;
    const watch = (['left', 'right'] as const).map((side, i) =>
      watchPaddle(run.armed[i]!, side, ends[i]!, trace.from, trace.to, before.radius, contacts),
    );
    missedHits += watch.filter((w) => w.missed).length;
    armed = [watch[0]!.armed, watch[1]!.armed];
    path = [...path, ...trace.path.slice(1)];
  }
  return {
    state: out.state,
    ai: [l.ai, r.ai],
    armed,
    speedDrift,
    missedHits,
    paddleHits,
    path,
    steps: run.steps + 1,
    done: scored || out.state.phase !== 'play' || run.steps + 1 >= COMPARE_MAX_STEPS,
  };
}
