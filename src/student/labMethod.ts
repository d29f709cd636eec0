/**
 * "Your code" as a lab method (issue 11, item 4): the student's isCollidingWith and
 * collisionResponse stepping one of the lab's single-ball scenes the worksheet's way (Table2D.
 * Update: move by v·dt, then for each wall, if isCollidingWith(ball, wall), v = response(v,
 * wall)), measured as the lab measures its own methods: the largest position error against the
 * exact event-driven solution (src/lab/reference.ts `solveReference`), tunnels, escapes, sticking
 * and energy (MetricsRecorder), and the cost in ns per simulated second. It runs in the code
 * worker (the lab's own worker refuses student code by design); pure, so node tests run it too.
 */
import type { Ball, Vec2 } from '../physics';
import type { WorksheetHooks } from '../sim/worksheet';
import { classifyFailure, MetricsRecorder } from '../lab/metrics';
import { solveReference } from '../lab/reference';
import { buildScene, type LabScene } from '../lab/scenes';
import type { Simulation } from '../lab/simulation';
import { errorText } from './check';
import { type Exercise, signature } from './exercises';
import {
  type Fault,
  type YourCodeRow,
  type YourCodeScene,
  YOUR_CODE_DT,
  YOUR_CODE_SCENES,
  YOUR_CODE_SPEEDS,
} from './protocol';

export { type YourCodeRow, type YourCodeScene, YOUR_CODE_DT, YOUR_CODE_SCENES, YOUR_CODE_SPEEDS };
import { isStudentFault } from './worksheetPlay';

export const YOUR_CODE_DURATION_SCALE = 0.5;
/** How long the cost is timed for (ms of the clock), and the most runs timed. */
const TIMED_MS = 40;
const MAX_RUNS = 2000;

type Hooks = Required<Pick<WorksheetHooks, 'isCollidingWith' | 'collisionResponse'>>;

/** The student's method on `scene` (one ball): the worksheet's move, then check and respond. */
export function yourCodeSimulation(scene: LabScene, hooks: Hooks): Simulation {
  if (scene.balls.length !== 1) throw new RangeError(`${scene.id} has several balls`);
  let ball: Ball = scene.balls[0]!;
  let contacts = 0;
  return {
    step(dt) {
      const p: Vec2 = {
        x: ball.position.x + ball.velocity.x * dt,
        y: ball.position.y + ball.velocity.y * dt,
      };
      ball = { ...ball, position: p };
      for (const wall of scene.walls) {
        if (!hooks.isCollidingWith(ball, wall)) continue;
        ball = { ...ball, velocity: hooks.collisionResponse(ball.velocity, wall) };
        contacts++;
      }
    },
    balls: () => [ball],
    paths: () => null,
    stats: () => ({ contacts }),
    dispose() {},
  };
}

/**
 * One cell of the lab's grid on the student's method: the run's metrics against the exact
 * solution, and its cost (`now` in ms; one timed run, as the page's Quick grid on a fast case).
 */
export function measureYourCode(
  id: YourCodeScene,
  speed: number,
  dt: number,
  hooks: Hooks,
  now: () => number,
): YourCodeRow {
  const built = buildScene(id, speed);
  const scene = { ...built, duration: built.duration * YOUR_CODE_DURATION_SCALE };
  const reference = solveReference(scene);
  const steps = Math.max(1, Math.round(scene.duration / dt));
  const sim = yourCodeSimulation(scene, hooks);
  const rec = new MetricsRecorder(scene, reference, dt);
  rec.observe(sim.balls());
  for (let k = 0; k < steps; k++) {
    sim.step(dt);
    rec.observe(sim.balls(), null);
  }
  const m = rec.result();
  // The cost: runs on their own, without the metrics, repeated until they span TIMED_MS of the
  // clock (a worker's clock may tick in 0.1 ms; one short run would read as 0), at most MAX_RUNS.
  let runs = 0;
  const t0 = now();
  let ms = 0;
  while (runs < MAX_RUNS && ms < TIMED_MS) {
    const timed = yourCodeSimulation(scene, hooks);
    for (let k = 0; k < steps; k++) timed.step(dt);
    runs++;
    ms = now() - t0;
  }
  return {
    scene: id,
    speed,
    dt,
    positionError: m.positionError,
    failure: m.nonFinite ? 'energy' : classifyFailure(m),
    tunnels: m.tunnels,
    contacts: sim.stats().contacts ?? 0,
    nsPerSimSecond: (ms * 1e6) / (runs * steps * dt),
    failureBall: m.firstFailure?.balls[0] ?? null,
    failureStep: m.firstFailure?.step ?? null,
  };
}

/** A lab request answered: the row, or the student's fault (a throw, a NaN) that stopped it. */
export function labCell(
  msg: Readonly<{ scene: YourCodeScene; speed: number; dt: number; use: readonly Exercise[] }>,
  hooks: Hooks,
  now: () => number,
): { row: YourCodeRow | null; fault: Fault | null } {
  if (!(YOUR_CODE_SCENES as readonly string[]).includes(msg.scene)) {
    throw new RangeError(`"your code" runs on ${YOUR_CODE_SCENES.join(', ')}, not ${msg.scene}`);
  }
  try {
    return {
      row: measureYourCode(msg.scene, msg.speed, msg.dt, hooks, now),
      fault: null,
    };
  } catch (err) {
    if (isStudentFault(err)) return { row: null, fault: err.fault };
    const exercise = msg.use.includes('response') ? 'response' : 'isColliding';
    return {
      row: null,
      fault: {
        exercise,
        call: signature(exercise),
        message: errorText(err),
        input: '',
        line: null,
      },
    };
  }
}
