/** The worksheet scene behind the SceneController interface. */
import { type Method, type Vec2 } from '../../physics';
import {
  type CueSettings,
  type WorksheetEvent,
  type WorksheetHooks,
  type WorksheetState,
  WORKSHEET_MODEL,
  applyWorksheetAction,
  stepWorksheet,
  worksheetSpecOf,
} from '../../sim/worksheet';
import { worksheetEventSound } from '../../audio';
import type { View } from '../../render/canvas';
import { encodeWorksheetUrl } from '../poolUrl';
import { type ControllerDeps, type SceneController, methodName } from './controller';
import type { Target } from './gestures';
import { History, recordWorksheetEvents } from './history';
import { WORKSHEET_TEXT } from './sceneText';
import { MARK_LIFE, type WorksheetSceneFrame, worksheetSceneFrame } from './worksheetSceneFrame';

export type { ControllerDeps };

const HANDLE_PX = 18;
const BALL_SLOP_PX = 6;

/**
 * Takes the scene's fixed steps elsewhere (the student's code worker, batched): called for each
 * step with the state it would start from; true when it takes the step, false to step here.
 */
export type WorksheetStepper = (dt: number, state: WorksheetState) => boolean;

/** One step run elsewhere: its events, and the centre after it when the ball was moving. */
export type SteppedElsewhere = Readonly<{ events: readonly WorksheetEvent[]; trail: Vec2 | null }>;

export type WorksheetController = SceneController & {
  readonly state: WorksheetState;
  /** The student's functions, when the student page runs them here (see WorksheetHooks). */
  hooks: WorksheetHooks | undefined;
  /** Cue speed cap (world units / s), from the settings. */
  setMaxSpeed(speed: number): void;
  /** Replaces the scene (a guide step's set-up, typed values); trails and the log start afresh. */
  load(next: WorksheetState): void;
  /** While true the side panel hides n and |vf| (the guide's "predict, then reveal"). */
  concealed: boolean;
  /** Lets another stepper take the scene's steps (null gives them back), like Pong's session. */
  setStepper(take: WorksheetStepper | null): void;
  /**
   * Steps run elsewhere (see setStepper) from the state `from` to `to` become the scene's state,
   * with each step's bookkeeping in order (sounds, log, trail), as local steps would do. Refused
   * (false, nothing changes) when the scene changed since `from`: a drag, shot or reset wins.
   */
  applyStep(from: WorksheetState, to: WorksheetState, steps: readonly SteppedElsewhere[]): boolean;
  frame(paused: boolean): WorksheetSceneFrame;
};

export function createWorksheetController(
  initial: WorksheetState,
  deps: ControllerDeps,
  options: Readonly<{ maxSpeed: number; hooks?: WorksheetHooks }>,
): WorksheetController {
  let state = initial;
  const history = new History(deps.limits);
  const cue: { speedPerUnit: number; maxSpeed: number } = {
    speedPerUnit: 3,
    maxSpeed: options.maxSpeed,
  };

  const events = (list: readonly WorksheetEvent[]): void => {
    deps.play(
      list.map((e) => worksheetEventSound(e, { minX: state.table.min.x, maxX: state.table.max.x })),
    );
    for (const reason of recordWorksheetEvents(history, list)) deps.notify(reason);
  };
  const moving = (): boolean => state.ball.velocity.x !== 0 || state.ball.velocity.y !== 0;
  let stepper: WorksheetStepper | null = null;

  const c: WorksheetController = {
    scene: 'worksheet',
    get dt() {
      return state.dt;
    },
    history,
    model: WORKSHEET_MODEL,
    cue: cue as CueSettings,
    text: WORKSHEET_TEXT,
    hooks: options.hooks,
    concealed: false,
    get state() {
      return state;
    },
    world: () => state.table,
    radius: () => state.ball.radius,
    lastContact: () => state.lastBounce?.point ?? null,
    step(dt) {
      if (stepper?.(dt, state)) return; // taken elsewhere; the answer comes through applyStep
      const r = stepWorksheet(state, dt, c.hooks);
      state = r.state;
      events(r.events);
      if (moving()) history.trail(0, state.ball.position);
    },
    // The student's functions may set a resting ball moving, so their steps always run.
    atRest: () => !moving() && !c.hooks && !stepper && history.faded(state.time, MARK_LIFE),
    hitTest(p: Vec2, view: View) {
      const b = state.ball;
      const slop = view.toWorldLength(BALL_SLOP_PX);
      if (Math.hypot(b.position.x - p.x, b.position.y - p.y) <= b.radius + slop) {
        return { target: { kind: 'ball', id: 0 }, origin: b.position };
      }
      const reach = view.toWorldLength(HANDLE_PX);
      for (const end of ['a', 'b'] as const) {
        const h = state.wall[end];
        if (Math.hypot(h.x - p.x, h.y - p.y) <= reach)
          return { target: { kind: 'handle', end }, origin: h };
      }
      return null;
    },
    drag(target: Target, to: Vec2) {
      if (target.kind === 'ball') {
        state = applyWorksheetAction(state, { type: 'moveBall', to }).state;
        history.clearTrails();
        return;
      }
      // A refused handle move keeps the wall (the drag just does not follow).
      state = applyWorksheetAction(state, { type: 'moveHandle', end: target.end, to }).state;
    },
    endDrag() {},
    cueBall: () => state.ball.position,
    cueProblem: () => null,
    shoot(velocity) {
      const r = applyWorksheetAction(state, { type: 'shoot', velocity });
      state = r.state;
      events(r.events);
    },
    method: () => ({ method: state.method, substeps: state.substeps }),
    setMethod(method: Method, substeps: number) {
      state = applyWorksheetAction(state, { type: 'setMethod', method, substeps }).state;
      history.write(`method → ${methodName({ method, substeps })}`);
    },
    reset() {
      const r = applyWorksheetAction(state, { type: 'resetBall' });
      state = r.state;
      events(r.events);
    },
    frame: (paused) =>
      worksheetSceneFrame({ state, paused, hooks: c.hooks, concealed: c.concealed, history }),
    url(paused) {
      // The scene as it is, at rest, or as it was shot: position at the shot and the shot velocity.
      const spec = worksheetSpecOf(state, paused);
      return encodeWorksheetUrl(moving() && !paused ? { ...spec, ball: state.home } : spec);
    },
    setMaxSpeed(speed) {
      cue.maxSpeed = speed;
    },
    load(next) {
      state = next;
      history.clear();
    },
    setStepper(take) {
      stepper = take;
    },
    applyStep(from, to, steps) {
      if (from !== state) return false;
      state = to;
      for (const s of steps) {
        events(s.events);
        if (s.trail) history.trail(0, s.trail);
      }
      return true;
    },
  };
  return c;
}
