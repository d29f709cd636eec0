/**
 * The worksheet scene played on the student's functions, inside the code worker (pure: no DOM,
 * no worker globals, so node tests run it as the worker does). A batch advances the scene `steps`
 * fixed steps with the worksheet's own Table2D.Update — move by v·dt, then IsCollidingWith for
 * each wall, then the response — through `stepWorksheet`'s hooks: the student's wallVector,
 * normalVector, isCollidingWith and collisionResponse where they are in use, the worksheet's
 * answers built on them where not. It answers with each step's events and trail point, and a
 * `probe` of the final state (the student's wallVec, normal and collision test for every wall),
 * which the page draws: the student's code never runs on the page's thread.
 *
 * A call that throws, returns NaN or the wrong shape stops the batch at that step with a Fault
 * naming the function, its input and the line.
 */
import type { Ball, Segment, Vec2 } from '../physics';
import {
  type WorksheetHooks,
  type WorksheetState,
  allWalls,
  resolveHooks,
  stepWorksheet,
} from '../sim/worksheet';
import { errorText } from './shape';
import { EXERCISE_INFO, type Exercise, signature } from './exercises';
import { MAX_BATCH, type Fault, type WorksheetProbe, type WorksheetStepRecord } from './protocol';

export type { WorksheetProbe, WorksheetStepRecord };
import { readReturned } from './shape';

/** The exercises the worksheet scene plays, in the order a step calls them. */
export const WORKSHEET_PLAY = ['wallVector', 'normalVector', 'isColliding', 'response'] as const;
export type WorksheetPlayExercise = (typeof WORKSHEET_PLAY)[number];

export type WorksheetBatchResult = Readonly<{
  state: WorksheetState;
  steps: readonly WorksheetStepRecord[];
  probe: WorksheetProbe | null;
  fault: Fault | null;
}>;

class StudentFault extends Error {
  constructor(readonly fault: Fault) {
    super(fault.message);
  }
}

/** True for the error a wrapped student function throws (it carries the Fault). */
export function isStudentFault(err: unknown): err is StudentFault {
  return err instanceof StudentFault;
}

const copyVec = (v: Vec2): Vec2 => ({ x: v.x, y: v.y });
const copyWall = (w: Segment): Segment => ({ a: copyVec(w.a), b: copyVec(w.b) });

export type Locate = (err: unknown) => { line: number } | null;

/**
 * The hooks for stepWorksheet and the probe: each student function in `use` wrapped so that a
 * throw or a bad value becomes a StudentFault naming it; `announce` hears the exercise about to
 * run whenever it changes (so the page's watchdog can name an endless loop's function).
 * isCollidingWith and collisionResponse are always present (the worksheet's, built on the
 * student's vectors, when not in use), so the step is always the worksheet's Table2D.Update.
 */
export function studentHooks(
  fns: Partial<Record<Exercise, unknown>>,
  use: readonly Exercise[],
  locate: Locate,
  announce: (exercise: Exercise) => void = () => undefined,
): Required<WorksheetHooks> {
  let last: Exercise | null = null;
  // `args` are fresh copies for the student's function; the fault's text describes `given`,
  // the scene's own values (so a function that changes its arguments is shown what it got),
  // and is only built when there is a fault (a batch makes hundreds of calls).
  const call = (
    exercise: WorksheetPlayExercise,
    args: readonly unknown[],
    given: readonly unknown[],
  ): unknown => {
    if (exercise !== last) {
      last = exercise;
      announce(exercise);
    }
    const fn = fns[exercise] as (...a: unknown[]) => unknown;
    const describe = () =>
      JSON.stringify(
        Object.fromEntries(EXERCISE_INFO[exercise].params.map((p, i) => [p, given[i]])),
      );
    let raw: unknown;
    try {
      raw = fn(...args);
    } catch (err) {
      throw new StudentFault({
        exercise,
        call: signature(exercise),
        message: `threw ${errorText(err)}`,
        input: describe(),
        line: locate(err)?.line ?? null,
      });
    }
    const shaped = readReturned(EXERCISE_INFO[exercise].returns, raw, EXERCISE_INFO[exercise].fn);
    if (!shaped.ok) {
      throw new StudentFault({
        exercise,
        call: signature(exercise),
        message: shaped.message,
        input: describe(),
        line: null,
      });
    }
    return shaped.value;
  };
  const on = (e: WorksheetPlayExercise): boolean => use.includes(e) && typeof fns[e] === 'function';
  const given: WorksheetHooks = {
    ...(on('wallVector') && {
      wallVector: (wall: Segment) => call('wallVector', [copyWall(wall)], [wall]) as Vec2,
    }),
    ...(on('normalVector') && {
      normalVector: (wall: Segment) => call('normalVector', [copyWall(wall)], [wall]) as Vec2,
    }),
    ...(on('isColliding') && {
      isCollidingWith: (ball: Ball, wall: Segment) =>
        call(
          'isColliding',
          [
            {
              position: copyVec(ball.position),
              velocity: copyVec(ball.velocity),
              radius: ball.radius,
            },
            copyWall(wall),
          ],
          [ball, wall],
        ) as boolean,
    }),
    ...(on('response') && {
      collisionResponse: (vi: Vec2, wall: Segment) =>
        call('response', [copyVec(vi), copyWall(wall)], [vi, wall]) as Vec2,
    }),
  };
  return resolveHooks(given);
}

/** The student's answers for `state` (the page draws these instead of calling their code). */
export function probeWorksheet(
  state: WorksheetState,
  hooks: Required<WorksheetHooks>,
): WorksheetProbe {
  return {
    ball: state.ball.position,
    radius: state.ball.radius,
    walls: allWalls(state).map((wall) => ({
      wall,
      wallVector: hooks.wallVector(wall),
      normalVector: hooks.normalVector(wall),
      colliding: hooks.isCollidingWith(state.ball, wall),
    })),
  };
}

function asFault(err: unknown, use: readonly Exercise[]): Fault {
  if (err instanceof StudentFault) return err.fault;
  const exercise = use.find((e) => e === 'response') ?? use[0] ?? 'isColliding';
  return {
    exercise,
    call: signature(exercise),
    message: errorText(err),
    input: '',
    line: null,
  };
}

/**
 * Advances `state` by `steps` (0…MAX_BATCH) fixed steps of `dt` on the student's functions and
 * probes the state it ends in. A fault stops at the step it happened in: the steps before it are
 * kept (their records and the state after them), the probe is null.
 */
export function playWorksheet(
  state: WorksheetState,
  dt: number,
  steps: number,
  hooks: Required<WorksheetHooks>,
  use: readonly Exercise[],
): WorksheetBatchResult {
  const n = Math.max(0, Math.min(MAX_BATCH, Math.floor(steps)));
  const records: WorksheetStepRecord[] = [];
  let s = state;
  try {
    for (let i = 0; i < n; i++) {
      const r = stepWorksheet(s, dt, hooks);
      s = r.state;
      const v = s.ball.velocity;
      records.push({ events: r.events, trail: v.x !== 0 || v.y !== 0 ? s.ball.position : null });
    }
    return { state: s, steps: records, probe: probeWorksheet(s, hooks), fault: null };
  } catch (err) {
    return { state: s, steps: records, probe: null, fault: asFault(err, use) };
  }
}
