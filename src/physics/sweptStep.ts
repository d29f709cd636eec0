/**
 * One swept step from a fresh start, for the one-call entry points: advanceBall ('swept', one
 * ball, with movers) and advanceBalls ('swept'). The balls are loaded into one module-level
 * solver (events.ts; calls never overlap, so it is reused call after call and a step allocates
 * only what it returns), the grid spans every ball's box over the whole step, each ball is
 * predicted once (pairs with larger indices), the events are resolved in time order, and every
 * ball is moved to the step's end (or, capped, to the moment it stopped).
 */
import type { Ball } from './methods';
import { SweptSolver } from './events';
import type { SweptScene } from './resolve';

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
  if (n > 1) {
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    let rmax = 0;
    for (let i = 0; i < n; i++) {
      const x1 = b.px[i]! + b.vx[i]! * dt;
      const y1 = b.py[i]! + b.vy[i]! * dt;
      minX = Math.min(minX, b.px[i]!, x1);
      maxX = Math.max(maxX, b.px[i]!, x1);
      minY = Math.min(minY, b.py[i]!, y1);
      maxY = Math.max(maxY, b.py[i]!, y1);
      rmax = Math.max(rmax, b.r[i]!);
    }
    s.layGrid(minX, minY, maxX, maxY, 2 * rmax);
  } else s.useGrid = false;
  for (let i = 0; i < n; i++) s.until[i] = dt;
  for (let i = 0; i < n; i++) if (b.live[i]) s.place(i, 0);
  for (let i = 0; i < n; i++) if (b.live[i]) s.predict(i, 0, -1, true);
  // No time limit: a prediction now + t·(dt − now) may round an ulp past dt, and is resolved.
  s.run(dt, Infinity, dt, maxEvents);
  for (let i = 0; i < n; i++) if (b.live[i]) s.moveTo(i, s.stoppedAt);
}
