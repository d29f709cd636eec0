/**
 * The pool table's geometry: a 9-foot table's playing area (2.54 m × 1.27 m, 2:1), six pockets,
 * cushions as segments, and angled pocket jaws (the non-axis-aligned cushions of the worksheet's
 * Part 3, for real). Metres, y up, the origin at the table's centre.
 *
 * The playing area is a convex polygon: the cushion noses, with each pocket's mouth as an edge
 * (corners cut diagonally, side mouths on the long edges). A ball whose centre crosses a mouth
 * edge drops into that pocket; a ball whose centre crosses a cushion edge has tunnelled through
 * the cushion and escaped — which must never happen with the 'swept' method.
 */
import { type Segment, type Vec2, atan2Det, cosDet, sinDet } from '../../physics';

/** Table sizes (WPA 9-foot table; ball 57.15 mm). */
export type TableDimensions = Readonly<{
  length: number; // playing length between cushion noses (x)
  width: number; // playing width (y)
  ballRadius: number;
  cornerMouth: number; // distance between the two jaw tips of a corner pocket
  sideMouth: number; // distance between the two jaw tips of a side pocket
  cornerJawAngle: number; // degrees between cushion nose and jaw, inside the table (~142°)
  sideJawAngle: number; // same for side pockets (~104°)
  jawLength: number; // length of each jaw segment
}>;

export const DEFAULT_DIMENSIONS: TableDimensions = {
  length: 2.54,
  width: 1.27,
  ballRadius: 0.028575,
  cornerMouth: 0.116,
  sideMouth: 0.13,
  cornerJawAngle: 142,
  sideJawAngle: 104,
  jawLength: 0.06,
};

export type Pocket = Readonly<{
  index: number;
  name: string;
  mouth: Segment; // the edge of the playing area a ball's centre crosses to drop
  center: Vec2; // where the hole is drawn (and pocketed balls rest)
  holeRadius: number;
}>;

/** One edge of the playing-area polygon (counter-clockwise). */
export type AreaEdge = Readonly<{ a: Vec2; b: Vec2; pocket: number | null }>;

export type TableGeometry = Readonly<{
  dimensions: TableDimensions;
  cushions: readonly Segment[]; // 6 cushion noses then 12 jaws; what the balls bounce off
  cushionKinds: readonly ('cushion' | 'jaw')[];
  pockets: readonly Pocket[];
  area: readonly AreaEdge[]; // convex, counter-clockwise
  headSpot: Vec2; // where the cue ball starts (and returns on a scratch)
  footSpot: Vec2; // where the rack's apex ball sits
}>;

const DEG = Math.PI / 180;

/** The unit vector at `angle` radians from the +x axis (deterministic trig: the same bits in every browser). */
function dir(angle: number): Vec2 {
  return { x: cosDet(angle), y: sinDet(angle) };
}

/**
 * Builds the table. Jaws: at each cushion end the nose turns outward into the pocket by
 * (180° − jaw angle) from the cushion's direction, so a jaw angle above 90° (side) or 135°
 * (corner) makes the channel narrow toward the hole, as on a real table.
 */
