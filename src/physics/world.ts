/**
 * createBallWorld: advanceBalls' swept step made persistent, for a caller that steps the same
 * balls again and again (the lab's multi-ball scenes, the gas family): the event queue, the
 * predictions and the cells are kept between steps, so a step re-predicts only the balls an
 * event touched and those whose window ends within it (events.ts explains the windows and why
 * no contact is missed). This is the usual form of an event-driven hard-disc simulation
 * (Rapaport, The Art of Molecular Dynamics Simulation, §14, keeps one event calendar for the
 * whole run); Box2D's b2World keeps its broad phase between steps the same way.
 *
 * Each step's results are exact to round-off like advanceBalls' (the same contacts, resolved at
 * their times of impact), but not the same bits: a prediction made steps ago from a ball's last
 * event rounds differently from one made at this step's start. A world is deterministic (the
 * same balls and steps give the same bits everywhere).
 *
 * Output without garbage: a step returns its contacts as objects (or, with `hits: false`, only
 * their count), the balls are read from two flat arrays (positions(), velocities(): x0, y0, x1,
 * y1, …), filled when first asked for after a step and reused, or as objects from balls(),
 * built when first asked for. In steady state a step allocates only its result.
 *
 * Bookkeeping: times are measured from the last rebuild (an epoch). The world rebuilds (every
 * ball moved to now, queue and cells emptied and laid again over where the balls are, every
 * ball predicted again) on its first step, after a capped step, and when the epoch grows past
 * REBUILD_STEPS steps (so times stay small next to their round-off).
 */
import { checkBallsInput, separateCoincident } from './balls';
import type { CalendarQueue } from './calendarQueue';
import type { BallsOptions, BallsResult } from './ballsTypes';
import { SweptSolver } from './events';
import type { Ball } from './methods';
import type { Segment } from './shapes';
import { requireInteger, requireNonNegative } from './validate';
import type { WallIndex } from './wallIndex';
import { cellBox } from './cellGrid';

export type BallWorldOptions = Readonly<
  Omit<BallsOptions, 'method' | 'substeps'> & {
    /** No window lasts longer than this many steps past the current one; default 4. */
    lookahead?: number;
    /** false: a step's `hits` stays empty and only `contacts` counts them; default true. */
    hits?: boolean;
  }
>;

/**
 * What a world's step returns: advanceBalls' result without the balls (read them from the
 * world), and how many contacts it resolved (hits.length, unless hits were turned off).
 */
export type BallWorldStep = Omit<BallsResult, 'balls'> & Readonly<{ contacts: number }>;
export type BallWorld = {
  /** Advances every ball by dt seconds (swept); hits' times are seconds into this step. */
  step(dt: number): BallWorldStep;
  /** The balls now, as objects (built on the first call after a step, then the same array). */
  balls(): BallsResult['balls'];
  /**
   * The centres now, x0, y0, x1, y1, … (2n numbers; a captured ball where it crossed). The same
   * array every call, overwritten by the first call after the next step: copy it to keep it.
   */
  positions(): Float64Array;
  /** The velocities now, laid out as positions() and reused the same way. */
  velocities(): Float64Array;
  /**
   * Counters: steps, full rebuilds, predictions made (one ball against its neighbours and
   * walls), of which cell crossings, and ball pairs tested.
   */
  stats(): {
    steps: number;
    rebuilds: number;
    predictions: number;
    crossings: number;
    pairTests: number;
  };
};

/**
 * Steps between forced rebuilds, so the epoch's times stay within a few hundred steps: a step
 * of dt from `now` then rounds by at most ulp(REBUILD_STEPS·dt)/2, 2⁻⁴⁵ of dt. A step with a dt
 * so small that `now` exceeds REBUILD_STEPS of it starts a new epoch first for the same reason,
 * so every step simulates the dt it is given (to that rounding), however small.
 */
const REBUILD_STEPS = 256;

/**
 * A persistent swept simulation of `balls` among `walls` (checked as advanceBalls checks them;
 * RangeError naming the field). See the module comment.
 */
