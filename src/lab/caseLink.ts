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
 * it home. The page turns the case into a link with src/app/poolUrl.ts (the lab layer does not
 * import the app). DOM-free.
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
import type { WorksheetSpec } from '../sim/worksheet';
import { chordCrossesWall, insideConvex, type Failure } from './metrics';
import type { MethodName } from './methods';
import { LAB_MAX_BOUNCES } from './names';
import type { Row } from './run';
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

export type CaseMark = Readonly<{ kind: MarkKind; at: Vec2 }>;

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
      method: Method;
      substeps?: number;
      dt: number;
      paused: true;
      /** Fixed steps to advance after loading, to reach the step before the failure. */
      steps: number;
      mark: CaseMark | null;
      /** The query pool.html reads today (method, dt, paused, steps, mark). */
      query: string;
    }>;

type CaseRow = Pick<Row, 'scene' | 'method' | 'speed' | 'dt' | 'failureBalls'> &
  Partial<Pick<Row, 'failure' | 'failureStep'>>;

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

/** The debugger case for `row`: a worksheet spec, or for the 16-ball break the full table. */
export function debuggerCase(row: CaseRow): DebuggerCase {
  const { method, substeps } = debuggerMethod(row.method);
  const failure: Failure =
    row.failure === undefined || row.failure === 'error' ? 'fine' : row.failure;
  const scene = buildScene(row.scene, row.speed);
  if (row.scene === 'pool-break') {
    // The debugger's worksheet holds one ball, so the break opens on the pool page's full table
    // with the case's method, dt, paused. That table is not the lab's: it has pockets, rolling
    // and e = 0.95 / 0.8 on a fixed standard geometry, and its link (encodeTableUrl) carries
    // balls on that geometry only. The lab's break (closed, frictionless, e = 1, its own jaws)
    // cannot be written into it, so no `steps` and no `mark` are sent: on that table they would
    // point at a moment and a place that never happen there.
    const parts = [`scene=pool`, `method=${method}`];
    if (substeps !== undefined) parts.push(`substeps=${substeps}`);
    parts.push(`dt=${row.dt}`, 'paused=1');
    return {
      scene: 'pool',
      method,
      ...(substeps !== undefined ? { substeps } : {}),
      dt: row.dt,
      paused: true,
      steps: 0,
      mark: null,
      query: `?${parts.join('&')}`,
    };
  }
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

/** `mark=KIND,x,y` with numbers that read back exactly. */
export function markParam(mark: CaseMark): string {
  return `mark=${mark.kind},${String(mark.at.x).replace('+', '%2B')},${String(mark.at.y).replace('+', '%2B')}`;
}
