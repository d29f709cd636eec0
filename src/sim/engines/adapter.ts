/**
 * The one seam every real-engine adapter offers (planck.ts, rapier.ts, box2d.ts beside this
 * file): a world with no gravity, built from a scene's segments, boxes and balls, stepped by a
 * fixed dt and read back in scene units. The lab (src/lab/engines.ts) and the bench run every
 * engine through it, so the engines differ only in what they are, not in how they are set up.
 *
 * What every adapter keeps the same: a scene length L is L·scale metres in the engine (the lab
 * and the bench: 1 radius = 0.5 m) and velocities scale alike (time is seconds); restitution as
 * given, mixed as the larger of the two bodies' (Box2D's rule, set explicitly where the engine
 * has another default); friction 0; no damping, no gravity, no sleeping; fixed rotation (a
 * frictionless disc is never spun by a contact anyway). What differs, each adapter states in
 * `settings`, so a table that quotes an engine says what the engine was asked to do.
 */
import type { Aabb, Ball, Segment, Vec2 } from '../../physics';

/** The engines behind this seam. */
export type EngineId = 'planck' | 'rapier' | 'box2d';

export type EngineBallOptions = Readonly<{
  restitution: number;
  /**
   * Continuous collision for this ball against moving bodies as well as static ones: Box2D's
   * and planck's `bullet`, Rapier's CCD (which Rapier otherwise leaves off for every body).
   */
  continuous: boolean;
}>;

export type EngineWorldOptions = Readonly<{
  /** Record each ball's positions at the engine's contact updates (only planck can say). */
  recordPaths?: boolean;
}>;

/** A body's position and velocity, in scene units. */
export type EngineBallState = Readonly<{ position: Vec2; velocity: Vec2 }>;

/** One engine world on one scene. */
export interface EngineWorld {
  /** A static zero-thickness segment (a true edge in every engine here). */
  addSegment(wall: Segment, restitution: number): void;
  /** A static axis-aligned box. */
  addBox(box: Aabb, restitution: number): void;
  /** A dynamic ball; returns its index for `ball`. */
  addBall(ball: Ball, options: EngineBallOptions): number;
  /** Advances the world by dt seconds (one engine step). */
  step(dt: number): void;
  /** The i-th ball now. */
  ball(i: number): EngineBallState;
  /**
   * With `recordPaths`, each ball's centre at every contact update of the last step; null when
   * the engine does not say (then a step's path is its straight chord).
   */
  paths(): Vec2[][] | null;
  /** Frees the engine's memory and puts back any global setting changed for this world. */
  dispose(): void;
}

/** An engine, loaded and ready to make worlds. */
export interface EngineAdapter {
  readonly id: EngineId;
  /** The package and version, e.g. "Rapier 0.21.0 (@dimforge/rapier2d-compat)". */
  readonly label: string;
  /** Metres per scene unit. */
  readonly scale: number;
  /** The settings a world is made with, one phrase each, for tables and the lab page. */
  settings(continuous: boolean): readonly string[];
  createWorld(options?: EngineWorldOptions): EngineWorld;
}

/** Metres per radius in the lab and the bench, as the engines' reference scenes use. */
export const LAB_METRES_PER_RADIUS = 0.5;
