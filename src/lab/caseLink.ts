/**
 * The pool debugger case for one lab case: the ball as it was just before the case first failed
 * (or at the start, for a case that never failed), the scene's walls, the method and the step,
 * paused, and where the failure happens (`mark=KIND,x,y`, which pool.html draws as "tunnelled
 * here" and frames the view on).
 *
 * Which wall gets the draggable handles, and where the mark goes: for the worksheet's methods
 * (discrete, pushout, substep) the failing step is replayed here with src/physics `advanceBall`
 * — the same call the debugger makes when you press Step — so a tunnel is marked exactly where
 * the centre's path crosses the wall and the handles go on that wall. For the exact methods and
 * the engines (which the debugger opens as swept) the mark is the exact contact of that step:
 * the wall the ball should have bounced off. The table view is widened to hold the ball's
 * position after the failing step, so one Step shows the ball past the wall instead of sending
 * it home. The pool break (16 balls) opens on the pool page's table instead: the same geometry
 * with the lab's rules (LAB_TABLE_RULES), its balls and clock at the step before the failure,
 * and the mark on the ball that fails (failingBall). The page turns the case into a link with
 * src/app/poolUrl.ts (the lab layer does not import the app). DOM-free.
 */
import {
  advanceBall,
  closestPointOnSegment,
  distanceToSegment,
  type Ball,
  type Method,
  type Segment,
  type Vec2,
} from '../physics/index';
import type { TableState } from '../sim/pool';
import type { WorksheetSpec } from '../sim/worksheet';
import { chordCrossesWall, insideConvex, type Failure } from './metrics';
import type { MethodName } from './methods';
import { LAB_MAX_BOUNCES } from './names';
import type { Row } from './run';
import { labBreakTable } from './poolTable';
import { buildScene, type LabScene } from './scenes';

/** The debugger's method for a lab method (the engines and auto open as swept, the exact one). */
export function debuggerMethod(name: MethodName): { method: Method; substeps?: number } {
  if (name === 'discrete' || name === 'pushout') return { method: name };
  const m = /^substep-(\d+)$/.exec(name);
  if (m) return { method: 'substep', substeps: Number(m[1]) };
  return { method: 'swept' };
}

/** The pool page's marker kinds (`mark=KIND,x,y`). */
export type MarkKind = 'tunnel' | 'stuck' | 'escaped' | 'energy';

/** Where the failure is drawn; `focus` is the failing ball before the step (framed with it). */
export type CaseMark = Readonly<{ kind: MarkKind; at: Vec2; focus?: Vec2 }>;

const MARK_OF: Record<Failure, MarkKind | null> = {
  tunnel: 'tunnel',
  sticking: 'stuck',
  escape: 'escaped',
  energy: 'energy',
  fine: null,
};

export type DebuggerCase =
  | Readonly<{ scene: 'worksheet'; spec: WorksheetSpec; mark: CaseMark | null }>
  | Readonly<{
      scene: 'pool';
      /**
       * The pool table (metres, LAB_TABLE_RULES, the case's method, substeps and dt) holding the
       * break's balls after `failureStep` steps — the step before it failed — with its clock at
       * that step; the start of the break for a case that never failed.
       */
      table: TableState;
      mark: CaseMark | null;
    }>;

type CaseRow = Pick<Row, 'scene' | 'method' | 'speed' | 'dt' | 'failureBalls'> &
  Partial<Pick<Row, 'failure' | 'failureStep' | 'failureAfter'>>;

/** The point where chord p→q crosses segment w (assumes chordCrossesWall(p, q, w)). */
function crossing(p: Vec2, q: Vec2, w: Segment): Vec2 {
  const ex = w.b.x - w.a.x;
  const ey = w.b.y - w.a.y;
  const d1 = ex * (p.y - w.a.y) - ey * (p.x - w.a.x);
  const d2 = ex * (q.y - w.a.y) - ey * (q.x - w.a.x);
  const t = d1 / (d1 - d2); // the side function is linear along the chord: zero at t
  return { x: p.x + t * (q.x - p.x), y: p.y + t * (q.y - p.y) };
}

function nearestWall(p: Vec2, walls: readonly Segment[]): number {
  let best = 0;
  for (let i = 1; i < walls.length; i++) {
    if (distanceToSegment(p, walls[i]!) < distanceToSegment(p, walls[best]!)) best = i;
  }
  return best;
}

/**
 * The failing step of `ball`: which wall it fails at, where, and where the ball is after it.
 * `failure` is the row's worst failure (the kind drawn on the maps).
 */
export function failingStep(
  scene: LabScene,
  ball: Ball,
  name: MethodName,
  dt: number,
  failure: Failure,
): { wall: number; at: Vec2; after: Vec2; kind: MarkKind | null } {
  const { method, substeps } = debuggerMethod(name);
  const walls = scene.walls;
  const e = scene.wallRestitution;
  if (method !== 'swept') {
    const next = advanceBall(ball, walls, dt, {
      method,
      restitution: e,
      ...(substeps !== undefined ? { substeps } : {}),
    }).ball.position;
    const p = ball.position;
    for (let w = 0; w < walls.length; w++) {
      if (chordCrossesWall(p, next, walls[w]!)) {
        return { wall: w, at: crossing(p, next, walls[w]!), after: next, kind: 'tunnel' };
      }
    }
    if (!insideConvex(next, scene.table)) {
      const w = nearestWall(next, walls);
      return { wall: w, at: closestPointOnSegment(next, walls[w]!), after: next, kind: 'escaped' };
    }
  }
  // The exact step from the same start: its first contact is the wall the ball should bounce off.
  const exact = advanceBall(ball, walls, dt, {
    method: 'swept',
    restitution: e,
    maxBounces: LAB_MAX_BOUNCES,
  });
  const after = {
    x: ball.position.x + ball.velocity.x * dt,
    y: ball.position.y + ball.velocity.y * dt,
  };
  const hit = exact.hits[0];
  const w = nearestWall(hit ? hit.point : ball.position, walls);
  const at = hit ? hit.point : closestPointOnSegment(ball.position, walls[w]!);
  return { wall: w, at, after, kind: MARK_OF[failure] };
}

