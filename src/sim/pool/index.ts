/**
 * The pool table's public API (pages, render, audio, the lab and tests import from here):
 * - types.ts: the state, events and actions;
 * - rack.ts: rackBreak and the table's limits;
 * - rules.ts: TableRules (rolling, pockets, restitutions), the default and the lab's;
 * - step.ts: stepTable, on src/physics's advanceBalls, with pockets and rolling;
 * - actions.ts: applyPoolAction, placementProblem;
 * - diagnostics.ts: isSettled, maxOverlap, kineticEnergy;
 * - table.ts, aim.ts, model.ts: the geometry, the ghost-ball aim line and the model declaration.
 * (window.ricochet's snapshot of a table lives with the app: src/app/snapshots/pool.ts.)
 */
export type {
  PoolAction,
  PoolBall,
  PoolContact,
  PoolEvent,
  PoolPhase,
  PoolResult,
  RackOptions,
  TableState,
  TableStepOptions,
} from './types';
export { DEFAULT_TABLE_DT, MAX_TABLE_SPEED, rackBreak } from './rack';
export {
  type TableRules,
  DEFAULT_TABLE_RULES,
  LAB_TABLE_RULES,
  checkRules,
  sameRules,
  tableWalls,
} from './rules';
export { stepTable } from './step';
export { applyPoolAction, placementProblem } from './actions';
export { isSettled, kineticEnergy, maxOverlap } from './diagnostics';
export { type AimPreview, aimPreview } from './aim';
export { POOL_MODEL, POOL_PHYSICS } from './model';
export {
  type AreaEdge,
  type Pocket,
  type TableDimensions,
  type TableGeometry,
  DEFAULT_DIMENSIONS,
  buildTable,
  exitEdge,
  insideArea,
} from './table';
