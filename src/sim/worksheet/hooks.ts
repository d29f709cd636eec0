/**
 * The student-code hooks of the worksheet scene: the four functions the worksheet asks for
 * (Wall2D's wallVec and normalVec, Ball2D.IsCollidingWith, the collision response in
 * Table2D.Update). Each is optional; a missing one is the worksheet's own answer, built on the
 * hooks that were given (normalVector defaults to normalize(perpendicular(wallVector(wall))),
 * IsCollidingWith to the distance to the segment a → a + wallVector(wall)), so a student's
 * wallVector shows through everything that depends on it.
 *
 * A hook's result is checked: a NaN, an infinity or a non-boolean is a RangeError naming the
 * hook, never a silent NaN in the ball's position.
 */
import {
  type Ball,
  type Segment,
  type Vec2,
  add,
  closestPointOnSegment,
  dot,
  length,
  normalize,
  perpendicular,
  sub,
  wallCenter,
} from '../../physics';
import { bounceConstruction } from './bounce';

export type WorksheetHooks = Readonly<{
  /** The worksheet's wallVec: b − a (a = bottom, b = top). */
  wallVector?(wall: Segment): Vec2;
  /** The worksheet's normalVec: normalize(perpendicular(wallVec)). */
  normalVector?(wall: Segment): Vec2;
  /** Ball2D.IsCollidingWith(wall): true when the ball touches the wall. */
  isCollidingWith?(ball: Ball, wall: Segment): boolean;
  /** The collision response: the velocity after meeting the wall, from the velocity before. */
  collisionResponse?(vi: Vec2, wall: Segment): Vec2;
}>;

/** Every hook present: the given ones (checked) and the worksheet's answers for the rest. */
export type ResolvedHooks = Required<{
  [K in keyof WorksheetHooks]-?: NonNullable<WorksheetHooks[K]>;
}>;

/** True when the step must run the student's detection and response (move, then check). */
export function usesStudentStep(hooks: WorksheetHooks | undefined): boolean {
  return hooks?.isCollidingWith !== undefined || hooks?.collisionResponse !== undefined;
}

function checkedVec(name: string, v: unknown): Vec2 {
  if (typeof v !== 'object' || v === null) {
    throw new RangeError(`${name} returned ${String(v)}, not a vector {x, y}`);
  }
  const p = v as { x?: unknown; y?: unknown };
  if (
    typeof p.x !== 'number' ||
    !Number.isFinite(p.x) ||
    typeof p.y !== 'number' ||
    !Number.isFinite(p.y)
  ) {
    throw new RangeError(
      `${name} returned (${String(p.x)}, ${String(p.y)}): both parts must be finite numbers`,
    );
  }
  return { x: p.x, y: p.y };
}

/**
 * n·(p − centre): the signed distance from the wall's infinite line, measured along the normal
 * (the lecture's point–line distance, the worksheet's IsCollidingWith). Beside the wall it equals
 * the distance to the wall; past an end it stays small while the ball misses the wall, so the
 * built-in IsCollidingWith measures to the segment instead (docs/student.md);
 * the overlay shows both.
 */
export function normalDistance(ball: Vec2, wall: Segment, normal: Vec2): number {
  return dot(sub(ball, wallCenter(wall)), normal);
}

/** The hooks with the worksheet's answers filling the gaps, every result checked. */
export function resolveHooks(hooks: WorksheetHooks = {}): ResolvedHooks {
  const given = hooks;
  const wallVector = (wall: Segment): Vec2 =>
    given.wallVector ? checkedVec('wallVector', given.wallVector(wall)) : sub(wall.b, wall.a);
  const normalVector = (wall: Segment): Vec2 =>
    given.normalVector
      ? checkedVec('normalVector', given.normalVector(wall))
      : normalize(perpendicular(wallVector(wall)));
  const isCollidingWith = (ball: Ball, wall: Segment): boolean => {
    if (!given.isCollidingWith) {
      // The wall is the segment from a to a + wallVec (the wall itself for a right wallVec):
      // colliding when its nearest point is within the radius (touching counts).
      const end = add(wall.a, wallVector(wall));
      const q = closestPointOnSegment(ball.position, { a: wall.a, b: end });
      return length(sub(ball.position, q)) <= ball.radius;
    }
    const r: unknown = given.isCollidingWith(ball, wall);
    if (typeof r !== 'boolean')
      throw new RangeError(`isCollidingWith returned ${String(r)}, not true or false`);
    return r;
  };
  const collisionResponse = (vi: Vec2, wall: Segment): Vec2 =>
    given.collisionResponse
      ? checkedVec('collisionResponse', given.collisionResponse(vi, wall))
      : bounceConstruction(vi, normalVector(wall)).vf;
  return { wallVector, normalVector, isCollidingWith, collisionResponse };
}
