/**
 * The worksheet scene's view-model for one frame: the overlay (normal, distances, the bounce's
 * vectors) and the colliding walls are derived once from the state and the student's hooks, and
 * the canvas, the inset, the side panel, the live description and the hook's snapshot all read
 * them from here.
 */
import type { Vec2 } from '../../physics';
import {
  type WorksheetHooks,
  type WorksheetState,
  collidingWalls,
  worksheetOverlay,
} from '../../sim/worksheet';
import { fmt, fmtVec } from '../../render/overlays/draw';
import {
  drawBounceInset,
  drawWorksheet,
  worksheetBounceData,
} from '../../render/pool/worksheetRender';
import { type WorksheetSnapshot, worksheetSnapshotOf } from '../snapshots/worksheet';
import {
  type DrawInputs,
  MARK_LABELS,
  type SceneFrame,
  type SideRow,
  type Status,
  methodName,
} from './controller';
import { describeWorksheet } from './describe';
import type { History } from './history';

/** Scene seconds a contact mark stays on the worksheet. */
export const MARK_LIFE = 2;

export type WorksheetSceneFrame = SceneFrame & {
  snapshot(): WorksheetSnapshot;
  drawInset: NonNullable<SceneFrame['drawInset']>;
};

export type WorksheetSceneFrameParts = Readonly<{
  state: WorksheetState;
  paused: boolean;
  hooks: WorksheetHooks | undefined;
  /** While true the side panel hides n and |vf| (the guide's "predict, then reveal"). */
  concealed: boolean;
  history: History;
}>;

export function worksheetSceneFrame(parts: WorksheetSceneFrameParts): WorksheetSceneFrame {
  const { state, history } = parts;
  const derived = {
    overlay: worksheetOverlay(state, parts.hooks),
    collidingWalls: collidingWalls(state, parts.hooks),
  };
  const snapshot = worksheetSnapshotOf(state, parts.paused, derived);
  return {
    status: worksheetStatus(snapshot.colliding),
    rows: worksheetRows(snapshot, parts.concealed),
    methodName: methodName(state),
    snapshot: () => snapshot,
    describe: () => describeWorksheet(snapshot),
    draw(f: DrawInputs) {
      drawWorksheet(f.ctx, {
        view: f.view,
        size: f.size,
        table: state.table,
        ball: state.ball,
        wall: state.wall,
        walls: state.walls,
        colliding: snapshot.colliding,
        overlay: derived.overlay,
        lastBounceCenter: state.lastBounce?.center ?? null,
        trails: [...history.trails.values()],
        contacts: history.fading(state.time, MARK_LIFE),
        capsule: state.lastSweep,
        cue: f.cue,
        hoverHandle: f.hover?.kind === 'handle' ? f.hover.end : null,
        dragging: f.dragging ? (f.dragging.kind === 'ball' ? 'ball' : f.dragging.end) : null,
        layers: f.layers,
        font: f.font,
        mark: f.mark
          ? { at: f.mark.at, text: MARK_LABELS[f.mark.kind], radius: state.ball.radius }
          : null,
      });
    },
    drawInset(ctx, size, layers) {
      const bounce = worksheetBounceData({
        overlay: derived.overlay,
        lastBounceCenter: state.lastBounce?.center ?? null,
        layers,
        table: state.table,
      });
      drawBounceInset(ctx, size, bounce, size.width >= 460 ? 18 : 15);
      return bounce !== null;
    },
  };
}

function worksheetStatus(colliding: boolean): Status {
  return colliding
    ? { text: 'collision detected', kind: 'hit' }
    : { text: 'no collision', kind: 'ok' };
}

/** The side panel's numbers: the worksheet's quantities, as the student computes them. */
function worksheetRows(s: WorksheetSnapshot, concealed: boolean): SideRow[] {
  const o = s.overlay;
  const speed = (v: Vec2 | null) => (v ? fmt(Math.hypot(v.x, v.y)) : '—');
  const nd = o.normalDistance;
  const lineHit = nd !== null && Math.abs(nd) <= o.radius;
  return [
    { name: 'wallVec = b − a', value: fmtVec(o.wallVec) },
    { name: 'wall centre', value: fmtVec(o.wallCentre) },
    {
      name: 'normalVec n',
      value: concealed ? '? (predict it)' : o.normal ? fmtVec(o.normal, 3) : '—',
      tone: 'normal',
    },
    {
      name: 'distance to segment',
      value: `${fmt(o.distance)} ${o.distance <= o.radius ? '≤' : '>'} r ${fmt(o.radius)}`,
      ...(s.colliding ? { tone: 'hit' as const } : {}),
    },
    {
      // The distance from the line is its size: on the far side n·(p − centre) is negative.
      name: '|n·(p − centre)|',
      value: nd === null ? '—' : `${fmt(Math.abs(nd))} ${lineHit ? '≤' : '>'} r`,
      ...(lineHit ? { tone: 'hit' as const } : {}),
    },
    {
      name: '|vi| → |vf|',
      value: concealed ? `${speed(s.ball.velocity)} → ?` : `${speed(o.vi)} → ${speed(o.vf)}`,
    },
    { name: 'method · dt', value: `${methodName(s)} · ${fmt(s.dt, 4)} s` },
  ];
}
