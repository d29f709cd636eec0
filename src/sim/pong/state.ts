/**
 * Pong's state, input and events: plain readonly data (JSON-friendly), so a snapshot can be
 * saved, compared and shown by `window.ricochet.state()`.
 */
import type { Aabb, Ball, Segment, Vec2 } from '../../physics';
import { type PongConfig, type PongConfigInput, createPongConfig } from './config';
import { nextRandom, seedRandom } from '../random';

export type Side = 'left' | 'right';
/** countdown → play → (point) → countdown … → win → (restart) → countdown. */
export type Phase = 'countdown' | 'play' | 'win';
export type WallName = 'top' | 'bottom';

/** One contact resolved during a step, for events and the debug overlay. */
export type Contact = Readonly<{
  kind: 'wall' | 'paddle';
  /** Which wall or which paddle. */
  target: WallName | Side;
  /** The ball's centre at the moment of contact. */
  center: Vec2;
  /** The contact point on the wall or paddle. */
  point: Vec2;
  /** Unit normal from the wall or paddle toward the ball's centre. */
  normal: Vec2;
  /** Approach speed along the normal, −(v_rel·n) ≥ 0 (the ball's speed into the surface). */
  speed: number;
  /** The fraction of the step at which it happened (1 for the discrete check). */
  t: number;
  /** Paddle contacts: 'front' sets the hit-position angle, 'edge' is a plain reflection. */
  face?: 'front' | 'edge';
  velocityBefore: Vec2;
  velocityAfter: Vec2;
}>;

/** What the last step did to the ball, for the debug overlay ("the swept path of the last step"). */
export type StepTrace = Readonly<{
  method: 'swept' | 'discrete' | 'engine';
  from: Vec2;
  to: Vec2;
  /** The centre at the start, at each contact, and at the end. */
  path: readonly Vec2[];
  contacts: readonly Contact[];
  /**
   * Swept only: the seconds of the step not simulated because the bounce cap stopped it (the
   * ball waits where it meets the next contact); 0 otherwise.
   */
  timeLeft?: number;
  /** Engine Pong only: the contacts Box2D itself holds after the step (its points, normals). */
  engineContacts?: readonly EngineContactView[];
}>;

/** A contact as the engine reports it: its manifold point and normal (toward the ball). */
export type EngineContactView = Readonly<{ point: Vec2; normal: Vec2 }>;

export type PongState = Readonly<{
  config: PongConfig;
  phase: Phase;
  /** Simulated seconds since the match began. */
  time: number;
  /** Fixed steps since the match began. */
  steps: number;
  /** Seconds left before the serve (phase 'countdown'). */
  countdown: number;
  ball: Ball;
  /** [left, right] paddle boxes. */
  paddles: readonly [Aabb, Aabb];
  /** [left, right] paddle vertical velocities over the last step. */
  paddleVelocity: readonly [number, number];
  /** [left, right] points. */
  score: readonly [number, number];
  /** Who serves next (or is serving): the side that lost the last point. */
  server: Side;
  winner: Side | null;
  /** Paddle hits in the current point. */
  rally: number;
  /** Paddle hits in the whole match. */
  hits: number;
  /** The sim's PRNG state (serve angles). */
  rng: number;
  trace: StepTrace | null;
  /** The most recent contact of the match (it stays until the next one, for the overlay). */
  lastContact: Contact | null;
}>;

/** One paddle's control for a step: `axis` in [−1, 1] (−1 down, +1 up) at full paddle speed,
 * or a `target` y the paddle moves toward at up to full speed (mouse and touch drag). */
export type PaddleInput = Readonly<{ axis: number; target: number | null }>;

export type PongInput = Readonly<{
  left: PaddleInput;
  right: PaddleInput;
  /** In phase 'win', starts a new match. */
  restart?: boolean;
}>;

export const IDLE_PADDLE: PaddleInput = { axis: 0, target: null };
export const IDLE_INPUT: PongInput = { left: IDLE_PADDLE, right: IDLE_PADDLE };

