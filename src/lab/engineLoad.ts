/**
 * The engines compiled to WebAssembly (names.ts ON_DEMAND_ENGINES: Rapier, Box2D) are loaded
 * only when a run asks for one of their methods: `loadEngines(methods)` downloads and starts
 * each engine needed, once per thread, and `loadedEngine(id)` hands the started engine to the
 * methods (whose `create` is synchronous). A run that cannot load an engine is not stopped: the
 * failure is returned, and every case of that engine then fails with the reason as its error.
 *
 * How an engine is loaded depends on the host. The defaults are the browser's (the lab's
 * worker: dynamic imports that Vite splits into chunks of their own); Node (the bench, the unit
 * tests) swaps in its own with `useEngineLoaders` (scripts/nodeEngines.ts).
 */
import { LAB_METRES_PER_RADIUS, type EngineAdapter } from '../sim/engines/adapter';
import { onDemandEngineOf, type MethodName, type OnDemandEngine } from './names';

export type EngineLoaders = Record<OnDemandEngine, (scale: number) => Promise<EngineAdapter>>;

let loaders: EngineLoaders = {
  rapier: (scale) => import('../sim/engines/rapier').then((m) => m.loadRapier(scale)),
  box2d: (scale) => import('../sim/engines/box2dWasm').then((m) => m.loadBox2dWasm(scale)),
};

const ENGINE_TITLES: Record<OnDemandEngine, string> = { rapier: 'Rapier', box2d: 'Box2D' };

const loaded = new Map<OnDemandEngine, EngineAdapter>();
const failed = new Map<OnDemandEngine, string>();
const pending = new Map<OnDemandEngine, Promise<void>>();

/** Replaces some of the loaders (for another host); engines already loaded stay. */
export function useEngineLoaders(replacement: Partial<EngineLoaders>): void {
  loaders = { ...loaders, ...replacement };
}

/** The on-demand engines `methods` need, each once, in the order first needed. */
export function enginesFor(methods: readonly MethodName[]): OnDemandEngine[] {
  const out: OnDemandEngine[] = [];
  for (const m of methods) {
    const e = onDemandEngineOf(m);
    if (e !== null && !out.includes(e)) out.push(e);
  }
  return out;
}

/**
 * Loads every on-demand engine that `methods` need (a second call for a loaded engine costs
 * nothing; a failed one is tried again). Resolves with the engines that could not be loaded and
 * why; never rejects.
 */
export async function loadEngines(
  methods: readonly MethodName[],
): Promise<{ engine: OnDemandEngine; message: string }[]> {
  const wanted = enginesFor(methods).filter((e) => !loaded.has(e));
  await Promise.all(
    wanted.map((engine) => {
      let p = pending.get(engine);
      if (p === undefined) {
        p = loaders[engine](LAB_METRES_PER_RADIUS).then(
          (adapter) => {
            loaded.set(engine, adapter);
            failed.delete(engine);
          },
          (err: unknown) => {
            const why = err instanceof Error ? err.message : String(err);
            failed.set(engine, `${ENGINE_TITLES[engine]} could not be loaded: ${why}`);
          },
        );
        p = p.finally(() => pending.delete(engine));
        pending.set(engine, p);
      }
      return p;
    }),
  );
  return wanted
    .filter((e) => failed.has(e))
    .map((engine) => ({ engine, message: failed.get(engine)! }));
}

/** The started engine; an Error saying why when it is not loaded (never loaded, or failed). */
export function loadedEngine(engine: OnDemandEngine): EngineAdapter {
  const adapter = loaded.get(engine);
  if (adapter !== undefined) return adapter;
  throw new Error(
    failed.get(engine) ??
      `${ENGINE_TITLES[engine]} is not loaded: call loadEngines with its methods first`,
  );
}
