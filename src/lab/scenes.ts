/**
 * The lab's benchmark scenes: small, fixed worlds of segment walls and balls, each modelling no
 * more than its question needs. Everything is in radii (the ball radius is 1 world unit), speeds
 * in radii per second, times in seconds. Pure data: no DOM, no timers, no randomness (the pool
 * break's rack is src/sim/pool's, from its fixed seed).
 */
import type { Aabb, Ball, Segment, Vec2 } from '../physics/index';
import { LAB_TABLE_RULES, rackBreak, tableWalls } from '../sim/pool';

/** A solid for the real engines: a wall with a thickness on its right (outside a CCW table), or a box. */
export type Solid =
  | Readonly<{ kind: 'wall'; wall: Segment; thickness: number }>
  | Readonly<{ kind: 'box'; box: Aabb }>;

export type SceneId =
  | 'pong'
  | 'bounce-house'
  | 'paper-wall'
  | 'wedge-5'
  | 'wedge-15'
  | 'wedge-30'
  | 'grazing'
  | 'pool-break';

export type LabScene = Readonly<{
  id: SceneId;
  title: string;
  /** What the scene models, in one sentence for the lab page. */
  models: string;
  /** What it deliberately leaves out. */
  notModelled: string;
  radius: number;
  /** Every segment our methods collide with (boxes are listed as their four edges). */
  walls: readonly Segment[];
  /** The same geometry as solids, for matter-js and planck. */
  solids: readonly Solid[];
  /** The closed table as a convex CCW polygon: a centre outside it has escaped. */
  table: readonly Vec2[];
  /** The balls at t = 0. */
  balls: readonly Ball[];
  /** Simulated seconds per run. */
  duration: number;
  /** Restitution of ball–wall and ball–ball contacts. */
  wallRestitution: number;
  ballRestitution: number;
}>;

export const SCENE_IDS: readonly SceneId[] = [
  'pong',
  'bounce-house',
  'paper-wall',
  'wedge-5',
  'wedge-15',
  'wedge-30',
  'grazing',
  'pool-break',
];

const R = 1;

/** The four edges of a box, counter-clockwise (so a ball outside sees each edge's outer face). */
export function boxEdges(box: Aabb): Segment[] {
  const { min, max } = box;
  const c = [min, { x: max.x, y: min.y }, max, { x: min.x, y: max.y }];
  return c.map((a, i) => ({ a, b: c[(i + 1) % 4]! }));
}

/** The edges of a closed CCW polygon, each from vertex i to vertex i + 1. */
function polygonEdges(points: readonly Vec2[]): Segment[] {
  return points.map((a, i) => ({ a, b: points[(i + 1) % points.length]! }));
}

/** A ball of radius R at p moving along direction d (normalised here) at `speed` radii per second. */
function ballAt(p: Vec2, d: Vec2, speed: number): Ball {
  const len = Math.hypot(d.x, d.y);
  return {
    position: p,
    velocity: { x: (d.x / len) * speed * R, y: (d.y / len) * speed * R },
    radius: R,
  };
}

function closedTable(
  points: readonly Vec2[],
  thickness: number,
): { walls: Segment[]; solids: Solid[] } {
  const walls = polygonEdges(points);
  return { walls, solids: walls.map((wall) => ({ kind: 'wall' as const, wall, thickness })) };
}

