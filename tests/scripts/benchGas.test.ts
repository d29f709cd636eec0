/**
 * The gas table's bench (scripts/benchGas.ts) on a tiny gas, and the gas at the area
 * fractions: every method is run `repeats` times with min ≤ median, Ricochet's world is exact
 * (no overlap, no drift) where the engines overlap, the tables name the load and the ratios,
 * and the dense gas starts with no two discs overlapping.
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { pairClearance } from '../../src/lab/auto';
import { loadEngines } from '../../src/lab/engineLoad';
import { gasScene, GAS_AREA_FRACTION } from '../../src/lab/scaling';
import { gasTables, runGas } from '../../scripts/benchGas';
import { parseBenchArgs } from '../../scripts/benchArgs';
import { useNodeEngines } from '../../scripts/nodeEngines';

beforeAll(async () => {
  useNodeEngines();
  expect(await loadEngines(['box2d', 'rapier'])).toEqual([]);
});

describe('gasScene at an area fraction', () => {
  it.each([
    [100, 0.3],
    [1000, 0.6],
    [3000, 0.6],
    [10000, 0.6],
  ])('n = %i at %f: the fraction asked for, no overlap, every disc inside', (n, f) => {
    const s = gasScene(n, 1, f);
    const side = s.walls[1]!.a.x * 2;
    expect((n * Math.PI) / side ** 2).toBeCloseTo(f, 12);
    expect(pairClearance(s.balls)).toBeGreaterThan(0);
    for (const b of s.balls) {
      expect(Math.abs(b.position.x) + 1).toBeLessThan(side / 2);
      expect(Math.abs(b.position.y) + 1).toBeLessThan(side / 2);
    }
    expect(s.models).toContain(`${f * 100} % area fraction`);
  });

  it('keeps the default gas the same (the world hashes are pinned on it)', () => {
    expect(gasScene(100, 1)).toEqual(gasScene(100, 1, GAS_AREA_FRACTION));
    expect(gasScene(100, 1).title).toBe('Gas of 100');
  });

  it('refuses a fraction the lattice cannot hold, or none', () => {
    expect(() => gasScene(100, 1, 0.85)).toThrow(/no room/);
    // 37 discs fill 37 of a 7 × 7 lattice's 49 cells: at 0.6 its pitch is 1.99 r, under 2 r.
    expect(() => gasScene(37, 1, 0.6)).toThrow(/no room for 37 discs.*pitch 1\.988 r/);
    expect(() => gasScene(100, 1, 0)).toThrow(RangeError);
    expect(() => gasScene(100, 1, NaN)).toThrow(RangeError);
  });
});

describe('runGas', () => {
  const report = () =>
    runGas({
      cases: [{ n: 16, fraction: 0.3 }],
      methods: ['swept', 'box2d', 'rapier'],
      repeats: 2,
      warmup: 0.1,
      seconds: 0.5,
      seed: 1,
    });

  it('times every method every repeat, and says what each gets wrong', () => {
    const r = report();
    expect(r.rows.map((x) => x.method)).toEqual(['swept', 'box2d', 'rapier']);
    for (const row of r.rows) {
      expect(row.costs).toHaveLength(2);
      expect(row.min).toBeLessThanOrEqual(row.median);
      expect(row.error).toBeUndefined();
    }
    const [ours, box2d, rapier] = r.rows;
    expect(ours!.overlap).toBeLessThanOrEqual(0);
    expect(ours!.drift).toBeLessThan(1e-13);
    expect(ours!.contacts).toBeGreaterThan(0);
    expect(box2d!.overlap).toBeGreaterThan(0);
    expect(rapier!.overlap).toBeGreaterThan(0);
  });

  it('prints the ratios against Ricochet and the load, ready for docs/lab.md', () => {
    const text = gasTables(report());
    expect(text).toMatch(/load average [\d.]+, [\d.]+, [\d.]+ before/);
    expect(text).toContain('| gas | Ricochet world | box2d-wasm | Rapier |');
    expect(text).toMatch(/\| n = 16, area 0\.3 \| [\d.e-]+ \([\d.e-]+\) \| [\d.e-]+× · /);
    expect(text).toContain('| n = 16, area 0.3 | box2d-wasm |');
  });

  it('adds an --against checkout as a column, and says bytes per contact', async () => {
    // Our own methods.ts loaded as the other checkout: the same contacts, the same core.
    const against = await import('../../src/lab/methods');
    const r = runGas({
      cases: [{ n: 100, fraction: 0.3 }],
      methods: ['swept'],
      against,
      repeats: 1,
      warmup: 0.1,
      seconds: 0.5,
      seed: 1,
    });
    expect(r.rows.map((x) => x.label)).toEqual(['Ricochet world', 'swept (--against)']);
    expect(r.rows[1]!.contacts).toBe(r.rows[0]!.contacts);
    for (const row of r.rows) {
      expect(row.bytesPerContact).toBeGreaterThan(0);
      expect(Number.isFinite(row.bytesPerContact)).toBe(true);
    }
    const text = gasTables(r);
    expect(text).toContain('| gas | Ricochet world | swept (--against) |');
    expect(text).toContain('bytes per contact |');
    expect(parseBenchArgs(['--gas', '--against', 'x.ts']).against).toBe('x.ts');
  });

  it('reports a method that throws as an error row, and runs the rest', () => {
    const r = runGas({
      cases: [{ n: 16, fraction: 0.3 }],
      methods: ['swept', 'verlet' as never],
      repeats: 1,
      warmup: 0,
      seconds: 0.1,
      seed: 1,
    });
    expect(r.rows[0]!.error).toBeUndefined();
    expect(r.rows[1]!.error).toMatch(/unknown method "verlet"/);
    expect(gasTables(r)).toContain('error');
  });
});

describe('--gas on the command line', () => {
  it('takes sizes, fractions, methods, repeats, warm-up and timed seconds', () => {
    const a = parseBenchArgs([
      '--gas',
      '--ns',
      '100,300',
      '--fractions',
      '0.3,0.6',
      '--methods',
      'swept,box2d',
      '--repeats',
      '5',
      '--warmup',
      '0.25',
      '--seconds',
      '1',
    ]);
    expect([a.gas, a.ns, a.fractions, a.methods, a.repeats, a.warmup, a.seconds]).toEqual([
      true,
      [100, 300],
      [0.3, 0.6],
      ['swept', 'box2d'],
      5,
      0.25,
      1,
    ]);
  });

  it('refuses what it cannot run', () => {
    expect(() => parseBenchArgs(['--gas', '--fractions', '0.9'])).toThrow(/--fractions/);
    expect(() => parseBenchArgs(['--gas', '--seconds', '0'])).toThrow(/--seconds/);
    expect(() => parseBenchArgs(['--gas', '--warmup', '-1'])).toThrow(/--warmup/);
    expect(() => parseBenchArgs(['--fractions', '0.3'])).toThrow(/go with --gas/);
    expect(() => parseBenchArgs(['--gas', '--world'])).toThrow(/one at a time/);
    expect(() => parseBenchArgs(['--gas', '--methods', 'box3d'])).toThrow(/unknown method/);
  });
});
