/**
 * "Show me" set-ups for engine Pong: for each thing a real engine does that the hand-written
 * rules do not, a moment of play where it shows within a few steps, the engine options it needs,
 * and one sentence saying why. Pure data (no planck here): the page builds the engine from
 * `engine` on demand; the unit tests (tests/sim/pong/engine.test.ts) run each set-up under both
 * physics and measure the effect.
 */
import type { Vec2 } from '../../physics';
import { type PongConfig, createPongConfig } from './config';
import { type PongState, demoState, paddleX } from './state';

export type EngineDemoName = 'threshold' | 'trapped' | 'tunnel' | 'speedCap';

export const ENGINE_DEMO_NAMES: readonly EngineDemoName[] = [
  'threshold',
  'trapped',
  'tunnel',
  'speedCap',
];

/** The engine options a demo needs (see createEnginePong in engine.ts). */
export type EngineDemoOptions = Readonly<{
  bullet: boolean;
  paddleBody: 'kinematic' | 'dynamic';
}>;

export const ENGINE_DEMO_INFO: Readonly<
  Record<EngineDemoName, Readonly<{ label: string; why: string }>>
> = {
  threshold: {
    label: 'Speed drift (velocity threshold)',
    why:
      'Box2D makes any bounce slower than Settings.velocityThreshold (1 unit/s here) perfectly ' +
      'inelastic, to stop resting bodies jittering, so a shallow hit loses its vertical speed ' +
      'and the ball slows although its restitution is 1 (mixing takes max(ball, wall), so the ' +
      'ball’s 1 always wins; the threshold overrides it).',
  },
  trapped: {
    label: 'Trapped flat on the wall',
    why:
      'Once the threshold has taken its vertical speed the ball runs along the wall in a ' +
      'perfectly flat line, touching it every step: no bounce can ever turn it again, so only a ' +
      'paddle’s hit angle gets it out (the near-horizontal loop of Unity Pong).',
  },
  tunnel: {
    label: 'Tunnelling without bullet',
    why:
      'Box2D sweeps a non-bullet body only against static and kinematic bodies; against a ' +
      'dynamic one (rackets moved by setting a Rigidbody2D’s velocity) it tests where the ball ' +
      'lands each step, and at 150 units/s a step (1.25) is longer than paddle plus ball (0.66).',
  },
  speedCap: {
    label: 'Speed cap per step (maxTranslation)',
    why:
      'Box2D never moves a body more than Settings.maxTranslation (2 units) in one step and cuts ' +
      'its velocity to match, so at 120 steps a second nothing goes faster than 240 units/s: the ' +
      'ball served at 400 is quietly slowed.',
  },
};

export type EngineDemo = Readonly<{
  name: EngineDemoName;
  engine: EngineDemoOptions;
  state: PongState;
  watch: string;
}>;

/** The demo for `name` on a field like `config` (classic-bug switches off: these are engine
 * effects, not the worksheet's bugs). */
export function engineDemo(name: EngineDemoName, config: PongConfig): EngineDemo {
  const cfg = createPongConfig({ ...config, bugs: {} });
  const r = cfg.ballRadius;
  const top = cfg.height / 2;
  const leftFace = paddleX(cfg, 'left') + cfg.paddleWidth / 2 + r;
  let engine: EngineDemoOptions = { bullet: false, paddleBody: 'kinematic' };
  let position: Vec2;
  let velocity: Vec2;
  let watch: string;
  switch (name) {
    case 'threshold':
      position = { x: -2, y: top - r - 0.45 };
      velocity = { x: 4, y: 0.9 };
      watch =
        'Step: the ball meets the top wall at 0.9 units/s upward; the engine leaves it 0 (|v| 4.10 → 4.00), the hand-written rules send it back at −0.9.';
      break;
    case 'trapped':
      position = { x: -6, y: top - r - 0.3 };
      velocity = { x: 6, y: 0.6 };
      watch =
        'Play (P): after the wall the ball slides along it, flat, all the way to the goal; the hand-written ball bounces off.';
      break;
    case 'tunnel':
      engine = { bullet: false, paddleBody: 'dynamic' };
      position = { x: leftFace + 3, y: 0.3 };
      velocity = { x: -150, y: 0 };
      watch =
        'Step: with dynamic paddles and no bullet the ball jumps through the left paddle; the hand-written sweep hits it.';
      break;
    case 'speedCap':
      position = { x: -6, y: 0.5 };
      velocity = { x: 400, y: 0 };
      watch =
        'Step: each step the engine moves the ball 2.00 units (240 units/s); at 400 units/s it should be 3.33.';
      break;
  }
  return {
    name,
    engine,
    watch,
    state: demoState(cfg, { position, velocity, radius: r }),
  };
}