/**
 * The debugger case for `row`: a worksheet spec, or for the 16-ball break the pool page's table
 * with the lab's rules (src/sim/pool LAB_TABLE_RULES: the same geometry, pockets closed, no
 * friction, e = 1), which is the lab's break in metres (labBreakTable).
 */
export function debuggerCase(row: CaseRow): DebuggerCase {
  const { method, substeps } = debuggerMethod(row.method);
  const failure: Failure =
    row.failure === undefined || row.failure === 'error' ? 'fine' : row.failure;
  const scene = buildScene(row.scene, row.speed);
  if (row.scene === 'pool-break') return tableCase(row, scene, failure);
  const ball = row.failureBalls?.[0] ?? scene.balls[0]!;
  const walls = scene.walls.slice();
  let handles = nearestWall(ball.position, walls);
  let mark: CaseMark | null = null;
  const reach: Vec2[] = [ball.position];
  if (row.failureBalls && failure !== 'fine') {
    const f = failingStep(scene, ball, row.method, row.dt, failure);
    handles = f.wall;
    if (f.kind) mark = { kind: f.kind, at: f.at };
    reach.push(f.after);
  }
  const [wall] = walls.splice(handles, 1) as [Segment];
  const xs = [...scene.table.map((p) => p.x), ...reach.map((p) => p.x)];
  const ys = [...scene.table.map((p) => p.y), ...reach.map((p) => p.y)];
  const pad = 2 * scene.radius;
  return {
    scene: 'worksheet',
    mark,
    spec: {
      ball: ball.position,
      velocity: ball.velocity,
      radius: ball.radius,
      wall,
      walls,
      method,
      ...(substeps !== undefined ? { substeps } : {}),
      dt: row.dt,
      paused: true,
      table: {
        min: { x: Math.min(...xs) - pad, y: Math.min(...ys) - pad },
        max: { x: Math.max(...xs) + pad, y: Math.max(...ys) + pad },
      },
    },
  };
}

/**
 * Which ball fails in the break's failing step, and where: the first ball whose centre path
 * (the chord before → after) crosses a wall is a tunnel at the crossing; else the first whose
 * centre ends outside the table has escaped, marked on the nearest wall; else (a stick, or an
 * energy error) the ball whose kinetic energy changed most in the step, marked where it ends.
 * In the scene's units (radii).
 */
export function failingBall(
  scene: LabScene,
  before: readonly Ball[],
  after: readonly Ball[],
  failure: Failure,
): { ball: number; at: Vec2; kind: MarkKind } | null {
  const n = Math.min(before.length, after.length);
  for (let i = 0; i < n; i++) {
    const p = before[i]!.position;
    const q = after[i]!.position;
    for (const w of scene.walls) {
      if (chordCrossesWall(p, q, w)) return { ball: i, at: crossing(p, q, w), kind: 'tunnel' };
    }
  }
  for (let i = 0; i < n; i++) {
    const q = after[i]!.position;
    if (!insideConvex(q, scene.table)) {
      const w = scene.walls[nearestWall(q, scene.walls)]!;
      return { ball: i, at: closestPointOnSegment(q, w), kind: 'escaped' };
    }
  }
  const kind = MARK_OF[failure];
  if (kind === null || n === 0) return null;
  const e = (b: Ball) => b.velocity.x * b.velocity.x + b.velocity.y * b.velocity.y;
  let best = 0;
  for (let i = 1; i < n; i++) {
    if (Math.abs(e(after[i]!) - e(before[i]!)) > Math.abs(e(after[best]!) - e(before[best]!)))
      best = i;
  }
  return { ball: best, at: after[best]!.position, kind };
}

/** The break's case on the pool page's table: see debuggerCase. */
function tableCase(row: CaseRow, scene: LabScene, failure: Failure): DebuggerCase {
  const { method, substeps } = debuggerMethod(row.method);
  const failed = failure !== 'fine' && row.failureBalls && row.failureStep != null;
  const balls = failed ? row.failureBalls! : scene.balls;
  const step = failed ? row.failureStep! : 0;
  const start = labBreakTable(balls, {
    method,
    ...(substeps !== undefined ? { substeps } : {}),
    dt: row.dt,
  });
  const table: TableState = { ...start, steps: step, time: step * row.dt };
  let mark: CaseMark | null = null;
  if (failed && row.failureAfter) {
    const f = failingBall(scene, balls, row.failureAfter, failure);
    const r = start.table.dimensions.ballRadius; // radii → metres, as labBreakTable does
    if (f) {
      const p = balls[f.ball]!.position;
      mark = {
        kind: f.kind,
        at: { x: f.at.x * r, y: f.at.y * r },
        focus: { x: p.x * r, y: p.y * r },
      };
    }
  }
  return { scene: 'pool', table, mark };
}
