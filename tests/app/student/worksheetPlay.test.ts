/**
 * The page's side of the worksheet on student code (src/app/student/worksheetPlay.ts) with the
 * real controller and a stand-in for the code worker that runs the worker's own logic
 * (src/student/worksheetPlay.ts) on this thread: frames of queued steps become batches, the
 * overlay draws the worker's probe, a drag during a batch wins, a fault pauses, a timeout falls
 * back to the built-in code.
 */
import { describe, expect, it } from 'vitest';
import { createWorksheetController } from '../../../src/app/pool/worksheetController';
import { TimeoutError } from '../../../src/app/student/runner';
import { createStudentWorksheet } from '../../../src/app/student/worksheetPlay';
import type { StudentFunctions } from '../../../src/app/student/panelTypes';
import { worksheetSnapshot } from '../../../src/app/snapshots/worksheet';
import {
  type WorksheetHooks,
  type WorksheetState,
  DEFAULT_WORKSHEET_SPEC,
  applyWorksheetAction,
  createWorksheet,
  stepWorksheet,
} from '../../../src/sim/worksheet';
import type { Exercise } from '../../../src/student/exercises';
import type { Fault, WorksheetBatch } from '../../../src/student/protocol';
import { WORKSHEET_PLAY, playWorksheet, studentHooks } from '../../../src/student/worksheetPlay';
import { SOLUTIONS, load } from '../../student/solutions';

const RIGHT = Object.fromEntries(WORKSHEET_PLAY.map((e) => [e, load(e, SOLUTIONS[e])])) as Partial<
  Record<Exercise, unknown>
>;

/** Yields one task at a time (every queued microtask runs in between) until `done()` holds. */
async function until(done: () => boolean, what: string): Promise<void> {
  for (let tasks = 0; !done(); tasks++) {
    if (tasks >= 1000) throw new Error(`${what}: not so after 1000 tasks`);
    await new Promise<void>((r) => setImmediate(r));
  }
}

/**
 * A code worker stand-in: the worker's logic, answering on a later task; `hold` delays replies.
 * `settled()` waits until no batch is out (a reply's follow-up request would be out by then);
 * `sent()` until one is.
 */
function fakeWorker(fns: Partial<Record<Exercise, unknown>>, options: { timeout?: boolean } = {}) {
  const held: (() => void)[] = [];
  let hold = false;
  let out = 0;
  const batches: number[] = [];
  const runner = {
    worksheet(b: Omit<WorksheetBatch, 'type' | 'id'>) {
      batches.push(b.steps);
      out++;
      return new Promise((resolve, reject) => {
        const answer = () => {
          out--;
          if (options.timeout) {
            reject(
              new TimeoutError('isCollidingWith(ball, wall) during play did not finish within 1 s'),
            );
            return;
          }
          const hooks = studentHooks(fns, b.use, () => null);
          resolve({
            type: 'worksheet',
            id: 1,
            ...playWorksheet(b.state, b.dt, b.steps, hooks, b.use),
            ms: 0,
          });
        };
        if (hold) held.push(answer);
        else setTimeout(answer, 0);
      });
    },
  };
  return {
    fns: { exercises: WORKSHEET_PLAY, runner } as unknown as StudentFunctions,
    batches,
    hold(on: boolean) {
      hold = on;
      if (!on) for (const a of held.splice(0)) a();
    },
    async settled(): Promise<void> {
      // One task first, so steps and probes asked for just now have been sent.
      await new Promise<void>((r) => setImmediate(r));
      await until(() => out === 0, 'every batch answered');
    },
    sent: () => until(() => out > 0, 'a batch is out'),
  };
}

/** What the page draws and state() returns: the controller's snapshot, typed. */
const snap = (c: { state: WorksheetState; hooks: WorksheetHooks | undefined }) =>
  worksheetSnapshot(c.state, true, c.hooks);

function setUp(fns: Partial<Record<Exercise, unknown>>, options: { timeout?: boolean } = {}) {
  const c = createWorksheetController(
    createWorksheet({ ...DEFAULT_WORKSHEET_SPEC, method: 'discrete' }),
    {
      play: () => undefined,
      notify: () => undefined,
      limits: { trailPoints: 500, logLines: 50, marks: 10 },
    },
    { maxSpeed: 40 },
  );
  const faults: Fault[] = [];
  const fallbacks: string[] = [];
  const answers = { count: 0 };
  const play = createStudentWorksheet(c, {
    onFault: (f) => faults.push(f),
    onFallback: (m) => fallbacks.push(m),
    onAnswer: () => void answers.count++,
  });
  const worker = fakeWorker(fns, options);
  return { c, play, worker, faults, fallbacks, answers };
}

