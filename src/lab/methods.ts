/**
 * The methods the lab compares, by name: Ricochet's own (from src/physics `advanceBall`), `auto`,
 * and the real engines (src/lab/engines.ts). Each makes a Simulation of a scene that steps by a
 * fixed dt and reports its balls in the scene's units.
 */
import {
  advanceBall,
  advanceBalls,
  createBallWorld,
  createWallIndex,
  type Ball,
  type BallsResult,
  type StepOptions,
  type StepResult,
  type Vec2,
  type WallIndex,
} from '../physics/index';
import { pairClearance, wallClearance } from './auto';
import { loadedEngine } from './engineLoad';
import { createEngineSimulation, createMatterSimulation, PLANCK_LAB } from './engines';
import { LAB_MAX_BOUNCES, METHOD_NAMES, type MethodName } from './names';
import type { LabScene } from './scenes';
import type { Simulation, SimulationOptions } from './simulation';

export type { MethodName } from './names';
export { METHOD_NAMES } from './names';
export type { Simulation, SimulationOptions } from './simulation';

export type MethodSpec = Readonly<{
  name: MethodName;
  family: 'ricochet' | 'engine';
  /** One line for the lab page and the docs. */
  describe: string;
  create(scene: LabScene, options?: SimulationOptions): Simulation;
}>;

/** A swept step's contact positions: the centre touches at point + r·normal. */
function contactCentres(result: StepResult): Vec2[] {
  const r = result.ball.radius;
  return result.hits.map((h) => ({ x: h.point.x + h.normal.x * r, y: h.point.y + h.normal.y * r }));
}

function ricochetOptions(name: MethodName): StepOptions {
  switch (name) {
    case 'discrete':
      return { method: 'discrete' };
    case 'pushout':
      return { method: 'pushout' };
    case 'substep-2':
      return { method: 'substep', substeps: 2 };
    case 'substep-4':
      return { method: 'substep', substeps: 4 };
    case 'substep-8':
      return { method: 'substep', substeps: 8 };
    case 'substep-16':
      return { method: 'substep', substeps: 16 };
    default:
      return { method: 'swept', maxBounces: LAB_MAX_BOUNCES };
  }
}

/** The lab's multi-ball step: advanceBalls with the scene's restitutions and a cap of LAB_MAX_BOUNCES per ball. */
function ballsStep(
  scene: LabScene,
  walls: WallIndex,
  balls: readonly Ball[],
  dt: number,
  options: StepOptions,
): BallsResult {
  return advanceBalls(balls, walls, dt, {
    method: options.method,
    substeps: options.substeps,
    restitution: scene.wallRestitution,
    ballRestitution: scene.ballRestitution,
    maxEvents: LAB_MAX_BOUNCES * balls.length,
  });
}

/** Each of the n balls' centre at every contact of a multi-ball step, in time order. */
function ballPaths(n: number, result: Pick<BallsResult, 'hits'>): Vec2[][] {
  const paths: Vec2[][] = Array.from({ length: n }, () => []);
  for (const h of result.hits) {
    paths[h.ball]!.push(h.position);
    if (h.kind === 'ball') paths[h.index]!.push(h.otherPosition!);
  }
  return paths;
}

/**
 * Counts contacts, capped steps and the simulated time those lost (stats `contacts`,
 * `cappedSteps`, `timeLeft`).
 */
class CapCounter {
  contacts = 0;
  cappedSteps = 0;
  timeLeft = 0;
  add(r: { capped: boolean; timeLeft: number; hits: readonly unknown[]; contacts?: number }): void {
    this.contacts += r.contacts ?? r.hits.length;
    if (r.capped) {
      this.cappedSteps++;
      this.timeLeft += r.timeLeft;
    }
  }
}

/**
 * One of Ricochet's fixed methods on a scene: advanceBall for one ball, advanceBalls for
 * several (swept: createBallWorld, advanceBalls' step with its queue kept between steps), all
 * against the scene's walls indexed once (createWallIndex).
 */
