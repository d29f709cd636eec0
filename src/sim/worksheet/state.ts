/**
 * The worksheet scene's state, events and actions, and how a state is built from a spec.
 * World: y up, like Unity (the renderer flips it). Pure data; no DOM.
 */
import type { Aabb, Ball, Method, Segment, Vec2 } from '../../physics';
import {
  DEFAULT_WORKSHEET_SPEC,
  type FullWorksheetSpec,
  type WorksheetSpec,
  minWallLengthFor,
  resolveWorksheetSpec,
} from './spec';
import type { SweepCapsule } from '../scene';

/** The construction at one bounce, as on the lecture slide. `normal` is unit, wall → ball. */
export type Bounce = Readonly<{
  time: number;
  wallIndex: number; // 0 = the wall with handles, 1.. = extra walls
  point: Vec2; // contact point on the wall
  center: Vec2; // ball centre at the contact
  normal: Vec2;
  vi: Vec2;
  negVi: Vec2; // −vi
  projection: Vec2; // P = proj(−vi, n)
  twoP: Vec2; // 2P
  vf: Vec2; // vi + 2P
}>;

/** Re-exported for the table (src/sim/pool), which imports it through this scene's index. */
export type { SweepCapsule };

export type WorksheetState = Readonly<{
  ball: Ball;
  wall: Segment;
  walls: readonly Segment[];
  method: Method;
  substeps: number;
  dt: number;
  table: Aabb;
  time: number;
  steps: number;
  shots: number;
  home: Vec2; // where the ball was last shot from or placed
  lastBounce: Bounce | null;
  lastSweep: SweepCapsule | null;
}>;

/** A contact as the event log shows it. */
export type ContactEvent = Readonly<{
  type: 'contact';
  time: number;
  wallIndex: number;
  point: Vec2;
  normal: Vec2;
  vi: Vec2;
  vf: Vec2;
  speedIn: number;
  speedOut: number;
  restitution: number; // effective: −(vf·n)/(vi·n)
  addsEnergy: boolean; // |vf| > |vi|: a bounce must never do this
}>;

export type WorksheetEvent =
  | ContactEvent
  | Readonly<{ type: 'shot'; velocity: Vec2 }>
  | Readonly<{ type: 'reset'; reason: string }>
  | Readonly<{ type: 'refused'; reason: string }>;

export type WorksheetAction =
  | Readonly<{ type: 'moveBall'; to: Vec2 }>
  | Readonly<{ type: 'moveHandle'; end: 'a' | 'b'; to: Vec2 }>
  | Readonly<{ type: 'shoot'; velocity: Vec2 }>
  | Readonly<{ type: 'setMethod'; method: Method; substeps?: number }>
  | Readonly<{ type: 'resetBall' }>;

export type WorksheetResult = Readonly<{
  state: WorksheetState;
  events: readonly WorksheetEvent[];
}>;

/** A fresh scene from a spec (checked; RangeError naming the bad field). */
export function createWorksheet(spec: WorksheetSpec = DEFAULT_WORKSHEET_SPEC): WorksheetState {
  const s = resolveWorksheetSpec(spec);
  return {
    ball: { position: s.ball, velocity: s.velocity, radius: s.radius },
    wall: s.wall,
    walls: s.walls,
    method: s.method,
    substeps: s.substeps,
    dt: s.dt,
    table: s.table,
    time: 0,
    steps: 0,
    shots: 0,
    home: s.ball,
    lastBounce: null,
    lastSweep: null,
  };
}

/** The spec that rebuilds this state as it is now (for the URL). */
export function worksheetSpecOf(state: WorksheetState, paused: boolean): FullWorksheetSpec {
  return {
    ball: state.ball.position,
    velocity: state.ball.velocity,
    radius: state.ball.radius,
    wall: state.wall,
    walls: state.walls,
    method: state.method,
    substeps: state.substeps,
    dt: state.dt,
    paused,
    table: state.table,
  };
}

/** Every wall the ball meets: the handled wall first (index 0), then the extras. */
export function allWalls(state: WorksheetState): readonly Segment[] {
  return [state.wall, ...state.walls];
}

/** A point clamped into a box. */
export function clampToBox(p: Vec2, box: Aabb): Vec2 {
  return {
    x: Math.min(box.max.x, Math.max(box.min.x, p.x)),
    y: Math.min(box.max.y, Math.max(box.min.y, p.y)),
  };
}

/** The shortest wall a handle drag may make: shorter and the normal becomes meaningless. */
export function minWallLength(state: WorksheetState): number {
  return minWallLengthFor(state.ball.radius);
}
