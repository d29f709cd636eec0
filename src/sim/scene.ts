/**
 * What every scene in src/sim shares, so no scene imports another for it: the model a scene
 * declares (the debugger's model panel shows it as it is; docs/architecture.md, "Scenes and the
 * model each declares") and the capsule a ball's centre sweeps in one step (drawn by the
 * worksheet and the table alike).
 */
import type { Vec2 } from '../physics';

/** What a scene simulates and what it deliberately leaves out. */
export type SceneModel = Readonly<{
  scene: string;
  shapes: readonly string[];
  effects: readonly string[];
  notModelled: readonly string[];
  units: string;
}>;

/** The capsule the ball's centre sweeps in one step (its straight motion, before any bounce). */
export type SweepCapsule = Readonly<{ from: Vec2; to: Vec2; radius: number }>;
