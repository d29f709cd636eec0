/**
 * The worksheet's SimpleCollision scene as pure rules: a white ball, one angled wall with handles
 * `bottom` (a) and `top` (b), a cue impulse, and the reflection vf = vi + 2·proj(−vi, n).
 * World: y up, like Unity (the renderer flips it). Rolling: none (the model says so).
 *
 * Everything here is a pure function of its arguments: `createWorksheet(spec)` builds a state,
 * `applyWorksheetAction` handles drags and shots (also while paused), `stepWorksheet` advances
 * one fixed step with the chosen method through the contract's `advanceBall`.
 */
import {
  type Aabb,
  type Ball,
  type Hit,
  type Method,
  type Segment,
  type Vec2,
  METHODS,
  add,
  advanceBall,
  circleHitsSegment,
  closestPointOnSegment,
  distanceToSegment,
  dot,
  length,
  negate,
  project,
  scale,
  sub,
  wallNormal,
  wallVector,
} from '../../physics';
import { finiteVec, integerIn, positive, wallSegment } from './checks';

export { METHODS };

/** The world limits a scene accepts (a bigger number is a mistake or an attack, not a scene). */
export const WORLD_LIMIT = 1e6;
export const SPEED_LIMIT = 1e7;
export const MAX_SUBSTEPS = 64;
export const MAX_DT = 1;
export const MAX_EXTRA_WALLS = 64;

/** A scene description: everything a URL or the lab can say about a worksheet scene. */
export type WorksheetSpec = Readonly<{
  ball: Vec2; // the ball's centre
  velocity?: Vec2; // default (0, 0)
  radius?: number; // default 0.5
  wall?: Segment; // the wall with handles; default the worksheet's angled wall
  walls?: readonly Segment[]; // extra walls (lab cases), no handles
  method?: Method; // default 'swept'
  substeps?: number; // 'substep' only; default 4
  dt?: number; // fixed step in seconds; default 0.01
  paused?: boolean; // start paused; default false
  table?: Aabb; // the area the ball lives in; default: fitted around the walls and the ball
}>;

/** A spec with every field filled in and checked. */
export type FullWorksheetSpec = Required<WorksheetSpec>;

/** The default table: 16 × 9 world units, centred on the origin (a Unity camera of size 4.5). */
export const DEFAULT_TABLE: Aabb = { min: { x: -8, y: -4.5 }, max: { x: 8, y: 4.5 } };

/** The worksheet's scene: the ball on the left, the wall leaning right of centre. */
export const DEFAULT_WORKSHEET_SPEC: FullWorksheetSpec = {
  ball: { x: -4, y: -1 },
  velocity: { x: 0, y: 0 },
  radius: 0.5,
  wall: { a: { x: 3, y: -3 }, b: { x: 5, y: 3 } },
  walls: [],
  method: 'swept',
  substeps: 4,
  dt: 0.01,
  paused: false,
  table: DEFAULT_TABLE,
};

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

/** The capsule the ball's centre sweeps in one step (its straight motion, before any bounce). */
export type SweepCapsule = Readonly<{ from: Vec2; to: Vec2; radius: number }>;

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

function isMethod(m: unknown): m is Method {
  return typeof m === 'string' && (METHODS as readonly string[]).includes(m);
}

function withinWorld(field: string, v: Vec2): Vec2 {
  finiteVec(field, v);
  if (Math.abs(v.x) > WORLD_LIMIT || Math.abs(v.y) > WORLD_LIMIT) {
    throw new RangeError(`${field} is outside the world (|x|, |y| ≤ ${WORLD_LIMIT})`);
  }
  return v;
}

function checkedWall(field: string, s: Segment): Segment {
  const w = wallSegment(field, s);
  withinWorld(`${field}.a`, w.a);
  withinWorld(`${field}.b`, w.b);
  return w;
}

/**
 * The table that fits a scene: the bounding box of the walls and the ball, padded by a quarter of
 * its size (at least 4 radii), then widened to 16:9 around its centre so it fills the screen.
 */
