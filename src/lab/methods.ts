/**
 * The methods the lab compares, by name: Ricochet's own (from src/physics `advanceBall`), `auto`,
 * and the real engines (src/lab/engines.ts). Each makes a Simulation of a scene that steps by a
 * fixed dt and reports its balls in the scene's units.
 */
import {
  advanceBall,
  type Ball,
  type StepOptions,
  type StepResult,
  type Vec2,
} from '../physics/index';
import { pairClearance, wallClearance } from './auto';
import { createMatterSimulation, createPlanckSimulation } from './engines';
import { stepBallsDiscrete, stepBallsSwept } from './multiBall';
import { LAB_MAX_BOUNCES_VALUE } from './plans';
import type { LabScene } from './scenes';

export type MethodName =
  | 'discrete'
  | 'pushout'
  | 'substep-2'
  | 'substep-4'
  | 'substep-8'
  | 'substep-16'
  | 'swept'
  | 'auto'
  | 'matter-js'
  | 'matter-js-substep'
  | 'planck'
  | 'planck-bullet';

/** A running simulation of one scene by one method. */
export interface Simulation {
  /** Advances every ball by dt seconds. */
  step(dt: number): void;
  /** The balls now, in scene units (radii, radii per second). */
  balls(): readonly Ball[];
  /**
   * With `recordPaths`, each ball's centre at every contact within the last step (for methods
   * that bounce several times per step); null when the path of a step is its straight chord.
   */
  paths(): readonly (readonly Vec2[])[] | null;
  /** Counters worth reporting (for auto: how many steps were discrete and swept). */
  stats(): Readonly<Record<string, number>>;
  /** Releases engine state and restores any global settings changed for the run. */
  dispose(): void;
}

export type MethodSpec = Readonly<{
  name: MethodName;
  family: 'ricochet' | 'engine';
  /** One line for the lab page and the docs. */
  describe: string;
  create(scene: LabScene, options?: SimulationOptions): Simulation;
}>;

export type SimulationOptions = Readonly<{ recordPaths?: boolean }>;

/** A swept step's contact positions: the centre touches at point + r·normal. */
function contactCentres(result: StepResult): Vec2[] {
  const r = result.ball.radius;
  return result.hits.map((h) => ({ x: h.point.x + h.normal.x * r, y: h.point.y + h.normal.y * r }));
}

/**
 * The lab's `swept` raises advanceBall's bounce cap from 32 to 256: the cap is a guard against
 * endless loops, and at 2000 radii per step in a 30-radius room a step holds ~70 bounces, so at
 * 32 the ball would stop short and lose time. Every other option is the physics' default.
 */
export const LAB_MAX_BOUNCES = LAB_MAX_BOUNCES_VALUE;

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

/** One swept step of several balls among the scene's walls, with each ball's contact path when recording. */
function sweptBallsStep(
  scene: LabScene,
  balls: readonly Ball[],
  dt: number,
  record: boolean,
): { balls: readonly Ball[]; paths: Vec2[][] | null } {
  const paths: Vec2[][] | null = record ? balls.map(() => []) : null;
  const next = stepBallsSwept(
    balls,
    scene.walls,
    dt,
    scene.wallRestitution,
    scene.ballRestitution,
    paths ?? undefined,
  );
  return { balls: next, paths };
}

