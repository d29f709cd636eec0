/** The full pool table behind the SceneController interface. */
import type { Method, Vec2 } from '../../physics';
import {
  type TableState,
  POOL_MODEL,
  POOL_PHYSICS,
  applyPoolAction,
  isSettled,
  stepTable,
} from '../../sim/pool';
import { poolEventSound } from '../../audio';
import type { View } from '../../render/canvas';
import { encodeTableUrl } from '../poolUrl';
import { type ControllerDeps, type SceneController, methodName } from './controller';
import type { Target } from './gestures';
import { History, recordPoolEvents } from './history';
import { TABLE_TEXT } from './sceneText';
import { MARK_LIFE, type TableSceneFrame, tableSceneFrame } from './tableSceneFrame';

const BALL_SLOP_PX = 6;

export type TableController = SceneController & {
  readonly state: TableState;
  frame(paused: boolean): TableSceneFrame;
};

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
    text: TABLE_TEXT,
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
    atRest: () =>
      state.phase !== 'rolling' && isSettled(state) && history.faded(state.time, MARK_LIFE),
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
      history.write(`method → ${methodName({ method, substeps })}`);
    },
    reset() {
      state = applyPoolAction(state, { type: 'rerack' }).state;
      atShot = state;
      history.clear();
      history.write('re-racked');
    },
    frame: (paused) => tableSceneFrame({ state, paused, history, dragId, refused }),
    url(paused) {
      // Paused: this exact moment. Running: the table at the last shot, which replays the same.
      return paused
        ? encodeTableUrl(state, { paused: true })
        : encodeTableUrl(atShot, { paused: false });
    },
  };
  return c;
}
