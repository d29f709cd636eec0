/**
 * The lab's `pool-break` scene is src/sim/pool's table with LAB_TABLE_RULES, in radii: the same
 * walls, rack and motion as the pool page's table under those rules (one code path, one
 * geometry), and labBreakTable turns its balls back into the table.
 */
import { describe, expect, it } from 'vitest';
import { METHOD_SPECS } from '../../src/lab/methods';
import { labBreakTable } from '../../src/lab/poolTable';
import { buildScene } from '../../src/lab/scenes';
import { LAB_TABLE_RULES, rackBreak, stepTable, tableWalls } from '../../src/sim/pool';

const R = 0.028575;

describe('the lab pool break is the real table in radii', () => {
  const scene = buildScene('pool-break', 300);
  const table = rackBreak({ rules: LAB_TABLE_RULES });

  it('has the table’s 24 walls, its playing area and its rack, each divided by the radius', () => {
    const walls = tableWalls(table.table, table.rules);
    expect(scene.walls.length).toBe(24);
    scene.walls.forEach((w, i) => {
      expect(w.a.x * R).toBeCloseTo(walls[i]!.a.x, 15);
      expect(w.b.y * R).toBeCloseTo(walls[i]!.b.y, 15);
    });
    expect(scene.table.length).toBe(12);
    // 2.54 m × 1.27 m between the noses is 88.9 × 44.4 radii.
    expect(Math.max(...scene.table.map((p) => p.x)) * 2).toBeCloseTo(2.54 / R, 12);
    expect(Math.max(...scene.table.map((p) => p.y)) * 2).toBeCloseTo(1.27 / R, 12);
    scene.balls.forEach((b, k) => {
      expect(b.radius).toBe(1);
      expect(b.position.x * R).toBeCloseTo(table.balls[k]!.position.x, 15);
      expect(b.position.y * R).toBeCloseTo(table.balls[k]!.position.y, 15);
    });
    expect(scene.balls[0]!.velocity).toEqual({ x: 300, y: 0 });
    expect([scene.wallRestitution, scene.ballRestitution]).toEqual([1, 1]);
  });

  it('labBreakTable gives the table in metres; bad input is refused', () => {
    const t = labBreakTable(scene.balls, { dt: 1 / 240, method: 'substep', substeps: 8 });
    expect(t.rules).toEqual(LAB_TABLE_RULES);
    expect([t.dt, t.method, t.substeps, t.phase, t.shots]).toEqual([
      1 / 240,
      'substep',
      8,
      'rolling',
      1,
    ]);
    expect(t.balls[0]!.velocity.x).toBeCloseTo(300 * R, 13);
    expect(t.balls[5]!.position.x).toBeCloseTo(table.balls[5]!.position.x, 15);
    expect(labBreakTable(buildScene('pool-break', 0).balls).phase).toBe('aiming');
    expect(() => labBreakTable(scene.balls.slice(1))).toThrow(/16 balls/);
  });

  it('the lab’s swept and stepTable under the lab rules move the balls the same way', () => {
    // Both are advanceBalls on the same walls with e = 1; they differ only in scale (radii
    // against metres: one rounding of each start value and of every product). A 300 r/s break
    // amplifies that round-off to about 1e-12 r over a second, so 1e-9 r is a safe bound that a
    // different wall, restitution or rolling would break by many orders of magnitude.
    const sim = METHOD_SPECS.swept.create(scene);
    let t = labBreakTable(scene.balls, { dt: 1 / 120 });
    let worst = 0;
    let contacts = 0;
    for (let k = 0; k < 120; k++) {
      sim.step(1 / 120);
      const r = stepTable(t);
      t = r.state;
      contacts += r.events.filter((e) => e.type === 'contact').length;
      sim.balls().forEach((b, i) => {
        const p = t.balls[i]!.position;
        worst = Math.max(worst, Math.hypot(b.position.x - p.x / R, b.position.y - p.y / R));
      });
    }
    expect(contacts).toBeGreaterThan(20); // the break really happened
    expect(sim.stats().contacts).toBe(contacts);
    expect(worst).toBeLessThan(1e-9);
    expect(t.escapes).toBe(0);
  });
});