export type PongEvent =
  | Readonly<{
      type: 'paddle';
      side: Side;
      face: 'front' | 'edge';
      speed: number;
      point: Vec2;
      normal: Vec2;
      ballSpeed: number;
    }>
  | Readonly<{ type: 'wall'; wall: WallName; speed: number; point: Vec2; normal: Vec2 }>
  | Readonly<{ type: 'score'; side: Side; score: readonly [number, number] }>
  | Readonly<{ type: 'win'; side: Side; score: readonly [number, number] }>
  | Readonly<{ type: 'serve'; side: Side; velocity: Vec2 }>;

export type StepOutput = Readonly<{ state: PongState; events: readonly PongEvent[] }>;

/** +1 for the left side (its field is toward +x), −1 for the right. */
export function sideSign(side: Side): 1 | -1 {
  return side === 'left' ? 1 : -1;
}

export function otherSide(side: Side): Side {
  return side === 'left' ? 'right' : 'left';
}

/** The x of a paddle's centre. */
export function paddleX(config: PongConfig, side: Side): number {
  return sideSign(side) * (config.paddleInset - config.width / 2);
}

/** The paddle box centred at (paddleX, y). */
export function paddleBox(config: PongConfig, side: Side, y: number): Aabb {
  const x = paddleX(config, side);
  const hw = config.paddleWidth / 2;
  const hh = config.paddleHeight / 2;
  return { min: { x: x - hw, y: y - hh }, max: { x: x + hw, y: y + hh } };
}

/** The centre y of a paddle box. */
export function paddleCenterY(box: Aabb): number {
  return (box.min.y + box.max.y) / 2;
}

/** How far up or down a paddle's centre may go: its ends reach the walls. */
export function paddleTravel(config: PongConfig): number {
  return config.height / 2 - config.paddleHeight / 2;
}

/**
 * The top and bottom boundaries as segments, oriented so that wallNormal points into the field
 * (top: a on the right, b on the left, normal (0, −1); bottom: normal (0, +1)). They run past the
 * goal lines by a few radii so a ball that has beaten a paddle still bounces until it scores.
 */
export function fieldWalls(config: PongConfig): Readonly<Record<WallName, Segment>> {
  const x = config.width / 2 + 4 * config.ballRadius;
  const y = config.height / 2;
  return {
    top: { a: { x, y }, b: { x: -x, y } },
    bottom: { a: { x: -x, y: -y }, b: { x, y: -y } },
  };
}

/** Where the ball waits before a serve: a quarter of the field in from the server's goal line. */
export function servePosition(config: PongConfig, server: Side): Vec2 {
  return { x: -sideSign(server) * (config.width / 4), y: 0 };
}

export type CreatePongOptions = Readonly<{
  config?: PongConfigInput | PongConfig;
  /** Seeds the serve angles (and the first server). Default 1. */
  seed?: number;
  /** Who serves first; default chosen by the seed. */
  firstServer?: Side;
}>;

/** A new match at its first countdown. Bad config throws RangeError naming the field. */
export function createPongState(options: CreatePongOptions = {}): PongState {
  const config = createPongConfig(options.config ?? {});
  let rng = seedRandom(options.seed ?? 1);
  let server = options.firstServer;
  if (server === undefined) {
    const d = nextRandom(rng);
    rng = d.state;
    server = d.value < 0.5 ? 'left' : 'right';
  } else if (server !== 'left' && server !== 'right') {
    throw new RangeError(`firstServer must be 'left' or 'right' (got ${String(server)})`);
  }
  return {
    config,
    phase: 'countdown',
    time: 0,
    steps: 0,
    countdown: config.countdown,
    ball: {
      position: servePosition(config, server),
      velocity: { x: 0, y: 0 },
      radius: config.ballRadius,
    },
    paddles: [paddleBox(config, 'left', 0), paddleBox(config, 'right', 0)],
    paddleVelocity: [0, 0],
    score: [0, 0],
    server,
    winner: null,
    rally: 0,
    hits: 0,
    rng,
    trace: null,
    lastContact: null,
  };
}

/**
 * The start of a "Show me" demo (bugDemos, engineDemos): seed 1, the left to serve, already in
 * play with no countdown, the ball where the demo puts it and both paddles centred.
 */
export function demoState(config: PongConfig, ball: Ball): PongState {
  const base = createPongState({ config, seed: 1, firstServer: 'left' });
  return {
    ...base,
    phase: 'play',
    countdown: 0,
    ball,
    paddles: [paddleBox(config, 'left', 0), paddleBox(config, 'right', 0)],
  };
}
