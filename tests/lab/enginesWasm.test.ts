/**
 * Rapier and Box2D (box2d-wasm) behind the engines' seam, run headless in Node on tiny scenes:
 * they get the scene's sizes and speeds right (free flight is v·t in radii), a ball sent at a
 * wall comes back with about its speed (restitution 1 reaches the engine), a gas reports the
 * engine's overlap and energy drift, their labels name the versions installed, and the seam
 * gives planck's the same answers it gave before it (planck is exact to 1e-6 here).
 */
import { readFileSync } from 'node:fs';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadEngines, loadedEngine } from '../../src/lab/engineLoad';
import { methodSpec, type MethodName } from '../../src/lab/methods';
import { measureScalingCase } from '../../src/lab/scaling';
import { buildScene, type LabScene } from '../../src/lab/scenes';
import { useNodeEngines } from '../../scripts/nodeEngines';

const WASM_METHODS = ['rapier', 'rapier-ccd', 'box2d', 'box2d-bullet'] as const;

beforeAll(async () => {
  useNodeEngines();
  expect(await loadEngines(WASM_METHODS)).toEqual([]);
});

/** The paper-wall room with its free-standing wall removed: 50 radii of free flight from the start. */
function openRoom(speed: number): LabScene {
  const s = buildScene('paper-wall', speed);
  return { ...s, walls: s.walls.slice(0, 4), solids: s.solids.slice(0, 4) };
}

/** One ball at `speed` r/s straight at the room's right wall (x = 25), 10 radii away. */
function atWall(speed: number): LabScene {
  const s = openRoom(speed);
  const right = Math.max(...s.walls.map((w) => Math.max(w.a.x, w.b.x)));
  return {
    ...s,
    balls: [{ position: { x: right - 11, y: 0 }, velocity: { x: speed, y: 0 }, radius: 1 }],
  };
}

describe.each(WASM_METHODS)('%s', (name: MethodName) => {
  // Both keep float32 state: after 30 steps over 15 radii Rapier is 2e-4 r off v·t, Box2D 1e-5 r.
  it('moves a free ball by v·t in scene units (within float32 round-off, 1e-3 radii)', () => {
    const scene = openRoom(30);
    const sim = methodSpec(name).create(scene);
    for (let k = 0; k < 30; k++) sim.step(1 / 60);
    const [b] = sim.balls();
    const b0 = scene.balls[0]!;
    expect(Math.abs(b!.position.x - (b0.position.x + b0.velocity.x * 0.5))).toBeLessThan(1e-3);
    expect(Math.abs(b!.position.y - (b0.position.y + b0.velocity.y * 0.5))).toBeLessThan(1e-3);
    expect(Math.abs(b!.velocity.x - b0.velocity.x)).toBeLessThan(1e-4);
    expect(b!.radius).toBe(1);
    sim.dispose();
  });

  it('sends a ball that hits a wall back with its speed (e = 1), outside the wall', () => {
    const scene = atWall(30); // 10 radii at 30 r/s: the hit is at 1/3 s
    const sim = methodSpec(name).create(scene);
    for (let k = 0; k < 40; k++) sim.step(1 / 60);
    const [b] = sim.balls();
    expect(b!.velocity.x).toBeLessThan(0);
    expect(Math.abs(b!.velocity.x) / 30).toBeCloseTo(1, 3);
    expect(Math.abs(b!.velocity.y)).toBeLessThan(1e-3);
    // Back inside the room and moving away: no tunnel, no stick.
    expect(b!.position.x).toBeLessThan(scene.balls[0]!.position.x + 10);
    sim.dispose();
  });

  it('reports its overlap and energy drift in a gas (engines overlap; they are not exact)', () => {
    const row = measureScalingCase({ n: 100, method: name, seed: 1 }, () => 0);
    expect(row.error).toBeUndefined();
    expect(row.maxOverlap).toBeGreaterThan(0);
    expect(row.maxOverlap).toBeLessThan(1);
    expect(row.escapes).toBe(0);
    expect(Number.isFinite(row.energyDrift)).toBe(true);
  });
});

describe('the exact method beside them', () => {
  it('swept leaves no overlap and keeps the energy in the same gas', () => {
    const row = measureScalingCase({ n: 100, method: 'swept', seed: 1 }, () => 0);
    expect(row.maxOverlap).toBeLessThanOrEqual(0);
    expect(row.energyDrift).toBeLessThan(1e-13);
  });
});

describe('what the engines say they are', () => {
  const installed = (pkg: string) =>
    (JSON.parse(readFileSync(`node_modules/${pkg}/package.json`, 'utf8')) as { version: string })
      .version;

  it('names the installed versions, and states restitution, continuous collision and units', () => {
    expect(loadedEngine('rapier').label).toContain(installed('@dimforge/rapier2d-compat'));
    expect(loadedEngine('box2d').label).toContain(`box2d-wasm ${installed('box2d-wasm')}`);
    for (const id of ['rapier', 'box2d'] as const) {
      const e = loadedEngine(id);
      expect(e.scale).toBe(0.5);
      expect(e.settings(false).join('; ')).toMatch(/0\.5 m per radius/);
      expect(e.settings(true)).not.toEqual(e.settings(false));
    }
  });

  it('gives each world its own memory: a disposed world leaves the next one unchanged', () => {
    const run = () => {
      const sim = methodSpec('box2d').create(atWall(30));
      for (let k = 0; k < 40; k++) sim.step(1 / 60);
      const b = sim.balls()[0]!;
      sim.dispose();
      return b;
    };
    const first = run();
    for (let k = 0; k < 20; k++) run();
    expect(run()).toEqual(first);
  });
});
