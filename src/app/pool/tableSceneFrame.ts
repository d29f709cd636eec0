/**
 * The full table's view-model for one frame: status, numbers, snapshot and picture, derived
 * from one state and read by the canvas, the side panel, the live description and the hook.
 */
import type { Vec2 } from '../../physics';
import {
  type TableState,
  DEFAULT_TABLE_RULES,
  LAB_TABLE_RULES,
  aimPreview,
  kineticEnergy,
  sameRules,
} from '../../sim/pool';
import { fmt } from '../../render/overlays/draw';
import { drawTable } from '../../render/pool/tableRender';
import { type PoolSnapshot, poolSnapshot } from '../snapshots/pool';
import {
  type DrawInputs,
  MARK_LABELS,
  type SceneFrame,
  type SideRow,
  type Status,
  methodName,
} from './controller';
import { describeTable } from './describe';
import type { History } from './history';

/** Scene seconds a contact mark stays on the table. */
export const MARK_LIFE = 0.6;

export type TableSceneFrame = SceneFrame & { snapshot(): PoolSnapshot };

export type TableSceneFrameParts = Readonly<{
  state: TableState;
  paused: boolean;
  history: History;
  /** The ball being dragged, and a refused place shown while dragging. */
  dragId: number | null;
  refused: { at: Vec2; reason: string } | null;
}>;

export function tableSceneFrame(parts: TableSceneFrameParts): TableSceneFrame {
  const { state, history } = parts;
  const snapshot = poolSnapshot(state, parts.paused);
  return {
    status: tableStatus(state),
    rows: tableRows(state),
    methodName: methodName(state),
    snapshot: () => snapshot,
    describe: () => describeTable(snapshot),
    draw(f: DrawInputs) {
      const cueBall = state.balls.find((b) => b.id === 0);
      let aim = null;
      if (f.layers.aim && state.phase !== 'rolling' && cueBall && !cueBall.pocketed && f.cue) {
        const dir = f.cue.direction;
        if (dir.x !== 0 || dir.y !== 0) aim = aimPreview(state, dir);
      }
      drawTable(f.ctx, {
        view: f.view,
        size: f.size,
        table: state.table,
        pockets: state.rules.pockets,
        balls: state.balls,
        trails: [...history.trails.values()],
        contacts: history.fading(state.time, MARK_LIFE),
        capsules: state.lastSweeps,
        aim,
        cue: f.cue,
        dragId: parts.dragId,
        refused: parts.refused,
        message:
          state.phase === 'ballInHand'
            ? 'Ball in hand: drag the cue ball to a free spot'
            : snapshot.settled && state.potted === 15
              ? 'Table cleared!'
              : null,
        layers: {
          trails: f.layers.trails,
          contacts: f.layers.contacts,
          capsule: f.layers.capsule,
          aim: f.layers.aim,
        },
        font: f.font,
        mark: f.mark
          ? {
              at: f.mark.at,
              text: MARK_LABELS[f.mark.kind],
              radius: state.table.dimensions.ballRadius,
            }
          : null,
      });
    },
  };
}

function tableStatus(state: TableState): Status {
  if (state.phase === 'ballInHand')
    return { text: 'Scratch: ball in hand — drag the cue ball, then shoot', kind: 'info' };
  if (state.phase === 'rolling') return { text: 'Balls rolling…', kind: 'info' };
  if (state.potted === 15) return { text: 'Table cleared! Re-rack to play again', kind: 'ok' };
  return { text: 'Your shot: press, pull back, release', kind: 'ok' };
}

function tableRows(state: TableState): SideRow[] {
  const moving = state.balls.filter(
    (b) => !b.pocketed && (b.velocity.x !== 0 || b.velocity.y !== 0),
  ).length;
  return [
    { name: 'shots', value: String(state.shots) },
    { name: 'potted', value: `${state.potted} / 15` },
    {
      name: 'escapes',
      value: String(state.escapes),
      ...(state.escapes > 0 ? { tone: 'hit' as const } : {}),
    },
    { name: 'moving balls', value: String(moving) },
    { name: 'kinetic energy', value: `${fmt(kineticEnergy(state), 3)} J/kg` },
    { name: 'method', value: methodName(state) },
    { name: 'time', value: `${fmt(state.time, 2)} s · dt ${fmt(state.dt, 4)}` },
    ...rulesRow(state),
  ];
}

/** A side-panel row saying the table runs other rules than its own (a lab case), or none. */
function rulesRow(state: TableState): SideRow[] {
  const r = state.rules;
  if (sameRules(r, DEFAULT_TABLE_RULES)) return [];
  // Short: the panel's values do not wrap (the Model panel explains the rules in full).
  const value = sameRules(r, LAB_TABLE_RULES)
    ? 'lab: e = 1, no friction'
    : `e ${r.ballRestitution}/${r.cushionRestitution}${r.rolling ? '' : ', no friction'}${r.pockets ? '' : ', closed'}`;
  return [{ name: 'rules', value }];
}