export function fitTable(walls: readonly Segment[], ball: Vec2, radius: number): Aabb {
  let minX = ball.x - radius;
  let minY = ball.y - radius;
  let maxX = ball.x + radius;
  let maxY = ball.y + radius;
  for (const w of walls) {
    for (const p of [w.a, w.b]) {
      minX = Math.min(minX, p.x);
      minY = Math.min(minY, p.y);
      maxX = Math.max(maxX, p.x);
      maxY = Math.max(maxY, p.y);
    }
  }
  const pad = Math.max(4 * radius, 0.25 * Math.max(maxX - minX, maxY - minY));
  minX -= pad;
  minY -= pad;
  maxX += pad;
  maxY += pad;
  const cx = (minX + maxX) / 2;
  const cy = (minY + maxY) / 2;
  const halfW = Math.max((maxX - minX) / 2, ((maxY - minY) / 2) * (16 / 9));
  const halfH = halfW * (9 / 16);
  return { min: { x: cx - halfW, y: cy - halfH }, max: { x: cx + halfW, y: cy + halfH } };
}

/**
 * Fills in and checks a spec. RangeError naming the field for a non-finite number, a radius ≤ 0,
 * a wall with a = b, a dt outside (0, 1], substeps outside 1..64, an unknown method.
 */
export function resolveWorksheetSpec(spec: WorksheetSpec): FullWorksheetSpec {
  const d = DEFAULT_WORKSHEET_SPEC;
  const ball = withinWorld('ball', spec.ball);
  const velocity = finiteVec('velocity', spec.velocity ?? d.velocity);
  if (length(velocity) > SPEED_LIMIT) {
    throw new RangeError(`velocity is faster than ${SPEED_LIMIT} world units per second`);
  }
  const radius = positive('radius', spec.radius ?? d.radius);
  if (radius > WORLD_LIMIT) throw new RangeError(`radius must be ≤ ${WORLD_LIMIT}`);
  const wall = checkedWall('wall', spec.wall ?? d.wall);
  const extra = spec.walls ?? [];
  if (extra.length > MAX_EXTRA_WALLS) {
    throw new RangeError(`walls has ${extra.length} walls; at most ${MAX_EXTRA_WALLS}`);
  }
  const walls = extra.map((w, i) => checkedWall(`walls[${i}]`, w));
  const method = spec.method ?? d.method;
  if (!isMethod(method)) {
    throw new RangeError(`method must be one of ${METHODS.join(', ')} (got ${String(method)})`);
  }
  const substeps = integerIn('substeps', spec.substeps ?? d.substeps, 1, MAX_SUBSTEPS);
  const dt = positive('dt', spec.dt ?? d.dt);
  if (dt > MAX_DT) throw new RangeError(`dt must be ≤ ${MAX_DT} s (got ${dt})`);
  const paused = spec.paused ?? d.paused;
  let table = spec.table ?? fitTable([wall, ...walls], ball, radius);
  table = {
    min: withinWorld('table.min', table.min),
    max: withinWorld('table.max', table.max),
  };
  if (!(table.max.x > table.min.x && table.max.y > table.min.y)) {
    throw new RangeError('table must have max > min on both axes');
  }
  return { ball, velocity, radius, wall, walls, method, substeps, dt, paused, table };
}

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
  return state.ball.radius * 0.5;
}

/**
 * One user action, applied at once (also while paused). Dragging the ball sets its position and
 * stops it — a drag never gives velocity. Dragging a handle moves that end of the wall, refused
 * when the wall would get shorter than half a radius. A shot sets the velocity (cue impulse).
 */
