/**
 * Shared test helpers: the `toBeVec(x, y)` matcher with one shared epsilon (after gl-matrix's
 * tests), and `checkProperty`, which runs a fast-check property with a fixed seed and prints the
 * seed (and the shrunk counterexample) on failure so any failure can be replayed.
 */
import fc from 'fast-check';
import { expect } from 'vitest';

/** The shared tolerance for vector comparisons. */
export const EPSILON = 1e-9;

/** The fixed seed for property tests; override with RICOCHET_SEED=… to explore. */
export const SEED = Number(process.env.RICOCHET_SEED ?? 20261213);

expect.extend({
  toBeVec(received: unknown, x: number, y: number, epsilon = EPSILON) {
    const v = received as { x?: unknown; y?: unknown } | null;
    const ok =
      v !== null &&
      typeof v === 'object' &&
      typeof v.x === 'number' &&
      typeof v.y === 'number' &&
      Math.abs(v.x - x) <= epsilon &&
      Math.abs(v.y - y) <= epsilon;
    return {
      pass: ok,
      message: () =>
        `expected ${this.utils.printReceived(received)} ${ok ? 'not ' : ''}to be the vector (${x}, ${y}) within ${epsilon}`,
    };
  },
});

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any -- must match vitest's declaration
  interface Matchers<T = any> {
    toBeVec(x: number, y: number, epsilon?: number): T;
  }
}

/** Runs a property with the fixed seed; on failure the error names the seed and the counterexample. */
export function checkProperty<Ts extends [unknown, ...unknown[]]>(
  property: fc.IProperty<Ts>,
  numRuns = 500,
): void {
  const details = fc.check(property, { seed: SEED, numRuns });
  if (details.failed) {
    throw new Error(
      `property failed with seed ${SEED} (replay: RICOCHET_SEED=${SEED}, path ${details.counterexamplePath})\n` +
        fc.defaultReportMessage(details) +
        (details.errorInstance instanceof Error
          ? `\nCaused by: ${details.errorInstance.message}`
          : ''),
    );
  }
}
