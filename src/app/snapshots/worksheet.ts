/**
 * The JSON snapshot `window.ricochet.state()` returns for the worksheet scene (the hook is the
 * app's, docs/hook.md): world units, plain data. The page builds it
 * from the frame's view-model (src/app/pool/worksheetSceneFrame.ts), which derived the overlay and
 * the colliding walls once; `worksheetSnapshot` derives them itself, for callers with no frame.
 */
import {
  type WorksheetHooks,
  type WorksheetOverlay,
  type WorksheetState,
  collidingWalls,
  worksheetOverlay,
} from '../../sim/worksheet';

/** What the snapshot needs derived from the state and the student's hooks. */
export type WorksheetDerived = Readonly<{
  overlay: WorksheetOverlay;
  collidingWalls: readonly number[];
}>;

export function worksheetSnapshotOf(
  state: WorksheetState,
  paused: boolean,
  derived: WorksheetDerived,
) {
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
    colliding: derived.collidingWalls.length > 0,
    collidingWalls: derived.collidingWalls,
    overlay: derived.overlay,
    lastBounce: state.lastBounce,
    lastSweep: state.lastSweep,
  };
}

export function worksheetSnapshot(state: WorksheetState, paused: boolean, hooks?: WorksheetHooks) {
  return worksheetSnapshotOf(state, paused, {
    overlay: worksheetOverlay(state, hooks),
    collidingWalls: collidingWalls(state, hooks),
  });
}

export type WorksheetSnapshot = ReturnType<typeof worksheetSnapshotOf>;
