/** The pool table's model declaration, shown by the debugger and the page's about text. */
import type { SceneModel } from '../scene';

/** Restitution and friction numbers used by the table (one place, so the panel shows them). */
export const POOL_PHYSICS = {
  ballRestitution: 0.95, // ball–ball (phenolic resin balls are about 0.93–0.98)
  cushionRestitution: 0.8, // ball–cushion (rubber cushions, about 0.75–0.85)
  rollingDeceleration: 0.25, // m/s², constant: a ball at 2 m/s rolls 8 m
  stopSpeed: 0.005, // m/s: slower than this and the ball stops
  maxCueSpeed: 12, // m/s, about the hardest break a person makes
  maxEventsPerStep: 1000, // 'swept': cap on impacts resolved in one step (then balls wait)
} as const;

export const POOL_MODEL: SceneModel = {
  scene: 'pool',
  shapes: [
    '16 circles of equal mass and radius 28.6 mm (15 object balls and the cue ball)',
    '18 segment cushions: 6 cushion noses and 12 angled pocket jaws',
    '6 pockets: a ball whose centre crosses a pocket mouth drops',
  ],
  effects: [
    `ball–ball impulses, restitution ${POOL_PHYSICS.ballRestitution}`,
    `ball–cushion bounces, restitution ${POOL_PHYSICS.cushionRestitution}`,
    `rolling deceleration ${POOL_PHYSICS.rollingDeceleration} m/s², stopping below ${POOL_PHYSICS.stopSpeed} m/s`,
    'swept (default): earliest time of impact over all pairs, advance, resolve, repeat',
    'scratch → ball in hand: drag the cue ball to a free spot',
  ],
  notModelled: [
    'spin (side, top, draw) and throw',
    'sliding before rolling',
    'balls jumping (no 3D)',
    'cushion height and pocket rattles beyond the jaws',
  ],
  units: 'metres, seconds, y up; a 9-foot table 2.54 m × 1.27 m',
};
