/**
 * The worksheet scene on the student's code, for the pool page. While in use, the controller's
 * steps are taken by the code worker through the stepper seam (`setStepper` / `applyStep`,
 * docs/student.md): each frame's steps are queued, sent as one batch of at
 * most MAX_BATCH steps once the frame's steps are counted (a microtask), and the answer becomes
 * the scene's state. At most one batch is out at a time and at most four batches wait, so a slow
 * worker slows the scene, never the page.
 *
 * The overlay, the collision status and the bounce construction draw the student's vectors, but
 * the student's code never runs here: `hooks` answers from the worker's probe of the state (the
 * student's wallVector, normalVector and isCollidingWith for the ball and every wall). A state
 * the probe does not match (the ball or a wall end dragged) asks the worker for a fresh probe and
 * meanwhile answers with the last one, so a drag is drawn a frame late, never with the built-in
 * answers in between.
 *
 * A throw or a NaN pauses the scene with the student's fault (`onFault`); the watchdog's timeout
 * (an endless loop, or a batch slower than 1 s) hands the scene back to the built-in code
 * (`onFallback`).
 */
import {
  type Ball,
  type Segment,
  type Vec2,
  circleHitsSegment,
  normalize,
  perpendicular,
  sub,
} from '../../physics';
import {
  type WorksheetHooks,
  type WorksheetState,
  allWalls,
  bounceConstruction,
} from '../../sim/worksheet';
import { type Fault, MAX_BATCH, type WorksheetProbe } from '../../student/protocol';
import type { SteppedElsewhere, WorksheetStepper } from '../pool/worksheetController';
import type { StudentFunctions } from './panelTypes';
import { TimeoutError } from './runner';

/** The part of the worksheet controller this needs (the seam and the hooks it draws with). */
export type SeamTarget = {
  readonly state: WorksheetState;
  hooks: WorksheetHooks | undefined;
  setStepper(take: WorksheetStepper | null): void;
  applyStep(from: WorksheetState, to: WorksheetState, steps: readonly SteppedElsewhere[]): boolean;
};

export type StudentWorksheet = {
  /** True while the student's code plays the scene. */
  readonly active: boolean;
  /** Switches to the student's functions, or back to the built-in code with null. */
  use(fns: StudentFunctions | null): void;
  /** Steps the worker has run since the student's code began to play. */
  readonly stepsRun: number;
  /** Batches sent and the worker's time in them (for the report's numbers). */
  readonly batches: number;
  readonly workerMs: number;
};

/** The most steps waiting for the worker (four batches). */
const BACKLOG = 4 * MAX_BATCH;

const sameVec = (a: Vec2, b: Vec2): boolean => a.x === b.x && a.y === b.y;
const sameWall = (a: Segment, b: Segment): boolean => sameVec(a.a, b.a) && sameVec(a.b, b.b);

/** True when `probe` was taken of exactly this ball and these walls. */
export function probeMatches(probe: WorksheetProbe | null, state: WorksheetState): boolean {
  if (!probe) return false;
  const walls = allWalls(state);
  return (
    sameVec(probe.ball, state.ball.position) &&
    probe.radius === state.ball.radius &&
    probe.walls.length === walls.length &&
    probe.walls.every((w, i) => sameWall(w.wall, walls[i]!))
  );
}

export function createStudentWorksheet(
  target: SeamTarget,
  deps: Readonly<{
    onFault(fault: Fault): void;
    onFallback(message: string): void;
    /**
     * The worker's answer arrived (steps taken, or a fresh probe to draw with): a paused scene's
     * sleeping loop must draw again, as no input will wake it.
     */
    onAnswer?(): void;
  }>,
): StudentWorksheet {
  let fns: StudentFunctions | null = null;
  let generation = 0;
  let queued = 0;
  let dt = target.state.dt;
  let busy = false;
  let stopped = false;
  let scheduled = false;
  let probe: WorksheetProbe | null = null;
  let stepsRun = 0;
  let batches = 0;
  let workerMs = 0;

  const schedule = (): void => {
    if (scheduled) return;
    scheduled = true;
    queueMicrotask(() => {
      scheduled = false;
      flush();
    });
  };

  /** Sends the queued steps (or, with none queued, a probe of a state not yet probed). */
  function flush(): void {
    if (!fns || stopped || busy) return;
    const from = target.state;
    if (queued === 0 && probeMatches(probe, from)) return;
    const steps = Math.min(MAX_BATCH, queued);
    queued -= steps;
    busy = true;
    batches++;
    const mine = generation;
    fns.runner.worksheet({ state: from, dt, steps, use: fns.exercises }).then(
      (r) => {
        busy = false;
        if (mine !== generation) return;
        stepsRun += r.steps.length;
        workerMs += r.ms;
        target.applyStep(from, r.state, r.steps);
        if (r.probe) probe = r.probe; // kept even when refused: the freshest answers to draw with
        deps.onAnswer?.();
        if (r.fault) {
          stopped = true;
          queued = 0;
          deps.onFault(r.fault);
          return;
        }
        if (queued > 0 || !probeMatches(probe, target.state)) schedule();
      },
      (err: unknown) => {
        busy = false;
        if (mine !== generation) return;
        if (err instanceof TimeoutError) {
          stopped = true;
          deps.onFallback(err.message);
        }
        // Otherwise the worker was restarting (a new Run): the next frame tries again.
      },
    );
  }

  /** The probe's answers for `wall`; on a miss, a fresh probe is asked for and the last is used. */
  const entry = (wall: Segment) => {
    const hit = probe?.walls.find((w) => sameWall(w.wall, wall));
    if (hit && probeMatches(probe, target.state)) return hit;
    if (!stopped) schedule();
    if (hit) return hit;
    const i = allWalls(target.state).findIndex((w) => sameWall(w, wall));
    return i >= 0 ? (probe?.walls[i] ?? null) : null;
  };

  // What the page draws with. Before the first probe arrives (a frame), the worksheet's answers.
  const hooks: WorksheetHooks = {
    wallVector: (wall) => entry(wall)?.wallVector ?? sub(wall.b, wall.a),
    normalVector: (wall) =>
      entry(wall)?.normalVector ?? normalize(perpendicular(sub(wall.b, wall.a))),
    isCollidingWith: (ball: Ball, wall) => {
      const e = entry(wall);
      return e
        ? e.colliding
        : circleHitsSegment({ center: ball.position, radius: ball.radius }, wall);
    },
    // Never needed here while the worker steps; the bounce with the student's normal otherwise.
    collisionResponse: (vi, wall) => bounceConstruction(vi, hooks.normalVector!(wall)).vf,
  };

  const stepper: WorksheetStepper = (stepDt) => {
    if (stopped) return true; // paused by a fault: nothing moves until the student acts
    dt = stepDt;
    // A backlog of a few batches (ricochet.step(n) asks for n at once); beyond it a slow worker
    // makes the scene run slower, never catch up in a rush.
    queued = Math.min(BACKLOG, queued + 1);
    schedule();
    return true;
  };

  return {
    get active() {
      return fns !== null;
    },
    get stepsRun() {
      return stepsRun;
    },
    get batches() {
      return batches;
    },
    get workerMs() {
      return workerMs;
    },
    use(next) {
      generation++;
      fns = next;
      queued = 0;
      busy = false;
      stopped = false;
      probe = null;
      if (next) {
        target.hooks = hooks;
        target.setStepper(stepper);
        schedule(); // the first probe: the student's vectors are drawn even while paused
      } else {
        target.setStepper(null);
        target.hooks = undefined;
      }
    },
  };
}
