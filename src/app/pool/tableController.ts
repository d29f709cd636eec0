/** The full pool table behind the SceneController interface. */
import type { Method, Vec2 } from '../../physics';
import { aimPreview } from '../../sim/pool';
import { POOL_MODEL, POOL_PHYSICS } from '../../sim/pool';
import {
  type TableState,
  DEFAULT_TABLE_RULES,
  LAB_TABLE_RULES,
  applyPoolAction,
  isSettled,
  kineticEnergy,
  rackBreak,
  sameRules,
  stepTable,
} from '../../sim/pool';
import { poolEventSound } from '../../audio';
import type { View } from '../../render/canvas';
import { fmt } from '../../render/overlays/draw';
import { drawTable } from '../../render/pool/tableRender';
import { encodeTableUrl } from '../poolUrl';
import { poolSnapshot } from '../snapshots/pool';
import { describeTable } from './describe';
import { type DrawInputs, MARK_LABELS, type SceneController, type SideRow } from './controller';
import type { Target } from './gestures';
import { History, recordPoolEvents } from './history';
import type { ControllerDeps } from './worksheetController';

const BALL_SLOP_PX = 6;

export type TableController = SceneController & { readonly state: TableState };

export function createTableController(initial: TableState, deps: ControllerDeps): TableController {
  let state = initial;
  /** The table at the last shot (or drag, or load): a running link replays from here. */
  let atShot = initial;
  let refused: { at: Vec2; reason: string } | null = null;
  let dragId: number | null = null;
  const history = new History({ ...deps.limits, marks: deps.limits.marks * 2 });
  const hx = () => state.table.dimensions.length / 2;
  const hy = () => state.table.dimensions.width / 2;

  const events = (result: {
    state: TableState;
    events: Parameters<typeof recordPoolEvents>[1];
  }): void => {
    state = result.state;
    deps.play(
      result.events.map((e) => poolEventSound(e, { minX: -hx(), maxX: hx(), refSpeed: 6 })),
    );
    const names = {
      pocket: (i: number) => state.table.pockets[i]?.name ?? 'pocket',
      method: state.method,
    };
    for (const reason of recordPoolEvents(history, result.events, names)) deps.notify(reason);
  };

  const c: TableController = {
    scene: 'pool',
    get dt() {
      return state.dt;
    },
    history,
    model: POOL_MODEL,
    cue: { speedPerUnit: 14, maxSpeed: POOL_PHYSICS.maxCueSpeed },
    markLife: 0.6,
    get state() {
      return state;
    },
    world() {
      const m = 0.17;
      return {
        min: { x: -hx() - m, y: -hy() - m - 0.12 },
        max: { x: hx() + m, y: hy() + m + 0.04 },
      };
    },
    radius: () => state.table.dimensions.ballRadius,
    lastContact: () => history.marks[history.marks.length - 1]?.point ?? null,
    step(dt) {
      const wasRolling = state.phase === 'rolling';
      events(stepTable(state, dt));
      for (const b of state.balls) {
        if (!b.pocketed && (b.velocity.x !== 0 || b.velocity.y !== 0))
          history.trail(b.id, b.position);
      }
      if (wasRolling && state.phase !== 'rolling') atShot = state;
    },
    hitTest(p: Vec2, view: View) {
      const slop = view.toWorldLength(BALL_SLOP_PX);
      let best: { target: Target; origin: Vec2 } | null = null;
      let bestD = Infinity;
      for (const b of state.balls) {
        if (b.pocketed) continue;
        const d = Math.hypot(b.position.x - p.x, b.position.y - p.y);
        if (d <= b.radius + slop && d < bestD) {
          best = { target: { kind: 'ball', id: b.id }, origin: b.position };
          bestD = d;
        }
      }
      return best;
    },
    drag(target: Target, to: Vec2) {
      if (target.kind !== 'ball') return;
      dragId = target.id;
      const r = applyPoolAction(state, { type: 'placeBall', id: target.id, to });
      const no = r.events.find((e) => e.type === 'refused');
      refused = no && no.type === 'refused' ? { at: to, reason: no.reason } : null;
      state = r.state;
      history.trails.delete(target.id);
      atShot = state;
    },
    endDrag() {
      refused = null;
      dragId = null;
    },
    cueBall() {
      const cue = state.balls.find((b) => b.id === 0);
      return cue && !cue.pocketed ? cue.position : null;
    },
    cueProblem() {
      if (state.phase === 'rolling') return 'Wait until the balls stop, then shoot.';
      return c.cueBall() ? null : 'The cue ball is not on the table.';
    },
    shoot(velocity) {
      const before = state;
      events(applyPoolAction(state, { type: 'shoot', velocity }));
      if (state.shots !== before.shots) atShot = before;
    },
    method: () => ({ method: state.method, substeps: state.substeps }),
    setMethod(method: Method, substeps: number) {
      state = applyPoolAction(state, { type: 'setMethod', method, substeps }).state;
      atShot = { ...atShot, method: state.method, substeps: state.substeps };
      history.write(`method → ${method}${method === 'substep' ? ` × ${substeps}` : ''}`);
    },
    reset() {
      state = applyPoolAction(state, { type: 'rerack' }).state;
      atShot = state;
      history.clear();
      history.write('re-racked');
    },
    snapshot: (paused) => poolSnapshot(state, paused),
    describe: (paused) => describeTable(poolSnapshot(state, paused)),
    url(paused) {
      // Paused: this exact moment. Running: the table at the last shot, which replays the same.
      return paused
        ? encodeTableUrl(state, { paused: true })
        : encodeTableUrl(atShot, { paused: false });
    },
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
        contacts: history.fading(state.time, c.markLife),
        capsules: state.lastSweeps,
        aim,
        cue: f.cue,
        dragId,
        refused,
        message:
          state.phase === 'ballInHand'
            ? 'Ball in hand: drag the cue ball to a free spot'
            : isSettled(state) && state.potted === 15
              ? 'Table cleared!'
              : null,
        layers: {
          trails: f.layers.trails,
          contacts: f.layers.contacts,
          capsule: f.layers.capsule,
          aim: f.layers.aim,
        },
        font: f.font,
        mark: f.mark ? { at: f.mark.at, text: MARK_LABELS[f.mark.kind], radius: c.radius() } : null,
      });
    },
    status() {
      if (state.phase === 'ballInHand')
        return { text: 'Scratch: ball in hand — drag the cue ball, then shoot', kind: 'info' };
      if (state.phase === 'rolling') return { text: 'Balls rolling…', kind: 'info' };
      if (state.potted === 15) return { text: 'Table cleared! Re-rack to play again', kind: 'ok' };
      return { text: 'Your shot: press, pull back, release', kind: 'ok' };
    },
    sideRows(): SideRow[] {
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
        {
          name: 'method',
          value: state.method === 'substep' ? `substep × ${state.substeps}` : state.method,
        },
        { name: 'time', value: `${fmt(state.time, 2)} s · dt ${fmt(state.dt, 4)}` },
        ...rulesRow(state),
      ];
    },
    sideNote: null,
    ariaLabel:
      'Pool table. Drag a ball to move it; press elsewhere and pull back from the cue ball to shoot.',
    help: [
      'Press on the cloth and pull away from the cue ball to aim (the ghost ball shows the first contact); release to shoot; ',
      { kbd: 'Esc' },
      ' or a second button cancels. Drag any ball to move it. Not modelled: spin, throw, jumps — see Model.',
    ],
  };
  return c;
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

/** A fresh rack for the page. */
export function freshTable(
  options: Readonly<{ method: Method; substeps: number; dt: number }>,
): TableState {
  return rackBreak(options);
}
