/**
 * Each scene declares its model in one place (docs/architecture.md, "Scenes and the model each declares");
 * the debugger's model panel shows it as it is.
 */
import type { SceneModel } from '../scene';

/** The worksheet's SimpleCollision scene: one ball, one angled wall, a cue. */
export const WORKSHEET_MODEL: SceneModel = {
  scene: 'worksheet',
  shapes: ['one circle (the white ball)', 'one segment wall with handles bottom (a) and top (b)'],
  effects: [
    'cue impulse: the drag sets the velocity at once',
    'bounce off the wall: vf = vi + 2·proj(−vi, n), restitution 1',
    'rolling: none — the ball keeps its speed (like the worksheet’s Ball2D)',
    'a ball that leaves the table goes back to where it was shot from',
    'extra walls only when a lab case is opened here',
  ],
  notModelled: ['friction and rolling resistance', 'spin', 'mass', 'everything else'],
  units: 'world units, y up (like Unity); time in seconds',
};
