/**
 * One swept step from a fresh start, for the one-call entry points: advanceBall ('swept', one
 * ball, with movers) and advanceBalls ('swept'). The balls are loaded into one module-level
 * solver (events.ts; calls never overlap, so it is reused call after call and a step allocates
 * only what it returns), the grid spans every ball's box over the whole step, each ball is
 * predicted once (pairs with larger indices), the events are resolved in time order, and every
 * ball is moved to the step's end (or, capped, to the moment it stopped).
 */
import { SweptSolver } from './events';
import type { Ball } from './methods';
import type { SweptScene } from './resolve';
import { cellBox } from './cellGrid';

/**
 * Balls up to which a one-call step keeps them in one cell: the pool table's 16. Measured on
 * the pool break (bench --pool-break, min of 5, load 12): mean step 6.0 µs in one cell, 5.3 µs
 * in cells 2·rmax wide, 7.0 µs for the grid before cells; on a 16-ball gas, 5.4 against 4.5.
 */
export const ONE_CELL_BALLS = 16;

/** The solver every one-call swept step runs on, and whether a step is using it. */
const oneStepSolver = new SweptSolver();
let busy = false;

/**
 * Loads `balls` (or the one ball `balls`) into the one-call solver (balls.ts separateCoincident
 * may then move coincident ones apart) and returns it, reset for `scene`; `release` it after.
 * A step started from inside another (a mover's response that steps a ball) gets a solver of
 * its own, so the shared one is never reset under a running step.
 */
export function loadOneStep(balls: readonly Ball[] | Ball, scene: SweptScene): SweptSolver {
  const s = busy ? new SweptSolver() : oneStepSolver;
  if (s === oneStepSolver) busy = true;
  if (Array.isArray(balls)) s.b.load(balls);
  else s.b.loadOne(balls as Ball);
  s.reset(scene);
  return s;
}

/** Ends a step loaded by loadOneStep. */
export function release(s: SweptSolver): void {
  if (s === oneStepSolver) busy = false;
}

/** Runs the loaded solver over [0, dt] with at most maxEvents contacts (s.capped, s.stoppedAt). */
export function runOneStep(s: SweptSolver, dt: number, maxEvents: number): void {
  const b = s.b;
  const n = b.n;
  // The cells span the walls and the balls where they start (cellGrid.ts); every window ends
  // with the step. Up to ONE_CELL_BALLS, one cell: every pair is predicted from the step's
  // start or its last contact, with no crossing between, so a pool rack steps to the bits of
  // an all-pairs test (a link saved from the table replays the same).
  const box = cellBox(b, s.scene.index);
  s.layCells(box.x0, box.y0, box.x1, box.y1, dt, dt, n <= ONE_CELL_BALLS);
  for (let i = 0; i < n; i++) if (b.live[i]) s.predictAll(i, 0, -1, true);
  // No time limit: a prediction now + t·(dt − now) may round an ulp past dt, and is resolved.
  s.run(dt, Infinity, maxEvents);
  s.moveLiveTo(s.stoppedAt);
}
