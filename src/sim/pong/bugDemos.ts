/**
 * "Show me" set-ups for the classic-bugs panel: for each switch, a moment of play where its bug
 * shows within a few steps (the unit tests use the same set-ups, with and without the switch).
 */
import { type BugName, type PongBugs, type PongConfig, NO_BUGS, createPongConfig } from './config';
import { type PongState, demoState, paddleX } from './state';

export type BugDemo = Readonly<{
  /** The switches the demo turns on (a bug may need another safeguard gone to show). */
  bugs: PongBugs;
  /** The state to load, in phase 'play'. */
  state: PongState;
  /** What to watch for, in one sentence. */
  watch: string;
}>;

/** The demo for `name`, on a field like `config` (its bug switches are replaced). */
export function bugDemo(name: BugName, config: PongConfig): BugDemo {
  const r = config.ballRadius;
  const top = config.height / 2;
  const leftFace = paddleX(config, 'left') + config.paddleWidth / 2 + r;
  let bugs: PongBugs;
  let position: { x: number; y: number };
  let velocity: { x: number; y: number };
  let watch: string;
  switch (name) {
    case 'checkBeforeMove':
      bugs = { ...NO_BUGS, checkBeforeMove: true };
      position = { x: -2, y: top - r - 0.6 };
      velocity = { x: 5, y: 12 };
      watch = 'Step: the ball is drawn inside the top wall, still heading up, before it turns.';
      break;
    case 'noApproachCheck':
      bugs = { ...NO_BUGS, noApproachCheck: true, noPositionCorrection: true };
      position = { x: -4, y: top - r + 0.1 };
      velocity = { x: 5, y: -2 };
      watch =
        'Step: the ball starts 0.1 inside the top wall, leaving slowly; every step it is flipped back in, so it slides along the wall, jittering.';
      break;
    case 'noPositionCorrection':
      bugs = { ...NO_BUGS, noPositionCorrection: true };
      position = { x: -2, y: top - r - 0.05 };
      velocity = { x: 5, y: 14 };
      watch = 'Step: after the bounce the ball is left sunk into the top wall.';
      break;
    case 'discreteStep':
      bugs = { ...NO_BUGS, discreteStep: true };
      position = { x: leftFace + 3, y: 0 };
      velocity = { x: -150, y: 0 };
      watch = 'Step: at 150 units/s one step is 1.25 units, so the ball jumps over the paddle.';
      break;
  }
  const cfg = createPongConfig({ ...config, bugs });
  return {
    bugs,
    watch,
    state: demoState(cfg, { position, velocity, radius: r }),
  };
}
