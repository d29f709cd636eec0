/**
 * The shape every lab method produces (Ricochet's own in methods.ts, the engines in engines.ts):
 * a leaf of types, so neither imports the other.
 */
import type { Ball, Vec2 } from '../physics/index';

/** A running simulation of one scene by one method. */
export interface Simulation {
  /** Advances every ball by dt seconds. */
  step(dt: number): void;
  /** The balls now, in scene units (radii, radii per second). */
  balls(): readonly Ball[];
  /**
   * With `recordPaths`, each ball's centre at every contact within the last step (for methods
   * that bounce several times per step); null when the path of a step is its straight chord.
   */
  paths(): readonly (readonly Vec2[])[] | null;
  /**
   * Counters worth reporting (auto: how many steps were discrete and swept; every Ricochet
   * method: `cappedSteps`, the steps that hit the bounce cap, and `timeLeft`, the simulated
   * seconds those steps could not simulate).
   */
  stats(): Readonly<Record<string, number>>;
  /** Releases engine state and restores any global settings changed for the run. */
  dispose(): void;
}

export type SimulationOptions = Readonly<{ recordPaths?: boolean }>;
