/**
 * What the Pong scene models, declared in one place (docs/architecture.md, "Scenes and the model each
 * declares"); the page's model panel shows exactly this.
 */
import type { SceneModel } from '../scene';
import { BUG_INFO, BUG_NAMES, type PongConfig, hasBugs } from './config';

/** Pong's model: a SceneModel with the collision method in use now (it changes with the
 * classic-bug switches and the physics). */
export type PongModel = SceneModel & Readonly<{ scene: 'pong'; method: string }>;

/** What moves the ball under engine physics (src/sim/pong/engine.ts, Box2D's defaults). */
export const ENGINE_METHOD =
  'engine: Box2D 2.4 via planck.js — a dynamic circle (restitution 1, friction 0), kinematic ' +
  'paddle boxes, static edges; 8 velocity and 3 position iterations, continuous collision ' +
  'against static and kinematic bodies, velocityThreshold 1 unit/s, maxTranslation 2 units a ' +
  'step; the hit angle from the paddle offset applied on contact (noobtuts)';

/** The scene's model under `config` and the physics in use. */
export function describePongModel(
  config: PongConfig,
  physics: 'hand-written' | 'engine' = 'hand-written',
): PongModel {
  const bugs = BUG_NAMES.filter((name) => config.bugs[name]).map((name) => BUG_INFO[name].label);
  return {
    scene: 'pong',
    shapes: [
      `one circle: the ball (r = ${config.ballRadius})`,
      'two segment walls: the top and bottom boundaries (axis-aligned)',
      `two axis-aligned boxes: the paddles (${config.paddleWidth} × ${config.paddleHeight}), moved by the players`,
    ],
    method:
      physics === 'engine'
        ? ENGINE_METHOD
        : hasBugs(config)
          ? `discrete (the worksheet's check) with classic bugs on: ${bugs.join(', ')}`
          : 'swept: earliest time of impact over sweepCircleSegment (walls) and sweepCircleAabb ' +
            "(paddles, in each paddle's moving frame), move there, bounce, repeat — never tunnels",
    effects: [
      'wall bounce: vf = vi + 2·proj(−vi, n), restitution 1',
      `paddle return angle set by where the ball meets the paddle (up to ±${Math.round(
        (config.maxBounceAngle * 180) / Math.PI,
      )}°)`,
      `speed-up of ${config.speedUpPerHit} per paddle hit, capped at ${config.maxSpeed}`,
      `serve from the side that lost the point after a ${config.countdown} s countdown; first to ${config.targetScore}`,
    ],
    notModelled: ['friction', 'rotation and spin', 'mass', 'solver iterations', 'air drag'],
    units: 'world units, y up (like Unity), field centred on the origin; time in seconds',
  };
}
