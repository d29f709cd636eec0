/** The overlay numbers the renderer draws and the side panel lists, all computed here. */
import {
  type Vec2,
  add,
  circleHitsSegment,
  closestPointOnSegment,
  length,
  scale,
  sub,
} from '../../physics';
import { type WorksheetHooks, normalDistance, resolveHooks } from './hooks';
import { type WorksheetState, allWalls } from './state';

export type WorksheetOverlay = Readonly<{
  wallVec: Vec2; // b − a (or the student's wallVector)
  wallCentre: Vec2; // (a + b) / 2
  normal: Vec2 | null; // normalize(perpendicular(b − a)), the worksheet's normalVec (or the student's)
  closest: Vec2; // the point of the wall segment nearest the ball
  /** |ball − closest|: the distance to the wall segment, what the physics tests. */
  distance: number;
  /**
   * n·(p − centre): the signed distance from the wall's infinite line along the normal, what the
   * worksheet's IsCollidingWith tests. Equal in size to `distance` while the ball is beside the
   * wall; past an end it stays small while `distance` grows. null when the wall has no normal.
   */
  normalDistance: number | null;
  radius: number;
  vi: Vec2 | null; // the last bounce's vectors, null before the first bounce
  negVi: Vec2 | null;
  projection: Vec2 | null;
  twoP: Vec2 | null;
  vf: Vec2 | null;
  contact: Vec2 | null;
  bounceNormal: Vec2 | null; // unit, wall → ball, at the last bounce
}>;

/** The overlay data for the handled wall and the last bounce (with the student's vectors, if any). */
export function worksheetOverlay(state: WorksheetState, hooks?: WorksheetHooks): WorksheetOverlay {
  const h = resolveHooks(hooks);
  const w = state.wall;
  const wallVec = h.wallVector(w);
  let normal: Vec2 | null = null;
  if (wallVec.x !== 0 || wallVec.y !== 0 || hooks?.normalVector) normal = h.normalVector(w);
  if (normal && normal.x === 0 && normal.y === 0) normal = null;
  const closest = closestPointOnSegment(state.ball.position, w);
  const b = state.lastBounce;
  return {
    wallVec,
    wallCentre: scale(add(w.a, w.b), 0.5),
    normal,
    closest,
    distance: length(sub(state.ball.position, closest)),
    normalDistance: normal ? normalDistance(state.ball.position, w, normal) : null,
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

/**
 * Indexes of the walls the ball touches or overlaps now: distance to the segment ≤ radius, or the
 * student's IsCollidingWith when given.
 */
export function collidingWalls(state: WorksheetState, hooks?: WorksheetHooks): readonly number[] {
  const test = hooks?.isCollidingWith ? resolveHooks(hooks).isCollidingWith : null;
  const c = { center: state.ball.position, radius: state.ball.radius };
  const out: number[] = [];
  allWalls(state).forEach((w, i) => {
    if (test ? test(state.ball, w) : circleHitsSegment(c, w)) out.push(i);
  });
  return out;
}
