/** Shapes, wall helpers and overlap tests. Conventions: a segment runs from `a` (the worksheet's
 * "bottom") to `b` ("top"); a segment is treated as a capsule (it has round ends). */
import { type Vec2, normalize, perpendicular, sub } from './vec2';

/** A wall segment from a (the worksheet's `bottom`) to b (`top`). */
export type Segment = Readonly<{ a: Vec2; b: Vec2 }>;
/** A circle (a ball's outline). */
export type Circle = Readonly<{ center: Vec2; radius: number }>;
/** An axis-aligned box with min ≤ max on both axes. */
export type Aabb = Readonly<{ min: Vec2; max: Vec2 }>;

/** The segment from a to b. */
export function segment(a: Vec2, b: Vec2): Segment {
  return { a, b };
}

/** The worksheet's wallVec: b − a, the vector from the bottom handle to the top one. */
export function wallVector(wall: Segment): Vec2 {
  return sub(wall.b, wall.a);
}

/** The wall's centre (a + b) / 2. */
export function wallCenter(wall: Segment): Vec2 {
  return { x: (wall.a.x + wall.b.x) / 2, y: (wall.a.y + wall.b.y) / 2 };
}

/**
 * The worksheet's normalVec: normalize(perpendicular(b − a)), the unit normal on the left of the
 * wall going from a to b. A wall with a = b has no direction: RangeError.
 */
export function wallNormal(wall: Segment): Vec2 {
  const v = sub(wall.b, wall.a);
  if (v.x === 0 && v.y === 0) {
    throw new RangeError('wallNormal: the wall has zero length (a = b), so it has no normal');
  }
  return normalize(perpendicular(v));
}
