/**
 * The lab's on-demand engines for Node (the bench, the unit tests): Rapier as in the browser (its
 * compat build inlines the wasm), Box2D through scripts/box2dNode.ts. Call once before
 * loadEngines.
 */
import { useEngineLoaders } from '../src/lab/engineLoad';
import { loadBox2dNode } from './box2dNode';

export function useNodeEngines(): void {
  useEngineLoaders({ box2d: loadBox2dNode });
}