function createRicochet(
  scene: LabScene,
  name: MethodName,
  sim: SimulationOptions = {},
): Simulation {
  const base = ricochetOptions(name);
  const options: StepOptions = { ...base, restitution: scene.wallRestitution };
  let balls: readonly Ball[] = scene.balls;
  const walls = createWallIndex(scene.walls);
  const single = balls.length === 1;
  const record = sim.recordPaths === true && options.method === 'swept';
  let paths: Vec2[][] | null = null;
  const caps = new CapCounter();
  // Several balls, swept: one persistent world (the event queue kept between steps), with
  // advanceBalls' restitutions and cap. Its balls are read from it only when asked for (the
  // world builds them lazily: the gas benches read them twice a run, not every step), and its
  // contacts are objects only when the paths are recorded (otherwise only counted).
  const world =
    !single && options.method === 'swept'
      ? createBallWorld(balls, walls, {
          restitution: scene.wallRestitution,
          ballRestitution: scene.ballRestitution,
          maxEvents: LAB_MAX_BOUNCES * balls.length,
          hits: record,
        })
      : null;
  return {
    step(dt) {
      if (single) {
        const result = advanceBall(balls[0]!, walls, dt, options);
        balls = [result.ball];
        caps.add(result);
        if (record) paths = [contactCentres(result)];
      } else if (world !== null) {
        const result = world.step(dt);
        caps.add(result);
        if (record) paths = ballPaths(balls.length, result);
      } else {
        const result = ballsStep(scene, walls, balls, dt, options);
        balls = result.balls;
        caps.add(result);
        if (record) paths = ballPaths(balls.length, result);
      }
    },
    balls: () => (world !== null ? world.balls() : balls),
    paths: () => paths,
    stats: () => ({
      contacts: caps.contacts,
      cappedSteps: caps.cappedSteps,
      timeLeft: caps.timeLeft,
    }),
    dispose() {},
  };
}

/**
 * A discrete step that the auto rule has proved touches nothing: advanceBall's `discrete` move
 * (p + v·dt, the same floating-point operations) without its overlap tests, which would all be
 * empty.
 */
function freeFlight(b: Ball, dt: number): Ball {
  return {
    position: { x: b.position.x + b.velocity.x * dt, y: b.position.y + b.velocity.y * dt },
    velocity: b.velocity,
    radius: b.radius,
  };
}

/**
 * `auto` (rule in src/lab/auto.ts): a free discrete move while the clearance budget covers the
 * step, a swept step otherwise.
 */
function createAuto(scene: LabScene, sim: SimulationOptions = {}): Simulation {
  const record = sim.recordPaths === true;
  let paths: Vec2[][] | null = null;
  const swept: StepOptions = {
    method: 'swept',
    maxBounces: LAB_MAX_BOUNCES,
    restitution: scene.wallRestitution,
  };
  let balls: readonly Ball[] = scene.balls;
  const walls = createWallIndex(scene.walls);
  const single = balls.length === 1;
  // Remaining clearance to walls and (for several balls) between balls; NaN = measure again.
  let wallBudget = NaN;
  let pairBudget = NaN;
  let discreteSteps = 0;
  let sweptSteps = 0;
  const caps = new CapCounter();
  return {
    step(dt) {
      if (single) {
        const ball = balls[0]!;
        // The rule of chooseAutoMethod (discrete iff |v|·dt < clearance), with the travel
        // computed once and the clearance measured only when the budget no longer covers it
        // (looking AUTO_REACH steps ahead, so far walls are never visited).
        const travel = Math.hypot(ball.velocity.x, ball.velocity.y) * dt;
        if (!(travel < wallBudget)) wallBudget = wallClearance(ball, walls, AUTO_REACH * travel);
        if (travel < wallBudget) {
          wallBudget -= travel;
          balls = [freeFlight(ball, dt)];
          paths = null;
          discreteSteps++;
        } else {
          const result = advanceBall(ball, walls, dt, swept);
          balls = [result.ball];
          caps.add(result);
          if (record) paths = [contactCentres(result)];
          wallBudget = NaN;
          sweptSteps++;
        }
        return;
      }
      // Several balls: every ball must clear every wall, and every pair must clear each other,
      // with the fastest ball's travel (a pair can close by at most twice that).
      let vmax = 0;
      for (const b of balls) vmax = Math.max(vmax, Math.hypot(b.velocity.x, b.velocity.y));
      const travel = vmax * dt;
      if (!(travel < wallBudget && 2 * travel < pairBudget)) {
        wallBudget = Infinity;
        for (const b of balls) {
          wallBudget = Math.min(wallBudget, wallClearance(b, walls, AUTO_REACH * travel));
          if (!(travel < wallBudget)) break; // no need to look further: this step is swept
        }
        pairBudget = travel < wallBudget ? pairClearance(balls) : NaN;
      }
      if (travel < wallBudget && 2 * travel < pairBudget) {
        wallBudget -= travel;
        pairBudget -= 2 * travel;
        balls = balls.map((b) => freeFlight(b, dt));
        paths = null;
        discreteSteps++;
      } else {
        const result = ballsStep(scene, walls, balls, dt, swept);
        balls = result.balls;
        caps.add(result);
        paths = record ? ballPaths(balls.length, result) : null;
        wallBudget = NaN;
        pairBudget = NaN;
        sweptSteps++;
      }
    },
    balls: () => balls,
    paths: () => paths,
    stats: () => ({
      discreteSteps,
      sweptSteps,
      contacts: caps.contacts,
      cappedSteps: caps.cappedSteps,
      timeLeft: caps.timeLeft,
    }),
    dispose() {},
  };
}

