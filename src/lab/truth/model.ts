/**
 * The truth's data: the scene it is given (plain data, the shape of src/lab/scenes.ts' LabScene)
 * and what it gives back, each ball's track and the contacts.
 */
type Plain = Readonly<{ x: number; y: number }>;
export type TruthBall = Readonly<{ position: Plain; velocity: Plain; radius: number }>;
export type TruthScene = Readonly<{
  balls: readonly TruthBall[];
  walls: readonly Readonly<{ a: Plain; b: Plain }>[];
  duration: number;
  wallRestitution: number;
  ballRestitution: number;
}>;

/** One ball's motion as straight pieces: piece k starts at time t (= tHi + tLo) at (x, y) with velocity v. */
export type Track = {
  tHi: number[];
  tLo: number[];
  xHi: number[];
  xLo: number[];
  yHi: number[];
  yLo: number[];
  vx: number[];
  vy: number[];
};

/** A contact: when, which ball, and the other ball (j) or the wall (j = −1, wall ≥ 0). */
export type TruthEvent = Readonly<{ time: number; i: number; j: number; wall: number }>;

export type Truth = Readonly<{
  digits: number;
  events: readonly TruthEvent[];
  tracks: readonly Track[];
  radii: readonly number[];
  /** Kinetic energy ½Σ|v|² at the start and after each event (energies[k + 1] after events[k]). */
  energies: readonly number[];
  /** The truth holds on [0, until]: the scene's duration, or the time maxEvents ran out. */
  until: number;
  complete: boolean;
}>;
