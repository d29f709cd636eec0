/**
 * Pong's tunable numbers and the "classic bugs" switches, validated in one place. World units,
 * y up (like Unity), the field centred on the origin; time in seconds.
 */
import { requireFinite, requireInteger, requireNonNegative, requirePositive } from '../../physics';

/**
 * The worksheet's classic collision bugs (Part 2, Q3 and around it), each a real alternative
 * rule path. All false is the correct game: a continuous sweep (see ball.ts).
 */
export type PongBugs = Readonly<{
  /** Test collisions at the old position, then move unchecked (the worksheet's Q3 move). */
  checkBeforeMove: boolean;
  /** Bounce whenever overlapping, even when already moving away. */
  noApproachCheck: boolean;
  /** Bounce the velocity but leave the ball where it is, overlapping. */
  noPositionCorrection: boolean;
  /** Jump by velocity·dt and test only where the ball lands (no sweep). */
  discreteStep: boolean;
}>;

export type BugName = keyof PongBugs;

export const BUG_NAMES: readonly BugName[] = [
  'checkBeforeMove',
  'noApproachCheck',
  'noPositionCorrection',
  'discreteStep',
];

export const NO_BUGS: PongBugs = {
  checkBeforeMove: false,
  noApproachCheck: false,
  noPositionCorrection: false,
  discreteStep: false,
};

/** What each switch is called on the page and, in one sentence, what goes wrong and why. */
export const BUG_INFO: Readonly<Record<BugName, Readonly<{ label: string; why: string }>>> = {
  checkBeforeMove: {
    label: 'Check, then move',
    why:
      'Collisions are tested where the ball was and then it moves unchecked, so on the step it ' +
      'reaches a wall or paddle it ends up inside it (by up to one step of travel) and is drawn ' +
      'there, still heading in, until the next step’s check turns it round.',
  },
  noApproachCheck: {
    label: 'No approach check',
    why:
      'The velocity is flipped on every step the ball overlaps, even when it is already moving ' +
      'away, so a ball still inside after its bounce (a slow, steep return, a paddle moving onto ' +
      'it, no position correction) is flipped back in again and again: it sticks and jitters.',
  },
  noPositionCorrection: {
    label: 'No position correction',
    why:
      'The bounce turns the velocity round but leaves the ball where it landed, overlapping the ' +
      'wall or paddle, so it is drawn sunk in and the next check can still see it touching.',
  },
  discreteStep: {
    label: 'Discrete step (try a fast ball)',
    why:
      'The ball jumps velocity·dt each step and is only tested where it lands, so once one step ' +
      'is longer than the paddle’s thickness plus the ball’s diameter it can land beyond the ' +
      'paddle without ever touching it.',
  },
};

export type PongConfig = Readonly<{
  /** Field width (goal line to goal line) and height (wall to wall). */
  width: number;
  height: number;
  ballRadius: number;
  paddleWidth: number;
  paddleHeight: number;
  /** Distance from a goal line to that paddle's centre. */
  paddleInset: number;
  /** Fastest a paddle moves (units/s); the AI uses a fraction of it. */
  paddleSpeed: number;
  /** Ball speed at the serve, added on each paddle hit, and the cap (units/s). */
  serveSpeed: number;
  speedUpPerHit: number;
  maxSpeed: number;
  /** The steepest return off a paddle's end, radians from the horizontal (0 < a < π/2). */
  maxBounceAngle: number;
  /** Serves leave within ± this angle of the horizontal (radians, 0 ≤ a < π/2). */
  serveAngle: number;
  /** First to this many points wins. */
  targetScore: number;
  /** Seconds of countdown before each serve. */
  countdown: number;
  /** Most contacts resolved in one step by the sweep (then the ball waits at its last contact). */
  maxBounces: number;
  bugs: PongBugs;
}>;