/** One of Ricochet's fixed methods on a scene: advanceBall for one ball, the multi-ball step for several. */
function createRicochet(
  scene: LabScene,
  name: MethodName,
  sim: SimulationOptions = {},
): Simulation {
  const base = ricochetOptions(name);
  const options: StepOptions = { ...base, restitution: scene.wallRestitution };
  let balls: readonly Ball[] = scene.balls;
  const walls = scene.walls;
  const single = balls.length === 1;
  const record = sim.recordPaths === true && options.method === 'swept';
  let paths: Vec2[][] | null = null;
  return {
    step(dt) {
      if (single) {
        const result = advanceBall(balls[0]!, walls, dt, options);
        balls = [result.ball];
        if (record) paths = [contactCentres(result)];
      } else if (options.method === 'swept') {
        ({ balls, paths } = sweptBallsStep(scene, balls, dt, record));
      } else {
        balls = stepBallsDiscrete(
          balls,
          walls,
          dt,
          options,
          scene.ballRestitution,
          options.method === 'pushout',
        );
      }
    },
    balls: () => balls,
    paths: () => paths,
    stats: () => ({}),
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
  const walls = scene.walls;
  const single = balls.length === 1;
  // Remaining clearance to walls and (for several balls) between balls; NaN = measure again.
  let wallBudget = NaN;
  let pairBudget = NaN;
  let discreteSteps = 0;
  let sweptSteps = 0;
  return {
    step(dt) {
      if (single) {
        const ball = balls[0]!;
        // The rule of chooseAutoMethod (discrete iff |v|·dt < clearance), with the travel
        // computed once and the clearance measured only when the budget no longer covers it.
        const travel = Math.hypot(ball.velocity.x, ball.velocity.y) * dt;
        if (!(travel < wallBudget)) wallBudget = wallClearance(ball, walls);
        if (travel < wallBudget) {
          wallBudget -= travel;
          balls = [freeFlight(ball, dt)];
          paths = null;
          discreteSteps++;
        } else {
          const result = advanceBall(ball, walls, dt, swept);
          balls = [result.ball];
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
        for (const b of balls) wallBudget = Math.min(wallBudget, wallClearance(b, walls));
        pairBudget = pairClearance(balls);
      }
      if (travel < wallBudget && 2 * travel < pairBudget) {
        wallBudget -= travel;
        pairBudget -= 2 * travel;
        balls = balls.map((b) => freeFlight(b, dt));
        paths = null;
        discreteSteps++;
      } else {
        ({ balls, paths } = sweptBallsStep(scene, balls, dt, record));
        wallBudget = NaN;
        pairBudget = NaN;
        sweptSteps++;
      }
    },
    balls: () => balls,
    paths: () => paths,
    stats: () => ({ discreteSteps, sweptSteps }),
    dispose() {},
  };
}

export const METHOD_SPECS: readonly MethodSpec[] = [
  {
    name: 'discrete',
    family: 'ricochet',
    describe: "The worksheet's way: move, then bounce off walls it overlaps and approaches.",
    create: (s, o) => createRicochet(s, 'discrete', o),
  },
  {
    name: 'pushout',
    family: 'ricochet',
    describe: 'Discrete, and push the ball back out along the normal until it just touches.',
    create: (s, o) => createRicochet(s, 'pushout', o),
  },
  ...([2, 4, 8, 16] as const).map((n): MethodSpec => ({
    name: `substep-${n}`,
    family: 'ricochet',
    describe: `Discrete done ${n} times per step with dt / ${n}.`,
    create: (s, o) => createRicochet(s, `substep-${n}`, o),
  })),
  {
    name: 'swept',
    family: 'ricochet',
    describe: 'Continuous: earliest time of impact, move there, bounce, repeat with the time left.',
    create: (s, o) => createRicochet(s, 'swept', o),
  },
  {
    name: 'auto',
    family: 'ricochet',
    describe:
      'A plain move while nothing can be touched this step (|v|·dt < clearance), else swept.',
    create: createAuto,
  },
  {
    name: 'matter-js',
    family: 'engine',
    describe: 'matter-js 0.20 with its defaults (one update per step).',
    create: (s) => createMatterSimulation(s, 1),
  },
  {
    name: 'matter-js-substep',
    family: 'engine',
    describe: 'matter-js with 8 updates of dt / 8 per step.',
    create: (s) => createMatterSimulation(s, 8),
  },
  {
    name: 'planck',
    family: 'engine',
    describe: 'planck.js 1.4 (Box2D) with its defaults (8 velocity, 3 position iterations).',
    create: (s, o) => createPlanckSimulation(s, false, o),
  },
  {
    name: 'planck-bullet',
    family: 'engine',
    describe: 'planck.js with every ball a bullet (continuous collision against moving bodies).',
    create: (s, o) => createPlanckSimulation(s, true, o),
  },
];

export const METHOD_NAMES: readonly MethodName[] = METHOD_SPECS.map((m) => m.name);

/** The method called `name`; RangeError for an unknown one. */
export function methodSpec(name: string): MethodSpec {
  const m = METHOD_SPECS.find((s) => s.name === name);
  if (!m) throw new RangeError(`unknown method "${name}" (one of ${METHOD_NAMES.join(', ')})`);
  return m;
}