export function applyWorksheetAction(
  state: WorksheetState,
  action: WorksheetAction,
): WorksheetResult {
  switch (action.type) {
    case 'moveBall': {
      const to = clampToBox(finiteVec('to', action.to), state.table);
      return {
        state: {
          ...state,
          ball: { ...state.ball, position: to, velocity: { x: 0, y: 0 } },
          home: to,
        },
        events: [],
      };
    }
    case 'moveHandle': {
      const to = clampToBox(finiteVec('to', action.to), state.table);
      const wall = action.end === 'a' ? { a: to, b: state.wall.b } : { a: state.wall.a, b: to };
      if (length(wallVector(wall)) < minWallLength(state)) {
        return {
          state,
          events: [{ type: 'refused', reason: 'the wall would be too short to have a normal' }],
        };
      }
      return { state: { ...state, wall }, events: [] };
    }
    case 'shoot': {
      const v = finiteVec('velocity', action.velocity);
      if (length(v) > SPEED_LIMIT) {
        return { state, events: [{ type: 'refused', reason: 'that shot is too fast' }] };
      }
      return {
        state: {
          ...state,
          ball: { ...state.ball, velocity: v },
          home: state.ball.position,
          shots: state.shots + 1,
        },
        events: [{ type: 'shot', velocity: v }],
      };
    }
    case 'setMethod': {
      if (!isMethod(action.method)) throw new RangeError(`unknown method ${String(action.method)}`);
      const substeps =
        action.substeps === undefined
          ? state.substeps
          : integerIn('substeps', action.substeps, 1, MAX_SUBSTEPS);
      return { state: { ...state, method: action.method, substeps }, events: [] };
    }
    case 'resetBall':
      return {
        state: {
          ...state,
          ball: { ...state.ball, position: state.home, velocity: { x: 0, y: 0 } },
        },
        events: [{ type: 'reset', reason: 'ball reset' }],
      };
  }
}

/**
 * The lecture slide's construction for a velocity vi meeting a wall with normal n:
 * P = proj(−vi, n), vf = vi + 2P. P is the part of −vi along n, so vi + 2P flips the normal part
 * of vi and keeps the tangential part (|vf| = |vi|). The sign of n does not matter.
 */
export function bounceConstruction(
  vi: Vec2,
  n: Vec2,
): Readonly<{ negVi: Vec2; projection: Vec2; twoP: Vec2; vf: Vec2 }> {
  const negVi = negate(vi);
  const projection = project(negVi, n);
  const twoP = scale(projection, 2);
  return { negVi, projection, twoP, vf: add(vi, twoP) };
}

/** The index of the wall a hit point lies on (the nearest one). */
function wallOfHit(walls: readonly Segment[], point: Vec2): number {
  let best = 0;
  let bestD = Infinity;
  walls.forEach((w, i) => {
    const d = distanceToSegment(point, w);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  });
  return best;
}

/**
 * One fixed step of length dt with the state's method, through the contract's `advanceBall`
 * (restitution 1). The hits it reports are replayed through `bounceConstruction` in order, so
 * each contact event and the last bounce carry the slide's vectors; the tests check that the
 * replayed vf equals the velocity `advanceBall` returns. A ball that leaves the table goes home.
 */
export function stepWorksheet(state: WorksheetState, dt: number = state.dt): WorksheetResult {
  positive('dt', dt, true);
  if (dt === 0) return { state, events: [] };
  const walls = allWalls(state);
  const from = state.ball.position;
  const v0 = state.ball.velocity;
  const result = advanceBall(state.ball, walls, dt, {
    method: state.method,
    substeps: state.substeps,
    restitution: 1,
  });
  const events: WorksheetEvent[] = [];
  let lastBounce = state.lastBounce;
  let v = v0;
  result.hits.forEach((hit: Hit, i: number) => {
    const vi = v;
    const c = bounceConstruction(vi, hit.normal);
    const wallIndex = wallOfHit(walls, hit.point);
    // A hit's t is the fraction of dt at which advanceBall resolved it.
    const time = state.time + Math.min(1, Math.max(0, hit.t)) * dt;
    const vin = dot(vi, hit.normal);
    const vout = dot(c.vf, hit.normal);
    const speedIn = length(vi);
    const speedOut = length(c.vf);
    events.push({
      type: 'contact',
      time,
      wallIndex,
      point: hit.point,
      normal: hit.normal,
      vi,
      vf: c.vf,
      speedIn,
      speedOut,
      restitution: vin !== 0 ? -vout / vin : 1,
      addsEnergy: speedOut > speedIn * (1 + 1e-9) + 1e-12,
    });
    if (i === result.hits.length - 1) {
      lastBounce = {
        time,
        wallIndex,
        point: hit.point,
        center: add(hit.point, scale(hit.normal, state.ball.radius)),
        normal: hit.normal,
        vi,
        ...c,
      };
    }
    v = c.vf;
  });
  let ball = result.ball;
  const r = ball.radius;
  const t = state.table;
  const p = ball.position;
  if (p.x < t.min.x - r || p.x > t.max.x + r || p.y < t.min.y - r || p.y > t.max.y + r) {
    ball = { ...ball, position: state.home, velocity: { x: 0, y: 0 } };
    events.push({ type: 'reset', reason: 'the ball left the table, so it went back' });
  }
  return {
    state: {
      ...state,
      ball,
      time: state.time + dt,
      steps: state.steps + 1,
      lastBounce,
      lastSweep: { from, to: add(from, scale(v0, dt)), radius: r },
    },
    events,
  };
}

