/**
 * Scale: the "gas" scene family (n equal discs in a square box at about 20 % area fraction,
 * random speeds, e = 1) run by every method, measured for cost per simulated second, contacts
 * per CPU-second, overlaps, escapes and energy drift. Pure and clock-injected,
 * so the bench (node, --jobs N) and the lab page (a pool of workers) call the same functions:
 *
 *   const cases = planScaling();                  // n × method, in a fixed order
 *   const row = measureScalingCase(cases[k], now); // one case; results other than the timings
 *                                                  // are the same on every run and worker
 *
 * Also here: the two single-purpose checks of the targets, a ball among many walls it
 * never touches (wallsScene); the pool break's steps are timed by scripts/benchPoolBreak.ts.
 */
import { createWallIndex, type Ball, type Segment } from '../physics/index';
import { mulberry32 } from '../sim/random';
import { pairClearance, wallClearance } from './auto';
import { methodSpec } from './methods';
import { METHOD_NAMES, type MethodName } from './names';
import { boxEdges, type LabScene } from './scenes';
import type { Simulation } from './simulation';

/** The gas sizes the issue asks for. */
export const SCALING_NS: readonly number[] = [16, 100, 1000, 5000];
/** Area covered by the discs: n·π·r² / L². */
export const GAS_AREA_FRACTION = 0.2;
/** Mean speed, radii per second, and the step (so a disc moves about 0.17 r per step). */
export const GAS_SPEED = 10;
export const GAS_DT = 1 / 60;

/**
 * n discs of radius 1 in a box of side L = √(n·π / areaFraction) (default 0.2): on a square
 * lattice of pitch p = L / ⌈√n⌉ (≈ 3.96 r at 0.2, 2.29 r at 0.6), each moved by up to ±j with
 * j = min(0.25, 0.4·(p − 2)) r, so two neighbours stay at least p − 2j > 2 r apart and no two
 * overlap, with speeds uniform in [0.5, 1.5]·GAS_SPEED in a uniform random direction, all from
 * mulberry32(seed): the same n, seed and fraction give the same scene everywhere. A fraction whose
 * lattice cannot hold the discs apart (p ≤ 2.05 r) is a RangeError.
 */
