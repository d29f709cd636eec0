/**
 * A table state or a ball with some fields changed, written out field by field in the type's
 * order (types.ts), as rackBreak and stepTable write theirs: so every TableState and every
 * PoolBall src/sim/pool makes has one shape. V8 gives an object the shape (its "map") of how it
 * was built, and a spread ({ ...state, phase }) builds another shape than a literal with the same
 * fields; code compiled for the shapes it has seen is thrown away (deoptimized) and compiled
 * again when another one comes. On 100 played breaks the settled states and the potted balls,
 * made by spreads, did that to isSettled and stepTable 13 times (scripts/benchPoolBreak.ts
 * reports the breaks; docs/lab.md, "The pool break as a game plays it").
 */
import type { PoolBall, TableState } from './types';

/** `state` with `changes` (a field absent from `changes` is kept). */
export function withState(state: TableState, changes: Partial<TableState>): TableState {
  const c = changes;
  return {
    table: c.table ?? state.table,
    rules: c.rules ?? state.rules,
    balls: c.balls ?? state.balls,
    method: c.method ?? state.method,
    substeps: c.substeps ?? state.substeps,
    dt: c.dt ?? state.dt,
    time: c.time ?? state.time,
    steps: c.steps ?? state.steps,
    shots: c.shots ?? state.shots,
    potted: c.potted ?? state.potted,
    racks: c.racks ?? state.racks,
    escapes: c.escapes ?? state.escapes,
    cappedSteps: c.cappedSteps ?? state.cappedSteps,
    lostTime: c.lostTime ?? state.lostTime,
    phase: c.phase ?? state.phase,
    lastSweeps: c.lastSweeps ?? state.lastSweeps,
  };
}

/** Ball `b` with `changes` (a field absent from `changes` is kept; `pocket` may become null). */
export function withBall(b: PoolBall, changes: Partial<PoolBall>): PoolBall {
  const c = changes;
  return {
    id: c.id ?? b.id,
    position: c.position ?? b.position,
    velocity: c.velocity ?? b.velocity,
    radius: c.radius ?? b.radius,
    pocketed: c.pocketed ?? b.pocketed,
    pocket: c.pocket === undefined ? b.pocket : c.pocket,
    escaped: c.escaped ?? b.escaped,
  };
}