export function createBallWorld(
  balls: readonly Ball[],
  walls: readonly Segment[] | WallIndex,
  options: BallWorldOptions = {},
): BallWorld {
  const checked = checkBallsInput(balls, walls, 0, { ...options, method: 'swept' });
  // The world keeps its sensors: a later push to the caller's array is not seen.
  const scene = { ...checked.scene, sensors: checked.scene.sensors.slice() };
  const { maxEvents } = checked;
  const { index } = scene;
  const lookahead =
    options.lookahead === undefined ? 4 : requireInteger('options.lookahead', options.lookahead, 0);

  const objectsWanted = options.hits !== false;
  const n = balls.length;
  const solver = new SweptSolver(true);
  solver.log.keep = objectsWanted;
  const b = solver.b;
  b.load(balls);
  separateCoincident(b);
  solver.reset(scene);
  let now = 0; // time since the epoch
  let epochSteps = 0;
  let needRebuild = true;
  let steps = 0;
  let rebuilds = 0;

  /** Every ball to `now`, then a fresh epoch at time 0 with windows of at most `maxWindow`. */
  const rebuild = (maxWindow: number) => {
    solver.rebase(now);
    // A calendar bucket for about two events: a world pops about n/2 a step (measured on the
    // gas); the calendar follows the real rate from its first year on (calendarQueue.ts).
    (solver.heap as CalendarQueue).reset(0, maxWindow / (lookahead + 1) / Math.max(1, n / 4));
    now = 0;
    epochSteps = 0;
    const box = cellBox(b, index);
    solver.layCells(box.x0, box.y0, box.x1, box.y1, Infinity, maxWindow);
    for (let i = 0; i < n; i++) if (b.live[i]) solver.predictAll(i, 0, -1, true);
    rebuilds++;
    needRebuild = false;
  };

  // The balls now, filled when first asked for after a step (`version` counts the steps seen).
  let version = 0;
  const pos = new Float64Array(2 * n);
  const vel = new Float64Array(2 * n);
  let flatAt = -1;
  let objectsAt = -1;
  let objects: BallsResult['balls'] = [];
  const fill = () => {
    if (flatAt === version) return;
    for (let i = 0; i < n; i++) {
      // A ball moves in a straight line from its last event (events.ts): p + v·(now − tl).
      const h = b.live[i] ? now - solver.tl[i]! : 0;
      pos[2 * i] = b.px[i]! + b.vx[i]! * h;
      pos[2 * i + 1] = b.py[i]! + b.vy[i]! * h;
      vel[2 * i] = b.vx[i]!;
      vel[2 * i + 1] = b.vy[i]!;
    }
    flatAt = version;
  };

  return {
    step(dt: number): BallWorldStep {
      requireNonNegative('dt', dt);
      steps++;
      if (epochSteps >= REBUILD_STEPS || (dt > 0 && now > REBUILD_STEPS * dt)) needRebuild = true;
      if (needRebuild) rebuild(dt * (lookahead + 1));
      const start = now;
      const end = now + dt;
      solver.log.clear();
      solver.captures.length = 0;
      solver.run(end, end, maxEvents);
      epochSteps++;
      if (solver.capped) {
        // The balls wait where they were at the contact the cap stopped at (as advanceBalls):
        // they are now at time `end` without having moved since then.
        for (let i = 0; i < n; i++) if (b.live[i]) solver.tl[i] = end;
        needRebuild = true;
      }
      now = end;
      version++;
      const log = solver.log;
      return {
        hits: objectsWanted ? log.ballHits(start) : [],
        contacts: log.length,
        captured:
          solver.captures.length > 0
            ? solver.captures.map((c) => ({ ...c, time: c.time - start }))
            : [],
        capped: solver.capped,
        timeLeft: solver.capped ? end - solver.stoppedAt : 0,
      };
    },
    balls() {
      if (objectsAt !== version) {
        fill();
        const out = [];
        for (let i = 0; i < n; i++) {
          out.push({
            position: { x: pos[2 * i]!, y: pos[2 * i + 1]! },
            velocity: { x: vel[2 * i]!, y: vel[2 * i + 1]! },
            radius: b.r[i]!,
          });
        }
        objects = out;
        objectsAt = version;
      }
      return objects;
    },
    positions() {
      fill();
      return pos;
    },
    velocities() {
      fill();
      return vel;
    },
    stats: () => ({
      steps,
      rebuilds,
      predictions: solver.predictions,
      crossings: solver.crossings,
      pairTests: solver.pairTests,
    }),
  };
}