export function gasScene(n: number, seed = 1, areaFraction = GAS_AREA_FRACTION): LabScene {
  if (!Number.isInteger(n) || n < 1 || n > 100000) {
    throw new RangeError(`n must be a whole number from 1 to 100000 (got ${n})`);
  }
  const random = mulberry32(seed);
  const side = Math.sqrt((n * Math.PI) / areaFraction);
  const perRow = Math.ceil(Math.sqrt(n));
  const pitch = side / perRow;
  if (!(areaFraction > 0) || !(pitch > 2.05)) {
    throw new RangeError(
      `area fraction ${areaFraction} leaves no room for ${n} discs on a lattice (pitch ${pitch.toFixed(3)} r)`,
    );
  }
  const jitter = Math.min(0.25, 0.4 * (pitch - 2));
  const half = side / 2;
  const balls: Ball[] = [];
  for (let k = 0; k < n; k++) {
    const x = -half + pitch * ((k % perRow) + 0.5) + (random() - 0.5) * 2 * jitter;
    const y = -half + pitch * (Math.floor(k / perRow) + 0.5) + (random() - 0.5) * 2 * jitter;
    const angle = random() * 2 * Math.PI;
    const speed = GAS_SPEED * (0.5 + random());
    balls.push({
      position: { x, y },
      velocity: { x: speed * Math.cos(angle), y: speed * Math.sin(angle) },
      radius: 1,
    });
  }
  const box = { min: { x: -half, y: -half }, max: { x: half, y: half } };
  const walls = boxEdges(box);
  const percent = Math.round(areaFraction * 1000) / 10;
  return {
    id: 'pool-break', // the closest SceneId for the page's labels; `title` names the gas
    title: areaFraction === GAS_AREA_FRACTION ? `Gas of ${n}` : `Gas of ${n} at ${percent} %`,
    models: `${n} equal discs in a box at ${percent} % area fraction, random speeds; e = 1, no friction.`,
    notModelled: 'Anything but hard-disc collisions: energy must stay exactly constant.',
    radius: 1,
    walls,
    solids: walls.map((wall) => ({ kind: 'wall' as const, wall, thickness: 2 })),
    table: [box.min, { x: half, y: -half }, box.max, { x: -half, y: half }],
    balls,
    duration: n <= 100 ? 5 : 1,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

export type ScalingCase = Readonly<{ n: number; method: MethodName; seed: number }>;

/** Every (n, method) pair, n outermost, methods in METHOD_NAMES order; duplicates dropped. */
export function planScaling(
  options: { ns?: readonly number[]; methods?: readonly MethodName[]; seed?: number } = {},
): ScalingCase[] {
  const ns = [...new Set(options.ns ?? SCALING_NS)];
  const methods = [...new Set(options.methods ?? METHOD_NAMES)];
  const out: ScalingCase[] = [];
  for (const n of ns)
    for (const method of methods) out.push({ n, method, seed: options.seed ?? 1 });
  return out;
}

export type ScalingRow = Readonly<{
  n: number;
  method: MethodName;
  steps: number;
  simSeconds: number;
  /** Time taken (ms, from `now`) and per simulated second (ns). */
  ms: number;
  nsPerSimSecond: number;
  /** Contacts resolved (Ricochet's methods; 0 for the engines, which do not say). */
  contacts: number;
  contactsPerSecond: number;
  /** Deepest ball–ball or ball–wall overlap at the end and midway, in radii (≤ 0: none). */
  maxOverlap: number;
  /** Centres outside the box at the end. */
  escapes: number;
  /** |E_end − E_0| / E_0, and that divided by the contacts (NaN without contacts). */
  energyDrift: number;
  energyDriftPerContact: number;
  cappedSteps: number;
  error?: string;
}>;

function energy(balls: readonly Ball[]): number {
  let e = 0;
  for (const b of balls) e += b.velocity.x * b.velocity.x + b.velocity.y * b.velocity.y;
  return e / 2;
}

/** The deepest overlap of the balls with each other and with the walls, in radii. */
export function overlapOf(balls: readonly Ball[], walls: readonly Segment[]): number {
  const index = createWallIndex(walls);
  let worst = -pairClearance(balls);
  for (const b of balls) worst = Math.max(worst, -wallClearance(b, index, b.radius));
  return worst;
}

/**
 * Runs one case for its scene's duration: `now()` in milliseconds brackets the steps only
 * (creating the simulation and the checks are not timed).
 */
export function measureScalingCase(c: ScalingCase, now: () => number): ScalingRow {
  const scene = gasScene(c.n, c.seed);
  const steps = Math.round(scene.duration / GAS_DT);
  const base = { n: c.n, method: c.method, steps, simSeconds: steps * GAS_DT };
  let sim: Simulation | null = null;
  try {
    // Inside the try: a method that cannot start (an engine that failed to load) is an error row.
    sim = methodSpec(c.method).create(scene);
    let ms = 0;
    let midOverlap = -Infinity;
    for (let k = 0; k < steps; k++) {
      const t0 = now();
      sim.step(GAS_DT);
      ms += now() - t0;
      if (k === steps >> 1) midOverlap = overlapOf(sim.balls(), scene.walls);
    }
    const end = sim.balls();
    const half = scene.walls[1]!.a.x;
    const escapes = end.filter(
      (b) => !(Math.abs(b.position.x) <= half && Math.abs(b.position.y) <= half),
    ).length;
    const e0 = energy(scene.balls);
    const drift = Math.abs(energy(end) - e0) / e0;
    const stats = sim.stats();
    const contacts = stats.contacts ?? 0;
    return {
      ...base,
      ms,
      nsPerSimSecond: (ms * 1e6) / (steps * GAS_DT),
      contacts,
      contactsPerSecond: ms > 0 ? contacts / (ms / 1000) : NaN,
      maxOverlap: Math.max(midOverlap, overlapOf(end, scene.walls)),
      escapes,
      energyDrift: drift,
      energyDriftPerContact: contacts > 0 ? drift / contacts : NaN,
      cappedSteps: stats.cappedSteps ?? 0,
    };
  } catch (err) {
    return {
      ...base,
      ms: NaN,
      nsPerSimSecond: NaN,
      contacts: 0,
      contactsPerSecond: NaN,
      maxOverlap: NaN,
      escapes: 0,
      energyDrift: NaN,
      energyDriftPerContact: NaN,
      cappedSteps: 0,
      error: err instanceof Error ? err.message : String(err),
    };
  } finally {
    sim?.dispose();
  }
}

/**
 * One ball crossing a room 200 r wide among `count` short walls it never touches (a row of
 * 1-radius pieces along the far wall, 150 r from its path): the target is that the cost does not
 * grow with walls far away.
 */
export function wallsScene(count: number): LabScene {
  const walls: Segment[] = boxEdges({ min: { x: -100, y: -100 }, max: { x: 100, y: 100 } });
  for (let k = 0; k < count; k++) {
    const x = -95 + (190 * (k + 0.5)) / count;
    const w = Math.min(1, 190 / count / 2);
    walls.push({ a: { x, y: 90 }, b: { x: x + w, y: 90 } });
  }
  return {
    ...gasScene(1),
    title: `One ball among ${count} walls`,
    walls,
    solids: [],
    balls: [{ position: { x: -90, y: -60 }, velocity: { x: 37, y: 3 }, radius: 1 }],
    duration: 4,
  };
}