describe('the worksheet played through the code worker', () => {
  it('frames of steps become batches and the scene follows the built-in discrete step', async () => {
    const { c, play, worker } = setUp(RIGHT);
    play.use(worker.fns);
    c.shoot({ x: 10, y: 1 });
    let ref = applyWorksheetAction(
      createWorksheet({ ...DEFAULT_WORKSHEET_SPEC, method: 'discrete' }),
      {
        type: 'shoot',
        velocity: { x: 10, y: 1 },
      },
    ).state;
    for (let frame = 0; frame < 50; frame++) {
      c.step(c.dt);
      c.step(c.dt); // two steps a frame, as at 100 Hz on a 50 Hz screen
      await worker.settled();
      for (let i = 0; i < 2; i++) ref = stepWorksheet(ref, ref.dt).state;
      expect(c.state.steps).toBe(ref.steps);
      const d = Math.hypot(
        c.state.ball.position.x - ref.ball.position.x,
        c.state.ball.position.y - ref.ball.position.y,
      );
      expect(d).toBeLessThan(1e-9);
    }
    expect(c.state.lastBounce).not.toBeNull();
    expect(worker.batches.filter((n) => n > 0).every((n) => n === 2)).toBe(true);
    expect(play.stepsRun).toBe(100);
  });

  it("draws the student's normal from the probe, while paused (no step taken)", async () => {
    const wrong = { ...RIGHT, normalVector: () => ({ x: 0, y: 2 }) };
    const { c, play, worker, answers } = setUp(wrong);
    const steps = c.state.steps;
    play.use(worker.fns);
    await worker.settled();
    // The page is told, so a paused scene's sleeping loop draws the probe's answers: no input
    // comes to wake it, and the picture would keep the built-in normal.
    expect(answers.count).toBeGreaterThan(0);
    expect(snap(c).overlay.normal).toEqual({ x: 0, y: 2 });
    expect(c.state.steps).toBe(steps);
    play.use(null);
    const n = snap(c).overlay.normal!;
    expect(Math.hypot(n.x, n.y)).toBeCloseTo(1, 12); // the built-in normal again
  });

  it('a drag while a batch is out wins: the late answer is refused, and the probe follows the ball', async () => {
    const { c, play, worker } = setUp(RIGHT);
    play.use(worker.fns);
    await worker.settled();
    c.shoot({ x: 10, y: 1 });
    worker.hold(true);
    c.step(c.dt);
    await worker.sent(); // the batch is out
    c.drag({ kind: 'ball', id: 0 }, { x: 4, y: 0 }); // onto the wall
    worker.hold(false);
    await worker.settled();
    expect(c.state.ball.position).toEqual({ x: 4, y: 0 });
    // The status asks the student's IsCollidingWith through the probe: colliding on the wall.
    snap(c);
    await worker.settled();
    expect(snap(c).colliding).toBe(true);
  });

  it('a fault pauses the scene with it; nothing moves until the student acts', async () => {
    const nan = { ...RIGHT, response: () => ({ x: Number.NaN, y: 0 }) };
    const { c, play, worker, faults } = setUp(nan);
    play.use(worker.fns);
    c.shoot({ x: 10, y: 1 });
    for (let f = 0; f < 120 && faults.length === 0; f++) {
      c.step(c.dt);
      await worker.settled();
    }
    expect(faults).toHaveLength(1);
    expect(faults[0]!.call).toBe('collisionResponse(vi, wall)');
    const at = c.state;
    const sent = worker.batches.length;
    c.step(c.dt);
    await worker.settled();
    expect(c.state).toBe(at);
    expect(worker.batches.length, 'the step was refused, not sent to the worker').toBe(sent);
  });

  it('a watchdog timeout hands the scene back to the built-in code', async () => {
    const { c, play, worker, fallbacks } = setUp(RIGHT, { timeout: true });
    play.use(worker.fns);
    c.shoot({ x: 10, y: 1 });
    c.step(c.dt);
    await worker.settled();
    expect(fallbacks).toEqual([
      'isCollidingWith(ball, wall) during play did not finish within 1 s',
    ]);
  });
});