export function buildTable(dims: TableDimensions = DEFAULT_DIMENSIONS): TableGeometry {
  const hx = dims.length / 2;
  const hy = dims.width / 2;
  const d = dims.cornerMouth / Math.SQRT2; // corner cut along each cushion
  const s = dims.sideMouth / 2;
  // Polygon vertices, counter-clockwise, from the bottom cushion just right of the bottom-left pocket.
  const v: Vec2[] = [
    { x: -hx + d, y: -hy },
    { x: -s, y: -hy },
    { x: s, y: -hy },
    { x: hx - d, y: -hy },
    { x: hx, y: -hy + d },
    { x: hx, y: hy - d },
    { x: hx - d, y: hy },
    { x: s, y: hy },
    { x: -s, y: hy },
    { x: -hx + d, y: hy },
    { x: -hx, y: hy - d },
    { x: -hx, y: -hy + d },
  ];
  const at = (i: number): Vec2 => v[((i % 12) + 12) % 12] as Vec2;
  // Edges 0,2,4,... are cushions; 1,3,5,... are mouths (pockets in this order).
  const pocketNames = [
    'bottom side',
    'bottom-right corner',
    'top-right corner',
    'top side',
    'top-left corner',
    'bottom-left corner',
  ];
  const off = dims.ballRadius * 0.9;
  const pocketCenters: Vec2[] = [
    { x: 0, y: -hy - off * 1.3 },
    { x: hx + off, y: -hy - off },
    { x: hx + off, y: hy + off },
    { x: 0, y: hy + off * 1.3 },
    { x: -hx - off, y: hy + off },
    { x: -hx - off, y: -hy - off },
  ];
  const area: AreaEdge[] = [];
  const cushions: Segment[] = [];
  const kinds: ('cushion' | 'jaw')[] = [];
  const pockets: Pocket[] = [];
  for (let e = 0; e < 12; e++) {
    const a = at(e);
    const b = at(e + 1);
    const isMouth = e % 2 === 1;
    const pocket = isMouth ? (e - 1) / 2 : null;
    area.push({ a, b, pocket });
    if (!isMouth) {
      cushions.push({ a, b });
      kinds.push('cushion');
    } else {
      const p = pocket as number;
      const side = p === 0 || p === 3;
      pockets.push({
        index: p,
        name: pocketNames[p] ?? `pocket ${p}`,
        mouth: { a, b },
        center: pocketCenters[p] ?? { x: 0, y: 0 },
        holeRadius: side ? dims.sideMouth * 0.5 : dims.cornerMouth * 0.55,
      });
    }
  }
  // Jaws: one at each end of each cushion, bending outward (clockwise of the cushion's
  // direction, since the polygon is counter-clockwise and outward is to the right).
  const jaws: Segment[] = [];
  for (let e = 0; e < 12; e += 2) {
    const a = at(e);
    const b = at(e + 1);
    const heading = atan2Det(b.y - a.y, b.x - a.x);
    // The mouth before this cushion (edge e − 1) and after it (edge e + 1).
    const before = (((e - 1 + 12) % 12) - 1) / 2;
    const after = (e + 1 - 1) / 2;
    const sideBefore = before === 0 || before === 3;
    const sideAfter = after === 0 || after === 3;
    const turnBefore = 180 - (sideBefore ? dims.sideJawAngle : dims.cornerJawAngle);
    const turnAfter = 180 - (sideAfter ? dims.sideJawAngle : dims.cornerJawAngle);
    // At b, going on in the heading direction and turning right (outward) by turnAfter.
    const db = dir(heading - turnAfter * DEG);
    jaws.push({ a: b, b: { x: b.x + db.x * dims.jawLength, y: b.y + db.y * dims.jawLength } });
    // At a, coming from the pocket: the jaw leaves a backward and turns outward by turnBefore.
    const da = dir(heading + Math.PI + turnBefore * DEG);
    jaws.push({ a: { x: a.x + da.x * dims.jawLength, y: a.y + da.y * dims.jawLength }, b: a });
  }
  for (const j of jaws) {
    cushions.push(j);
    kinds.push('jaw');
  }
  return {
    dimensions: dims,
    cushions,
    cushionKinds: kinds,
    pockets,
    area,
    headSpot: { x: -dims.length / 4, y: 0 },
    footSpot: { x: dims.length / 4, y: 0 },
  };
}

/**
 * True when p is inside the playing-area polygon (or on its boundary). Convex and
 * counter-clockwise, so inside means left of (or on) every edge: cross(b − a, p − a) ≥ 0.
 */
export function insideArea(geometry: TableGeometry, p: Vec2): boolean {
  for (const e of geometry.area) {
    const c = (e.b.x - e.a.x) * (p.y - e.a.y) - (e.b.y - e.a.y) * (p.x - e.a.x);
    if (c < 0) return false;
  }
  return true;
}

/**
 * Where a centre moving from p0 (inside) to p1 (outside) leaves the playing area: the edge it
 * crosses first. For each edge, solve p0 + s(p1 − p0) = a + u(b − a) with s, u ∈ [0, 1]
 * (Ericson §5.1.9.1 segment–segment intersection by 2D cross products) and keep the smallest s.
 * Falls back to the edge p1 is farthest outside of when no crossing is found (p0 already out).
 */
export function exitEdge(geometry: TableGeometry, p0: Vec2, p1: Vec2): AreaEdge {
  const rx = p1.x - p0.x;
  const ry = p1.y - p0.y;
  let best: AreaEdge | null = null;
  let bestS = Infinity;
  for (const e of geometry.area) {
    const ex = e.b.x - e.a.x;
    const ey = e.b.y - e.a.y;
    const denom = rx * ey - ry * ex; // cross(r, e)
    if (denom === 0) continue;
    const qx = e.a.x - p0.x;
    const qy = e.a.y - p0.y;
    const sParam = (qx * ey - qy * ex) / denom; // cross(q, e) / cross(r, e)
    const uParam = (qx * ry - qy * rx) / denom; // cross(q, r) / cross(r, e)
    if (sParam >= 0 && sParam <= 1 && uParam >= 0 && uParam <= 1 && sParam < bestS) {
      bestS = sParam;
      best = e;
    }
  }
  if (best) return best;
  let worst = geometry.area[0] as AreaEdge;
  let worstC = Infinity;
  for (const e of geometry.area) {
    const len = Math.hypot(e.b.x - e.a.x, e.b.y - e.a.y);
    const c = ((e.b.x - e.a.x) * (p1.y - e.a.y) - (e.b.y - e.a.y) * (p1.x - e.a.x)) / len;
    if (c < worstC) {
      worstC = c;
      worst = e;
    }
  }
  return worst;
}
