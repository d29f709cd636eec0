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
  worksheetOverlay,
  worksheetSpecOf,
} from '../../sim/worksheet';
import { type SoundCue, impactToPlayOptions, panForPosition } from '../../audio';
import type { View } from '../../render/canvas';
import { fmt, fmtVec } from '../../render/overlays/draw';
import {
  drawBounceInset,
  drawWorksheet,
  worksheetBounceData,
} from '../../render/pool/worksheetRender';
import { encodeWorksheetUrl } from '../poolUrl';
import { worksheetSnapshot } from '../snapshots/worksheet';
import { describeWorksheet } from './describe';
import { type DrawInputs, MARK_LABELS, type SceneController, type SideRow } from './controller';
import type { Target } from './gestures';
import { History, type HistoryLimits, recordWorksheetEvents } from './history';

export type ControllerDeps = Readonly<{
  /** Plays the sounds for a batch of events (null: no sound for that event). */
  play(cues: readonly (SoundCue | null)[]): void;
  /** Shows a short message (a refused drag or shot). */
  notify(text: string): void;
  limits: HistoryLimits;
}>;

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
  /**
   * Draws the lecture slide's construction of the last bounce on its own canvas; false when
   * there is no bounce to draw (the inset says "No bounce yet").
   */
  drawInset(
    ctx: CanvasRenderingContext2D,
    size: { width: number; height: number },
    layers: DrawInputs['layers'],
  ): boolean;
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

  const sound = (e: WorksheetEvent): SoundCue | null => {
    if (e.type === 'shot') {
      return {
        name: 'cue',
        options: impactToPlayOptions(Math.hypot(e.velocity.x, e.velocity.y), 20),
      };
    }
    if (e.type !== 'contact') return null;
    return {
      name: 'cushion',
      options: {
        ...impactToPlayOptions(e.speedIn, 20),
        pan: panForPosition(e.point.x, state.table.min.x, state.table.max.x),
      },
    };
  };
  const events = (list: readonly WorksheetEvent[]): void => {
    deps.play(list.map(sound));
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
    markLife: 2,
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
      history.write(`method → ${method}${method === 'substep' ? ` × ${substeps}` : ''}`);
    },
    reset() {
      const r = applyWorksheetAction(state, { type: 'resetBall' });
      state = r.state;
      events(r.events);
    },
    snapshot: (paused) => worksheetSnapshot(state, paused, c.hooks),
    describe: (paused) => describeWorksheet(worksheetSnapshot(state, paused, c.hooks)),
    url(paused) {
      // The scene as it is, at rest, or as it was shot: position at the shot and the shot velocity.
      const spec = worksheetSpecOf(state, paused);
      return encodeWorksheetUrl(moving() && !paused ? { ...spec, ball: state.home } : spec);
    },
    draw(f: DrawInputs) {
      const snap = worksheetSnapshot(state, false, c.hooks);
      drawWorksheet(f.ctx, {
        view: f.view,
        size: f.size,
        table: state.table,
        ball: state.ball,
        wall: state.wall,
        walls: state.walls,
        colliding: snap.colliding,
        overlay: snap.overlay,
        lastBounceCenter: state.lastBounce?.center ?? null,
        trails: [...history.trails.values()],
        contacts: history.fading(state.time, c.markLife),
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
      const o = worksheetOverlay(state, c.hooks);
      const bounce = worksheetBounceData({
        overlay: o,
        lastBounceCenter: state.lastBounce?.center ?? null,
        layers,
        table: state.table,
      });
      drawBounceInset(ctx, size, bounce, size.width >= 460 ? 18 : 15);
      return bounce !== null;
    },
    status() {
      const colliding = worksheetSnapshot(state, false, c.hooks).colliding;
      return colliding
        ? { text: 'collision detected', kind: 'hit' }
        : { text: 'no collision', kind: 'ok' };
    },
    sideRows(): SideRow[] {
      const o = worksheetOverlay(state, c.hooks);
      const colliding = worksheetSnapshot(state, false, c.hooks).colliding;
      const speed = (v: Vec2 | null) => (v ? fmt(Math.hypot(v.x, v.y)) : '—');
      const nd = o.normalDistance;
      const lineHit = nd !== null && Math.abs(nd) <= o.radius;
      return [
        { name: 'wallVec = b − a', value: fmtVec(o.wallVec) },
        { name: 'wall centre', value: fmtVec(o.wallCentre) },
        {
          name: 'normalVec n',
          value: c.concealed ? '? (predict it)' : o.normal ? fmtVec(o.normal, 3) : '—',
          tone: 'normal',
        },
        {
          name: 'distance to segment',
          value: `${fmt(o.distance)} ${o.distance <= o.radius ? '≤' : '>'} r ${fmt(o.radius)}`,
          ...(colliding ? { tone: 'hit' as const } : {}),
        },
        {
          // The distance from the line is its size: on the far side n·(p − centre) is negative.
          name: '|n·(p − centre)|',
          value: nd === null ? '—' : `${fmt(Math.abs(nd))} ${lineHit ? '≤' : '>'} r`,
          ...(lineHit ? { tone: 'hit' as const } : {}),
        },
        {
          name: '|vi| → |vf|',
          value: c.concealed
            ? `${fmt(Math.hypot(state.ball.velocity.x, state.ball.velocity.y))} → ?`
            : `${speed(o.vi)} → ${speed(o.vf)}`,
        },
        {
          name: 'method · dt',
          value: `${state.method === 'substep' ? `substep × ${state.substeps}` : state.method} · ${fmt(state.dt, 4)} s`,
        },
      ];
    },
    sideNote:
      'IsCollidingWith tests the distance to the wall segment (its nearest point, kept between ' +
      'a and b), as the physics does. |n·(p − centre)| is the distance to the wall’s infinite ' +
      'line (n·(p − centre) is negative on the far side): beside the wall they agree; past an ' +
      'end it stays small while the ball misses.',
    ariaLabel:
      'Worksheet scene: a ball and an angled wall. Drag the ball or the wall ends; press elsewhere and pull back to shoot.',
    help: [
      'Drag the ball or a wall end (',
      { b: 'a' },
      ' bottom, ',
      { b: 'b' },
      ' top). Press elsewhere and pull away from the ball to aim; release to shoot; ',
      { kbd: 'Esc' },
      ' or a second button cancels. ',
      { kbd: 'Space' },
      ' pause, ',
      { kbd: '.' },
      ' step.',
    ],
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