export const DEFAULT_PONG_CONFIG: PongConfig = {
  width: 16,
  height: 9,
  ballRadius: 0.18,
  paddleWidth: 0.3,
  paddleHeight: 1.8,
  paddleInset: 0.7,
  paddleSpeed: 11,
  serveSpeed: 7,
  speedUpPerHit: 0.75,
  maxSpeed: 22,
  maxBounceAngle: Math.PI / 3,
  serveAngle: Math.PI / 6,
  targetScore: 11,
  countdown: 1.5,
  maxBounces: 16,
  bugs: NO_BUGS,
};

/** A config with every partial field applied; partial.bugs is merged with NO_BUGS. */
export type PongConfigInput = Partial<Omit<PongConfig, 'bugs'>> & { bugs?: Partial<PongBugs> };

/**
 * The room a paddle must leave between its end and a wall while the ball is beside that end
 * (a little more than the ball's diameter), so the ball is never squeezed (see rules.ts).
 */
export function squeezeRoom(config: PongConfig): number {
  return 2.1 * config.ballRadius;
}

/**
 * Builds a validated config from defaults and `input`. A non-finite, negative or inconsistent
 * value throws a RangeError whose message starts with the field's name (`config.ballRadius`).
 */
export function createPongConfig(input: PongConfigInput = {}): PongConfig {
  const c: PongConfig = {
    ...DEFAULT_PONG_CONFIG,
    ...input,
    bugs: { ...NO_BUGS, ...(input.bugs ?? {}) },
  };
  requirePositive('config.width', c.width);
  requirePositive('config.height', c.height);
  requirePositive('config.ballRadius', c.ballRadius);
  requirePositive('config.paddleWidth', c.paddleWidth);
  requirePositive('config.paddleHeight', c.paddleHeight);
  requirePositive('config.paddleInset', c.paddleInset);
  requirePositive('config.paddleSpeed', c.paddleSpeed);
  requirePositive('config.serveSpeed', c.serveSpeed);
  requireNonNegative('config.speedUpPerHit', c.speedUpPerHit);
  requirePositive('config.maxSpeed', c.maxSpeed);
  if (c.maxSpeed < c.serveSpeed) {
    throw new RangeError(
      `config.maxSpeed must be ≥ config.serveSpeed (got ${c.maxSpeed} < ${c.serveSpeed})`,
    );
  }
  requirePositive('config.maxBounceAngle', c.maxBounceAngle);
  if (c.maxBounceAngle >= Math.PI / 2) {
    throw new RangeError(`config.maxBounceAngle must be < π/2 (got ${c.maxBounceAngle})`);
  }
  requireFinite('config.serveAngle', c.serveAngle);
  if (c.serveAngle < 0 || c.serveAngle >= Math.PI / 2) {
    throw new RangeError(`config.serveAngle must be in [0, π/2) (got ${c.serveAngle})`);
  }
  requireInteger('config.targetScore', c.targetScore, 1);
  requireNonNegative('config.countdown', c.countdown);
  requireInteger('config.maxBounces', c.maxBounces, 1);
  for (const name of BUG_NAMES) {
    if (typeof c.bugs[name] !== 'boolean') {
      throw new RangeError(
        `config.bugs.${name} must be true or false (got ${String(c.bugs[name])})`,
      );
    }
  }
  // Geometry that must fit together.
  if (c.paddleInset <= c.paddleWidth / 2) {
    throw new RangeError(
      `config.paddleInset must be more than half of config.paddleWidth (got ${c.paddleInset})`,
    );
  }
  if (2 * c.paddleInset + 4 * c.ballRadius >= c.width) {
    throw new RangeError(`config.width is too small for the paddles and ball (got ${c.width})`);
  }
  if (c.paddleHeight + 2 * squeezeRoom(c) >= c.height) {
    throw new RangeError(
      `config.paddleHeight must leave room for the ball at each end (got ${c.paddleHeight} in a field ${c.height} high)`,
    );
  }
  return c;
}

/** True when any classic-bug switch is on (the ball then uses the discrete rule path). */
export function hasBugs(config: PongConfig): boolean {
  return BUG_NAMES.some((name) => config.bugs[name]);
}
