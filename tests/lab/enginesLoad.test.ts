/**
 * Loading the engines compiled to WebAssembly on demand (src/lab/engineLoad.ts), hostile cases
 * first: an engine asked for before it is loaded says so; one that cannot load fails its own
 * cases with the reason and leaves every other method's rows whole; a failed engine is tried
 * again on the next run; two runs asking at once load it once.
 */
import { describe, expect, it } from 'vitest';
import { enginesFor, loadEngines, loadedEngine, useEngineLoaders } from '../../src/lab/engineLoad';
import { methodSpec } from '../../src/lab/methods';
import { BUILT_IN_METHODS, METHOD_NAMES, onDemandEngineOf } from '../../src/lab/names';
import { runGrid, QUICK_PLAN } from '../../src/lab/run';
import { buildScene } from '../../src/lab/scenes';
import { loadBox2dNode } from '../../scripts/box2dNode';

describe('which methods need which engine', () => {
  it('maps each wasm method to its engine, and the rest to none', () => {
    expect(enginesFor(['swept', 'box2d-bullet', 'rapier', 'box2d'])).toEqual(['box2d', 'rapier']);
    expect(enginesFor(BUILT_IN_METHODS)).toEqual([]);
    expect(METHOD_NAMES.filter((m) => onDemandEngineOf(m) !== null)).toEqual([
      'rapier',
      'rapier-ccd',
      'box2d',
      'box2d-bullet',
    ]);
  });
});

describe('an engine that is not loaded, or cannot be', () => {
  it('refuses to make a world before it is loaded, naming the engine', () => {
    expect(() => loadedEngine('rapier')).toThrow(/Rapier is not loaded/);
    expect(() => methodSpec('rapier-ccd').create(buildScene('pong', 30))).toThrow(
      /Rapier is not loaded/,
    );
  });

  it('fails only its own cases, with the reason, and is tried again next time', async () => {
    let calls = 0;
    useEngineLoaders({
      box2d: () => {
        calls++;
        return Promise.reject(new Error('the chunk did not download'));
      },
    });
    const failures = await loadEngines(['swept', 'box2d']);
    expect(failures).toEqual([
      { engine: 'box2d', message: 'Box2D could not be loaded: the chunk did not download' },
    ]);
    const plan = {
      ...QUICK_PLAN,
      scenes: ['pong'] as const,
      speeds: [30],
      methods: ['swept', 'box2d'] as const,
      repeats: 1,
      minRepeatMs: 0,
    };
    const { rows } = await runGrid(plan, { now: () => 0 });
    expect(rows.map((r) => [r.method, r.failure])).toEqual([
      ['swept', 'fine'],
      ['box2d', 'error'],
    ]);
    expect(rows[1]!.error).toBe('Box2D could not be loaded: the chunk did not download');
    expect(calls).toBe(2); // runGrid asked again

    useEngineLoaders({ box2d: loadBox2dNode });
    expect(await loadEngines(['box2d'])).toEqual([]);
    expect(loadedEngine('box2d').id).toBe('box2d');
  });

  it('loads an engine once when two runs ask for it at the same time', async () => {
    let calls = 0;
    const { loadRapier } = await import('../../src/sim/engines/rapier');
    useEngineLoaders({
      rapier: (scale) => {
        calls++;
        return loadRapier(scale);
      },
    });
    const [a, b] = await Promise.all([loadEngines(['rapier']), loadEngines(['rapier-ccd'])]);
    expect([a, b, calls]).toEqual([[], [], 1]);
    expect(await loadEngines(['rapier'])).toEqual([]);
    expect(calls).toBe(1);
  });
});
