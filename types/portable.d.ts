/**
 * The few runtime globals that exist alike in browsers, Web Workers and Node, declared for the
 * layers that are type-checked with neither DOM nor Node types (tsconfig.core.json: physics, sim,
 * lab, student). Only what those layers use, with the shape all three runtimes share.
 */
interface AbortSignal {
  readonly aborted: boolean;
}

/** Deep copy of plain data (HTML structured clone; browsers, workers and Node ≥ 17). */
declare function structuredClone<T>(value: T): T;
