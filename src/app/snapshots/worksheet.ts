/**
 * The JSON snapshot `window.ricochet.state()` returns for the worksheet scene (the hook is the
 * app's, docs/architecture.md "window.ricochet"): world units, plain data.
 */
import {
  type WorksheetHooks,
  type WorksheetState,
  collidingWalls,
  worksheetOverlay,
} from '../../sim/worksheet';

export function worksheetSnapshot(state: WorksheetState, paused: boolean, hooks?: WorksheetHooks) {
  const touching = collidingWalls(state, hooks);
  return {
    scene: 'worksheet' as const,
    paused,
    time: state.time,
    steps: state.steps,
    shots: state.shots,
    method: state.method,
    substeps: state.substeps,
    dt: state.dt,
    ball: state.ball,
    wall: state.wall,
    walls: state.walls,
    table: state.table,
    colliding: touching.length > 0,
    collidingWalls: touching,
    overlay: worksheetOverlay(state, hooks),
    lastBounce: state.lastBounce,
    lastSweep: state.lastSweep,
  };
}

export type WorksheetSnapshot = ReturnType<typeof worksheetSnapshot>;
