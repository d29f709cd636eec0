/** Closest points, distances and overlap tests (Ericson, Real-Time Collision Detection, §5.1). */
import type { Aabb, Circle, Segment } from './shapes';
import type { Vec2 } from './vec2';

/**
 * The point of segment ab nearest to p. Ericson §5.1.2: with d = b − a, the nearest point of the
 * infinite line is a + t·d where dot(p − a − t·d, d) = 0, so t = dot(p − a, d) / dot(d, d);
 * clamping t to [0, 1] keeps it on the segment (t = 0: end a, t = 1: end b, between: interior).
 * A zero-length segment is the point a.
 */
export function closestPointOnSegment(p: Vec2, s: Segment): Vec2 {
  const t = segmentParameter(p, s);
  return { x: s.a.x + t * (s.b.x - s.a.x), y: s.a.y + t * (s.b.y - s.a.y) };
}

/** The clamped parameter t ∈ [0, 1] of the point of s nearest to p (see closestPointOnSegment). */
export function segmentParameter(p: Vec2, s: Segment): number {
  const dx = s.b.x - s.a.x;
  const dy = s.b.y - s.a.y;
  const dd = dx * dx + dy * dy;
  if (dd === 0) return 0;
  const t = ((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / dd;
  return t < 0 ? 0 : t > 1 ? 1 : t;
}

/** The distance from p to the nearest point of segment s. */
export function distanceToSegment(p: Vec2, s: Segment): number {
  const q = closestPointOnSegment(p, s);
  return Math.hypot(p.x - q.x, p.y - q.y);
}

/** The worksheet's IsCollidingWith: true when the circle touches or overlaps the segment (distance ≤ radius). */
export function circleHitsSegment(c: Circle, s: Segment): boolean {
  return distanceToSegment(c.center, s) <= c.radius;
}

/** The point of the box nearest to p: each coordinate clamped to the box (Ericson §5.1.3). */
export function closestPointOnAabb(p: Vec2, box: Aabb): Vec2 {
  return {
    x: Math.min(Math.max(p.x, box.min.x), box.max.x),
    y: Math.min(Math.max(p.y, box.min.y), box.max.y),
  };
}

/** The distance from p to the box (0 inside it). */
export function distanceToAabb(p: Vec2, box: Aabb): number {
  const q = closestPointOnAabb(p, box);
  return Math.hypot(p.x - q.x, p.y - q.y);
}

/** True when the circle touches or overlaps the box (distance from the centre to the box ≤ radius). */
export function circleHitsAabb(c: Circle, box: Aabb): boolean {
  return distanceToAabb(c.center, box) <= c.radius;
}

/** True when the two circles touch or overlap (|ca − cb| ≤ ra + rb). */
export function circlesOverlap(a: Circle, b: Circle): boolean {
  return Math.hypot(a.center.x - b.center.x, a.center.y - b.center.y) <= a.radius + b.radius;
}
