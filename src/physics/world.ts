/**
 * createBallWorld: advanceBalls' swept step made persistent, for a caller that steps the same
 * balls again and again (the lab's multi-ball scenes, the gas family): the event queue, the
 * predictions and the ball grid are kept between steps, so a step re-predicts only the balls an
 * event touched and those whose prediction window ends within it, instead of every ball
 * (events.ts explains why no contact is missed). This is the usual form of an event-driven
 * hard-disc simulation (Rapaport, The Art of Molecular Dynamics Simulation, §14, keeps one
 * event calendar for the whole run); Box2D's b2World keeps its broad phase between steps the
 * same way.
 *
 * Each step's results are exact to round-off like advanceBalls' (the same contacts, resolved at
 * their times of impact), but not the same bits: a prediction made steps ago from a ball's last
 * event rounds differently from one made at this step's start. A world is deterministic (the
 * same balls and steps give the same bits everywhere).
 *
 * Output without garbage: a step returns only its contacts; the balls are read from two flat
 * arrays (positions(), velocities(): x0, y0, x1, y1, …), filled when first asked for after a
 * step and reused, or as objects from balls(), built when first asked for. A gas of 5000 made
 * 15 000 objects a step for its snapshot, about 30 % of the step's time went to collecting them,
 * and the lab reads the balls once in a run.
 *
 * Renewal without a scan: the balls are also kept by window end (windowEnds.ts, one group per
 * step, since a step gives every window it renews or an event touches the same end), so a step
 * takes the groups ending within it instead of looking at every ball. They are renewed in ball
 * order, as the scan did, so the predictions, and with them every bit of every result, are the
 * scan's.
 *
 * Bookkeeping: times are measured from the last rebuild (an epoch). The world rebuilds (every
 * ball moved to now, queue and grid emptied, every ball predicted again) on its first step,
 * after a capped step, and when the epoch grows past REBUILD_STEPS steps (so times stay small
 * next to their round-off). The grid drops its stale entries (BallGrid.compact) when they
 * outgrow 8 per ball.
 */
import { checkBallsInput, separateCoincident } from './balls';
import type { BallsOptions, BallsResult } from './ballsTypes';
import { SweptSolver } from './events';
import type { Ball } from './methods';
import { HIT_BALL } from './hitLog';
import type { Segment } from './shapes';
import { requireInteger, requireNonNegative } from './validate';
import { WindowEnds } from './windowEnds';
import { boxPad } from './wallContacts';
import type { WallIndex } from './wallIndex';

export type BallWorldOptions = Readonly<
  Omit<BallsOptions, 'method' | 'substeps'> & {
    /** Prediction windows reach this many steps past the current one; default 4. */
    lookahead?: number;
  }
>;

/** What a world's step returns: advanceBalls' result without the balls (read them from the world). */
export type BallWorldStep = Omit<BallsResult, 'balls'>;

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
  /** Counters: steps, full rebuilds, predictions made (one ball against its neighbours and walls). */
  stats(): { steps: number; rebuilds: number; predictions: number };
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

  const n = balls.length;
  const solver = new SweptSolver();
  const b = solver.b;
  b.load(balls);
  separateCoincident(b);
  solver.reset(scene);
  const ends = new WindowEnds(); // the balls by window end (see the module comment)
  let now = 0; // time since the epoch
  let epochSteps = 0;
  let needRebuild = true;
  let steps = 0;
  let rebuilds = 0;
  let predictions = 0;

  /** Every ball to `now`, then a fresh epoch at time 0 with windows to `until`. */
  const rebuild = (until: number) => {
    solver.rebase(now);
    now = 0;
    epochSteps = 0;
    // The grid spans the walls and every ball's box over its window; later boxes are clamped.
    let minX = index!.minX;
    let minY = index!.minY;
    let maxX = index!.maxX;
    let maxY = index!.maxY;
    let rmax = 0;
    for (let i = 0; i < n; i++) {
      if (!b.live[i]) continue;
      const x1 = b.px[i]! + b.vx[i]! * until;
      const y1 = b.py[i]! + b.vy[i]! * until;
      minX = Math.min(minX, b.px[i]!, x1);
      maxX = Math.max(maxX, b.px[i]!, x1);
      minY = Math.min(minY, b.py[i]!, y1);
      maxY = Math.max(maxY, b.py[i]!, y1);
      rmax = Math.max(rmax, b.r[i]!);
    }
    const pad = boxPad(rmax, Math.abs(minX) + Math.abs(minY) + Math.abs(maxX) + Math.abs(maxY));
    solver.layGrid(minX - pad, minY - pad, maxX + pad, maxY + pad, 2 * rmax);
    ends.reset(n);
    for (let i = 0; i < n; i++) {
      solver.until[i] = until;
      if (b.live[i]) ends.add(i, until);
    }
    for (let i = 0; i < n; i++) if (b.live[i]) solver.place(i, 0);
    for (let i = 0; i < n; i++) {
      if (b.live[i]) {
        solver.predict(i, 0, -1, true);
        predictions++;
      }
    }
    rebuilds++;
    needRebuild = false;
  };

  /**
   * Renews the windows that end within [start, end) (they are at least `start`: see events.ts),
   * in ball order, as a scan over every ball would (windowEnds.ts).
   */
  const renew = (start: number, end: number, window: number) => {
    const list = ends.takeBefore(end, solver.until, b.live);
    for (let m = 0; m < list.length; m++) {
      const i = list[m]!;
      solver.moveTo(i, start);
      solver.until[i] = window;
      ends.add(i, window);
      solver.count[i]!++; // its old predictions are superseded by the new ones
      solver.place(i, start);
      solver.predict(i, start, -1, false);
    }
    predictions += list.length;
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
      const horizon = dt * (lookahead + 1);
      if (needRebuild) rebuild(horizon);
      else if (solver.useGrid && solver.grid.entries > 8 * n + 1024) solver.grid.compact();
      const start = now;
      const end = now + dt;
      const window = start + horizon;
      solver.log.clear();
      solver.captures.length = 0;
      renew(start, end, window);
      solver.run(end, end, window, maxEvents);
      const log = solver.log;
      // Each contact predicts one or two balls again, whose windows now end at `window`.
      for (let h = 0; h < log.length; h++) {
        ends.add(log.ball(h), window);
        const pair = log.kind(h) === HIT_BALL;
        if (pair) ends.add(log.index(h), window);
        predictions += pair ? 2 : 1;
      }
      epochSteps++;
      if (solver.capped) {
        // The balls wait where they were at the contact the cap stopped at (as advanceBalls):
        // they are now at time `end` without having moved since then.
        for (let i = 0; i < n; i++) if (b.live[i]) solver.tl[i] = end;
        needRebuild = true;
      }
      now = end;
      version++;
      return {
        hits: log.ballHits(start),
        captured: solver.captures.map((c) => ({ ...c, time: c.time - start })),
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
    stats: () => ({ steps, rebuilds, predictions }),
  };
}
