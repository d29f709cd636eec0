/**
 * What a URL or the lab can say about a worksheet scene, its limits and defaults, and how a spec
 * is checked and filled in. Pure; a bad value is a RangeError naming the field.
 */
import { type Aabb, type Method, type Segment, type Vec2, METHODS, length } from '../../physics';
import {
  requireIntegerIn,
  requirePoint,
  requirePositive,
  requireSegment,
} from '../../physics/validate';

export { METHODS };

/** The world limits a scene accepts (a bigger number is a mistake or an attack, not a scene). */
export const WORLD_LIMIT = 1e6;
export const SPEED_LIMIT = 1e7;
export const MAX_SUBSTEPS = 64;
export const MAX_DT = 1;
export const MAX_EXTRA_WALLS = 64;
/**
 * The smallest fixed step a scene accepts. A step of 1e-6 s asked 16,667 steps of every 60 Hz
 * frame; the loop's step cap keeps the page answering, but the scene then runs ~250× slower
 * than real time, which is no use to anyone. 1e-5 s is already 100× finer than the default.
 */
export const MIN_DT = 1e-5;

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

/**
 * The shortest wall with handles: half the ball's radius. Dragging a handle refuses anything
 * shorter (the normal of a tiny wall flips with every pixel), and so does a URL: `wall=` once
 * accepted a wall 1e-10 long that no drag could make.
 */
export function minWallLengthFor(radius: number): number {
  return radius * 0.5;
}

function isMethod(m: unknown): m is Method {
  return typeof m === 'string' && (METHODS as readonly string[]).includes(m);
}

/** `m` if it is one of the four methods, else RangeError. */
export function requireMethod(m: unknown): Method {
  if (!isMethod(m)) {
    throw new RangeError(`method must be one of ${METHODS.join(', ')} (got ${String(m)})`);
  }
  return m;
}

/** A point inside the world box |x|, |y| ≤ WORLD_LIMIT. */
export function withinWorld(field: string, v: Vec2): Vec2 {
  const p = requirePoint(field, v);
  if (Math.abs(p.x) > WORLD_LIMIT || Math.abs(p.y) > WORLD_LIMIT) {
    throw new RangeError(`${field} is outside the world (|x|, |y| ≤ ${WORLD_LIMIT})`);
  }
  return p;
}

function checkedWall(field: string, s: Segment): Segment {
  const w = requireSegment(field, s);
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
 * a wall with a = b or shorter than half the radius, a dt outside [1e-5, 1], substeps outside
 * 1..64, an unknown method.
 */
export function resolveWorksheetSpec(spec: WorksheetSpec): FullWorksheetSpec {
  const d = DEFAULT_WORKSHEET_SPEC;
  const ball = withinWorld('ball', spec.ball);
  const velocity = requirePoint('velocity', spec.velocity ?? d.velocity);
  if (length(velocity) > SPEED_LIMIT) {
    throw new RangeError(`velocity is faster than ${SPEED_LIMIT} world units per second`);
  }
  const radius = requirePositive('radius', spec.radius ?? d.radius);
  if (radius > WORLD_LIMIT) throw new RangeError(`radius must be ≤ ${WORLD_LIMIT}`);
  const wall = checkedWall('wall', spec.wall ?? d.wall);
  const wallLength = Math.hypot(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  if (wallLength < minWallLengthFor(radius)) {
    throw new RangeError(
      `wall is ${wallLength} long; it must be at least half the radius (${minWallLengthFor(radius)}) to have a usable normal`,
    );
  }
  const extra = spec.walls ?? [];
  if (extra.length > MAX_EXTRA_WALLS) {
    throw new RangeError(`walls has ${extra.length} walls; at most ${MAX_EXTRA_WALLS}`);
  }
  const walls = extra.map((w, i) => checkedWall(`walls[${i}]`, w));
  const method = requireMethod(spec.method ?? d.method);
  const substeps = requireIntegerIn('substeps', spec.substeps ?? d.substeps, 1, MAX_SUBSTEPS);
  const dt = requirePositive('dt', spec.dt ?? d.dt);
  if (dt > MAX_DT) throw new RangeError(`dt must be ≤ ${MAX_DT} s (got ${dt})`);
  if (dt < MIN_DT) throw new RangeError(`dt must be ≥ ${MIN_DT} s (got ${dt})`);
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