/** The overlay numbers the renderer draws, all computed here (the renderer does no maths). */
export type WorksheetOverlay = Readonly<{
  wallVec: Vec2; // b − a
  wallCentre: Vec2; // (a + b) / 2
  normal: Vec2 | null; // normalize(perpendicular(b − a)), the worksheet's normalVec
  closest: Vec2; // the point of the wall nearest the ball
  distance: number; // |ball − closest|
  radius: number;
  vi: Vec2 | null; // the last bounce's vectors, null before the first bounce
  negVi: Vec2 | null;
  projection: Vec2 | null;
  twoP: Vec2 | null;
  vf: Vec2 | null;
  contact: Vec2 | null;
  bounceNormal: Vec2 | null; // unit, wall → ball, at the last bounce
}>;

/** The overlay data for the handled wall and the last bounce. */
export function worksheetOverlay(state: WorksheetState): WorksheetOverlay {
  const w = state.wall;
  const wallVec = wallVector(w);
  let normal: Vec2 | null = null;
  if (wallVec.x !== 0 || wallVec.y !== 0) normal = wallNormal(w);
  const closest = closestPointOnSegment(state.ball.position, w);
  const b = state.lastBounce;
  return {
    wallVec,
    wallCentre: scale(add(w.a, w.b), 0.5),
    normal,
    closest,
    distance: length(sub(state.ball.position, closest)),
    radius: state.ball.radius,
    vi: b?.vi ?? null,
    negVi: b?.negVi ?? null,
    projection: b?.projection ?? null,
    twoP: b?.twoP ?? null,
    vf: b?.vf ?? null,
    contact: b?.point ?? null,
    bounceNormal: b?.normal ?? null,
  };
}

/** Indexes of the walls the ball touches or overlaps now (distance ≤ radius). */
export function collidingWalls(state: WorksheetState): readonly number[] {
  const c = { center: state.ball.position, radius: state.ball.radius };
  const out: number[] = [];
  allWalls(state).forEach((w, i) => {
    if (circleHitsSegment(c, w)) out.push(i);
  });
  return out;
}

/** The JSON snapshot `window.ricochet.state()` returns for the worksheet scene. */
export function worksheetSnapshot(state: WorksheetState, paused: boolean) {
  const touching = collidingWalls(state);
  return {
    scene: 'worksheet' as const,
    paused,
    time: state.time,
    steps: state.steps,
    shots: state.shots,
    method: state.method,
    substeps: state.substeps,
    dt: state.dt,
    ball: state.ball,
    wall: state.wall,
    walls: state.walls,
    table: state.table,
    colliding: touching.length > 0,
    collidingWalls: touching,
    overlay: worksheetOverlay(state),
    lastBounce: state.lastBounce,
    lastSweep: state.lastSweep,
  };
}

/** Is this number usable as a fixed step? (For pages that read dt from settings.) */
export function isUsableDt(dt: number): boolean {
  return Number.isFinite(dt) && dt > 0 && dt <= MAX_DT;
}
