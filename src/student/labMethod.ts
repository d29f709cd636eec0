/**
 * "Your code" as a lab method: the student's isCollidingWith and collisionResponse step one of the
 * lab's single-ball scenes the worksheet's way (Table2D.Update: move by v·dt, then for each wall,
 * if isCollidingWith(ball, wall), v = collisionResponse(v, wall)). The stepping happens in a
 * sandbox (src/app/student/realm/harness.js, `lab`), which sends back the ball after every step;
 * this file measures that trajectory as the lab measures its own methods, on the page: the
 * largest position error against the exact event-driven solution (src/lab/reference.ts
 * `solveReference`), tunnels, escapes, sticking and energy (MetricsRecorder). The cost is timed
 * by the page's clock (src/app/lab/yourCodeRun.ts), never by one the student's code could replace.
 */
import type { Ball, Segment } from '../physics';
import { classifyFailure, MetricsRecorder } from '../lab/metrics';
import { solveReference } from '../lab/reference';
import { buildScene, type LabScene } from '../lab/scenes';
import {
  type YourCodeProblem,
  type YourCodeRow,
  type YourCodeScene,
  YOUR_CODE_DT,
  YOUR_CODE_SCENES,
  YOUR_CODE_SPEEDS,
} from './protocol';

export {
  type YourCodeProblem,
  type YourCodeRow,
  type YourCodeScene,
  YOUR_CODE_DT,
  YOUR_CODE_SCENES,
  YOUR_CODE_SPEEDS,
};

export const YOUR_CODE_DURATION_SCALE = 0.5;

/** A cell's scene: the lab's, at half its duration, with its one ball. */
export function yourCodeScene(id: YourCodeScene, speed: number): LabScene {
  if (!(YOUR_CODE_SCENES as readonly string[]).includes(id)) {
    throw new RangeError(`"your code" runs on ${YOUR_CODE_SCENES.join(', ')}, not ${id}`);
  }
  const built = buildScene(id, speed);
  if (built.balls.length !== 1) throw new RangeError(`${id} has several balls`);
  return { ...built, duration: built.duration * YOUR_CODE_DURATION_SCALE };
}

export const stepsOf = (scene: LabScene, dt: number): number =>
  Math.max(1, Math.round(scene.duration / dt));

/** What the sandbox is asked to step: the scene's ball and walls, as plain numbers. */
export function labRequest(scene: LabScene, dt: number) {
  const b = scene.balls[0]!;
  return {
    ball: { position: { ...b.position }, velocity: { ...b.velocity }, radius: b.radius },
    walls: scene.walls.map((w: Segment) => ({ a: { ...w.a }, b: { ...w.b } })),
    dt,
    steps: stepsOf(scene, dt),
  };
}

/** The ball after step k of a trajectory (4 numbers a step: x, y, vx, vy). */
function ballAt(trajectory: Float64Array, k: number, radius: number): Ball {
  return {
    position: { x: trajectory[4 * k]!, y: trajectory[4 * k + 1]! },
    velocity: { x: trajectory[4 * k + 2]!, y: trajectory[4 * k + 3]! },
    radius,
  };
}

/**
 * The row for a trajectory the student's method produced on `scene` (`steps + 1` balls), with
 * the lab's metrics; the cost and any problem are the caller's.
 */
export function measureTrajectory(
  id: YourCodeScene,
  speed: number,
  dt: number,
  trajectory: Float64Array,
  contacts: number,
): YourCodeRow {
  const scene = yourCodeScene(id, speed);
  const steps = stepsOf(scene, dt);
  if (trajectory.length !== 4 * (steps + 1)) {
    throw new RangeError(
      `a trajectory of ${steps} steps has ${4 * (steps + 1)} numbers, not ${trajectory.length}`,
    );
  }
  const r = scene.balls[0]!.radius;
  const rec = new MetricsRecorder(scene, solveReference(scene), dt);
  rec.observe([ballAt(trajectory, 0, r)]);
  for (let k = 1; k <= steps; k++) rec.observe([ballAt(trajectory, k, r)], null);
  const m = rec.result();
  return {
    scene: id,
    speed,
    dt,
    positionError: m.positionError,
    failure: m.nonFinite ? 'energy' : classifyFailure(m),
    tunnels: m.tunnels,
    contacts,
    nsPerSimSecond: NaN,
    failureBall: m.firstFailure?.balls[0] ?? null,
    failureStep: m.firstFailure?.step ?? null,
    problem: null,
  };
}

/** A row for a cell that could not be measured (too slow, a throw, a bad value). */
export function unmeasured(
  id: YourCodeScene,
  speed: number,
  dt: number,
  problem: YourCodeProblem,
): YourCodeRow {
  return {
    scene: id,
    speed,
    dt,
    positionError: NaN,
    failure: 'fine',
    tunnels: 0,
    contacts: 0,
    nsPerSimSecond: NaN,
    failureBall: null,
    failureStep: null,
    problem,
  };
}
