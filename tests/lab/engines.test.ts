/**
 * The engine adapters get the scene's sizes and speeds right: in free flight (no wall within
 * reach) matter-js and planck move the ball exactly as far as v·t, in the scene's units; planck's
 * speed clamp is lifted for a run and restored after it; bad names and scenes are refused.
 */
import { Settings } from 'planck';
import { describe, expect, it } from 'vitest';
import { insideConvex } from '../../src/lab/metrics';
import { methodSpec, METHOD_NAMES } from '../../src/lab/methods';
import { buildScene, SCENE_IDS, type LabScene, type SceneId } from '../../src/lab/scenes';

/** The paper-wall room with its free-standing wall removed: 50 radii of free flight from the start. */
function openRoom(speed: number): LabScene {
  const s = buildScene('paper-wall', speed);
  return { ...s, walls: s.walls.slice(0, 4), solids: s.solids.slice(0, 4) };
}

describe('engine adapters', () => {
  it.each(['matter-js', 'matter-js-substep', 'planck', 'planck-bullet'] as const)(
    '%s moves a free ball by v·t in scene units',
    (name) => {
      const scene = openRoom(30); // 30 r/s along (1, 0.13): 0.5 s covers ~15 radii, no wall near
      const sim = methodSpec(name).create(scene);
      for (let k = 0; k < 30; k++) sim.step(1 / 60);
      const [b] = sim.balls();
      const b0 = scene.balls[0]!;
      expect(b!.position.x).toBeCloseTo(b0.position.x + b0.velocity.x * 0.5, 6);
      expect(b!.position.y).toBeCloseTo(b0.position.y + b0.velocity.y * 0.5, 6);
      expect(b!.velocity.x).toBeCloseTo(b0.velocity.x, 6);
      expect(b!.radius).toBe(1);
      sim.dispose();
    },
  );

  it('planck keeps a 1000-radii-per-step ball at its speed, and restores maxTranslation after', () => {
    const before = Settings.maxTranslation;
    const scene = openRoom(60_000);
    const sim = methodSpec('planck').create(scene);
    expect(Settings.maxTranslation).toBeGreaterThan(1e5);
    sim.step(1 / 6000); // 10 radii: still free flight
    const [b] = sim.balls();
    expect(Math.hypot(b!.velocity.x, b!.velocity.y)).toBeCloseTo(60_000, 3);
    sim.dispose();
    expect(Settings.maxTranslation).toBe(before);
  });
});

describe('bad input', () => {
  it('names the unknown method or scene', () => {
    expect(() => methodSpec('verlet')).toThrow(/unknown method "verlet"/);
    expect(() => buildScene('moon' as SceneId, 1)).toThrow(/unknown scene "moon"/);
    expect(() => buildScene('pong', -1)).toThrow(RangeError);
    expect(() => buildScene('pong', NaN)).toThrow(/speed/);
  });

  it('builds every scene with finite geometry and a ball inside its table', () => {
    expect(METHOD_NAMES).toHaveLength(16);
    for (const id of SCENE_IDS) {
      const s = buildScene(id, 100);
      expect(s.walls.length).toBeGreaterThan(2);
      for (const b of s.balls) {
        expect(Number.isFinite(b.position.x + b.position.y + b.velocity.x + b.velocity.y)).toBe(
          true,
        );
        expect(insideConvex(b.position, s.table)).toBe(true);
      }
    }
  });
});