/** How many steps of travel auto looks ahead for walls when it measures the clearance. */
const AUTO_REACH = 16;

const SUBSTEP_SPEC = (n: 2 | 4 | 8 | 16): MethodSpec => ({
  name: `substep-${n}`,
  family: 'ricochet',
  describe: `Discrete done ${n} times per step with dt / ${n}.`,
  create: (s, o) => createRicochet(s, `substep-${n}`, o),
});

/** Every method's spec, keyed by name: the compiler checks that each MethodName has one. */
export const METHOD_SPECS: Readonly<Record<MethodName, MethodSpec>> = {
  discrete: {
    name: 'discrete',
    family: 'ricochet',
    describe: "The worksheet's way: move, then bounce off walls it overlaps and approaches.",
    create: (s, o) => createRicochet(s, 'discrete', o),
  },
  pushout: {
    name: 'pushout',
    family: 'ricochet',
    describe: 'Discrete, and push the ball back out along the normal until it just touches.',
    create: (s, o) => createRicochet(s, 'pushout', o),
  },
  'substep-2': SUBSTEP_SPEC(2),
  'substep-4': SUBSTEP_SPEC(4),
  'substep-8': SUBSTEP_SPEC(8),
  'substep-16': SUBSTEP_SPEC(16),
  swept: {
    name: 'swept',
    family: 'ricochet',
    describe: 'Continuous: earliest time of impact, move there, bounce, repeat with the time left.',
    create: (s, o) => createRicochet(s, 'swept', o),
  },
  auto: {
    name: 'auto',
    family: 'ricochet',
    describe:
      'A plain move while nothing can be touched this step (|v|·dt < clearance), else swept.',
    create: createAuto,
  },
  'matter-js': {
    name: 'matter-js',
    family: 'engine',
    describe: 'matter-js 0.20 with its defaults (one update per step).',
    create: (s) => createMatterSimulation(s, 1),
  },
  'matter-js-substep': {
    name: 'matter-js-substep',
    family: 'engine',
    describe: 'matter-js with 8 updates of dt / 8 per step.',
    create: (s) => createMatterSimulation(s, 8),
  },
  planck: {
    name: 'planck',
    family: 'engine',
    describe: 'planck.js 1.4 (Box2D) with its defaults (8 velocity, 3 position iterations).',
    create: (s, o) => createEngineSimulation(PLANCK_LAB, s, false, o),
  },
  'planck-bullet': {
    name: 'planck-bullet',
    family: 'engine',
    describe: 'planck.js with every ball a bullet (continuous collision against moving bodies).',
    create: (s, o) => createEngineSimulation(PLANCK_LAB, s, true, o),
  },
  rapier: {
    name: 'rapier',
    family: 'engine',
    describe: 'Rapier 0.21 (Rust, WebAssembly) with its defaults: 4 solver iterations, no CCD.',
    create: (s, o) => createEngineSimulation(loadedEngine('rapier'), s, false, o),
  },
  'rapier-ccd': {
    name: 'rapier-ccd',
    family: 'engine',
    describe: 'Rapier with continuous collision (CCD) on every ball.',
    create: (s, o) => createEngineSimulation(loadedEngine('rapier'), s, true, o),
  },
  box2d: {
    name: 'box2d',
    family: 'engine',
    describe: 'Box2D 2.4.1 itself (C++, box2d-wasm): 8 velocity, 3 position iterations.',
    create: (s, o) => createEngineSimulation(loadedEngine('box2d'), s, false, o),
  },
  'box2d-bullet': {
    name: 'box2d-bullet',
    family: 'engine',
    describe: 'Box2D with every ball a bullet (continuous collision against moving bodies).',
    create: (s, o) => createEngineSimulation(loadedEngine('box2d'), s, true, o),
  },
};

/** The method called `name`; RangeError for an unknown one. */
export function methodSpec(name: string): MethodSpec {
  const m = (METHOD_SPECS as Record<string, MethodSpec | undefined>)[name];
  if (m === undefined || !Object.hasOwn(METHOD_SPECS, name)) {
    throw new RangeError(`unknown method "${name}" (one of ${METHOD_NAMES.join(', ')})`);
  }
  return m;
}