/** Pong rally: a 40 × 24 box with two paddles (1 × 6 boxes) standing 3 radii in front of the end walls. */
function pong(speed: number): LabScene {
  const table = [
    { x: -20, y: -12 },
    { x: 20, y: -12 },
    { x: 20, y: 12 },
    { x: -20, y: 12 },
  ];
  const { walls, solids } = closedTable(table, 2);
  const paddles: Aabb[] = [
    { min: { x: -17, y: -3 }, max: { x: -16, y: 3 } },
    { min: { x: 16, y: -3 }, max: { x: 17, y: 3 } },
  ];
  for (const box of paddles) {
    walls.push(...boxEdges(box));
    solids.push({ kind: 'box', box });
  }
  return {
    id: 'pong',
    title: 'Pong rally',
    models: 'One ball in a box with two paddles as fixed boxes; e = 1, no friction.',
    notModelled:
      'Paddle motion, hit-position angles, speed-up, scoring: only the collisions count.',
    radius: R,
    walls,
    solids,
    table,
    balls: [ballAt({ x: 0, y: 0.5 }, { x: 1, y: 0.37 }, speed)],
    duration: 2,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/** Bounce house: an irregular convex heptagon about 30 radii across; e = 1, thousands of bounces at speed. */
function bounceHouse(speed: number): LabScene {
  const radii = [15, 13, 16, 14, 15.5, 12.5, 14.5];
  const table = radii.map((rr, i) => {
    const a = (2 * Math.PI * i) / radii.length + 0.1 * Math.sin(3 * i);
    return { x: rr * Math.cos(a), y: rr * Math.sin(a) };
  });
  const { walls, solids } = closedTable(table, 2);
  return {
    id: 'bounce-house',
    title: 'Bounce house',
    models: 'One ball in a convex 7-sided room; e = 1, no friction, no gravity.',
    notModelled: 'Spin, friction, air drag, gravity: energy must stay exactly constant.',
    radius: R,
    walls,
    solids,
    table,
    balls: [ballAt({ x: 1.3, y: 0.7 }, { x: Math.cos(0.3), y: Math.sin(0.3) }, speed)],
    duration: 2,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/** Paper wall: a 200-radius square of zero-thickness walls with a free-standing zero-thickness wall inside. */
function paperWall(speed: number): LabScene {
  const table = [
    { x: -100, y: -100 },
    { x: 100, y: -100 },
    { x: 100, y: 100 },
    { x: -100, y: 100 },
  ];
  const { walls, solids } = closedTable(table, 0);
  const paper: Segment = { a: { x: 0, y: -60 }, b: { x: 0, y: 60 } };
  walls.push(paper);
  solids.push({ kind: 'wall', wall: paper, thickness: 0 });
  return {
    id: 'paper-wall',
    title: 'Paper wall',
    models: 'One very fast ball, zero-thickness walls (a square room and a wall standing in it).',
    notModelled: 'Wall thickness: a wall is a line, so only the method can stop a tunnel.',
    radius: R,
    walls,
    solids,
    table,
    balls: [ballAt({ x: -50, y: 10 }, { x: 1, y: 0.13 }, speed)],
    duration: 2,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/** Acute wedge: a closed isosceles triangle with apex angle `deg`, 60 radii long; the ball heads into the apex. */
function wedge(id: SceneId, deg: number, speed: number): LabScene {
  const half = (deg * Math.PI) / 360;
  const L = 60;
  const table = [
    { x: 0, y: 0 },
    { x: L * Math.cos(half), y: -L * Math.sin(half) },
    { x: L * Math.cos(half), y: L * Math.sin(half) },
  ];
  const { walls, solids } = closedTable(table, 2);
  // Start on the axis 85% of the way out; head into the apex, slightly off axis.
  const x0 = 0.85 * L * Math.cos(half);
  return {
    id,
    title: `Acute wedge ${deg}°`,
    models: `One ball driven into a ${deg}° corner, where bounces crowd together; e = 1.`,
    notModelled: 'Friction and spin, which would make a real ball stall in the corner.',
    radius: R,
    walls,
    solids,
    table,
    balls: [ballAt({ x: x0, y: 0.2 * x0 * Math.tan(half) }, { x: -1, y: 0.03 }, speed)],
    duration: 2,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/**
 * Grazing hits: a 60-radius square with a free-standing wall and a square pillar placed so that
 * the ball's first pass clips the wall's end (the path passes 0.999 r from it) and just misses
 * the pillar's corner (1.001 r): the round ends and the corners decide.
 */
function grazing(speed: number): LabScene {
  const table = [
    { x: -30, y: -30 },
    { x: 30, y: -30 },
    { x: 30, y: 30 },
    { x: -30, y: 30 },
  ];
  const { walls, solids } = closedTable(table, 2);
  // The ball starts at (−25, 0) moving along +x with a slight climb; its path is y = s·(x + 25).
  const s = 0.05;
  const d = { x: 1, y: s };
  const norm = Math.hypot(1, s);
  // Distance from point (x, y) to that line: |s·(x + 25) − y| / norm.
  const endX = -10;
  const endY = s * (endX + 25) + 0.999 * R * norm; // end of the wall, just above the path: a clip
  const wallSeg: Segment = { a: { x: endX, y: endY }, b: { x: endX, y: 20 } };
  walls.push(wallSeg);
  solids.push({ kind: 'wall', wall: wallSeg, thickness: 0 });
  const cornerX = 10;
  const cornerY = s * (cornerX + 25) - 1.001 * R * norm; // pillar's top-left corner, just below: a miss
  const pillar: Aabb = {
    min: { x: cornerX, y: cornerY - 6 },
    max: { x: cornerX + 6, y: cornerY },
  };
  walls.push(...boxEdges(pillar));
  solids.push({ kind: 'box', box: pillar });
  return {
    id: 'grazing',
    title: 'Grazing hits',
    models: "A ball whose path clips a wall's round end and just misses a box corner; e = 1.",
    notModelled: 'Anything but the first-contact geometry at ends and corners.',
    radius: R,
    walls,
    solids,
    table,
    balls: [ballAt({ x: -25, y: 0 }, d, speed)],
    duration: 2,
    wallRestitution: 1,
    ballRestitution: 1,
  };
}

/**
 * Pool break: src/sim/pool's real table and rack (rackBreak with LAB_TABLE_RULES: no rolling, the
 * six pocket mouths closed as cushions, e = 1), every length divided by the ball radius so the
 * ball radius is 1 like every lab scene: a 2.54 × 1.27 m table is 88.9 × 44.4 radii. The walls
 * are tableWalls (18 cushions, then the 6 mouths); the escape polygon is the playing area. The
 * rack is seed 1's (0.0004 m gaps and ±0.0001 m jitter, so no contact starts degenerate and the
 * break is not symmetric), the cue ball on the head spot heading at the apex. With e = 1 and no
 * friction the energy must stay exactly constant, which makes any method's energy error plain.
 * labBreakTable (poolTable.ts) turns this scene's balls back into the table's state, in metres.
 */
function poolBreak(speed: number): LabScene {
  const start = rackBreak({ rules: LAB_TABLE_RULES });
  const r = start.table.dimensions.ballRadius; // metres → radii: divide by r (so r / r = 1 exactly)
  const scaled = (p: Vec2): Vec2 => ({ x: p.x / r, y: p.y / r });
  const walls = tableWalls(start.table, start.rules).map((w) => ({
    a: scaled(w.a),
    b: scaled(w.b),
  }));
  const table = start.table.area.map((e) => scaled(e.a));
  const balls: Ball[] = start.balls.map((b) => ({
    position: scaled(b.position),
    velocity: b.id === 0 ? { x: speed * R, y: 0 } : { x: 0, y: 0 },
    radius: b.radius / r,
  }));
  return {
    id: 'pool-break',
    title: 'Pool break',
    models:
      "16 equal balls on the pool page's table, pocket mouths closed, jaws and all; e = 1, no friction.",
    notModelled:
      "Pockets, rolling friction, spin, throw, lossy bounces: only the break's collisions.",
    radius: R,
    walls,
    solids: walls.map((wall) => ({ kind: 'wall' as const, wall, thickness: 2 })),
    table,
    balls,
    duration: 2,
    wallRestitution: LAB_TABLE_RULES.cushionRestitution,
    ballRestitution: LAB_TABLE_RULES.ballRestitution,
  };
}

/** Builds scene `id` with its (fastest) ball at `speed` radii per second. */
export function buildScene(id: SceneId, speed: number): LabScene {
  if (!Number.isFinite(speed) || speed < 0) {
    throw new RangeError(`speed must be a finite number ≥ 0 (got ${speed})`);
  }
  switch (id) {
    case 'pong':
      return pong(speed);
    case 'bounce-house':
      return bounceHouse(speed);
    case 'paper-wall':
      return paperWall(speed);
    case 'wedge-5':
      return wedge(id, 5, speed);
    case 'wedge-15':
      return wedge(id, 15, speed);
    case 'wedge-30':
      return wedge(id, 30, speed);
    case 'grazing':
      return grazing(speed);
    case 'pool-break':
      return poolBreak(speed);
  }
  throw new RangeError(`unknown scene "${String(id)}" (one of ${SCENE_IDS.join(', ')})`);
}
