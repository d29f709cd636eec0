/**
 * The JSON snapshot `window.ricochet.state()` returns for the pool table (the hook's shape is
 * the app's, docs/hook.md; the rules stay in src/sim/pool).
 */
import { type TableState, isSettled } from '../../sim/pool';

/** The table as plain JSON: phase, counters, method, balls, walls, pockets and table size. */
export function poolSnapshot(state: TableState, paused: boolean) {
  return {
    scene: 'pool' as const,
    paused,
    phase: state.phase,
    time: state.time,
    steps: state.steps,
    shots: state.shots,
    potted: state.potted,
    racks: state.racks,
    escapes: state.escapes,
    cappedSteps: state.cappedSteps,
    lostTime: state.lostTime,
    method: state.method,
    substeps: state.substeps,
    dt: state.dt,
    rules: state.rules,
    settled: isSettled(state),
    balls: state.balls,
    walls: state.table.cushions,
    pockets: state.table.pockets.map((p) => ({
      index: p.index,
      name: p.name,
      mouth: p.mouth,
      center: p.center,
    })),
    table: { length: state.table.dimensions.length, width: state.table.dimensions.width },
  };
}

export type PoolSnapshot = ReturnType<typeof poolSnapshot>;
