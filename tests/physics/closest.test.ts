import { describe, expect, it } from 'vitest';
import {
  circleHitsAabb,
  circleHitsSegment,
  closestPointOnSegment,
  distanceToSegment,
  vec2,
  wallCenter,
  wallNormal,
  wallVector,
} from '../../src/physics';
import '../matchers';

const wall = { a: vec2(0, 0), b: vec2(4, 0) };

describe('walls (the worksheet\u2019s Wall2D)', () => {
  it('wallVector is top − bottom', () => {
    expect(wallVector({ a: vec2(1, 2), b: vec2(4, 6) })).toBeVec(3, 4);
  });

  it('wallNormal is the unit perpendicular on the left of bottom→top', () => {
    expect(wallNormal({ a: vec2(1, 2), b: vec2(4, 6) })).toBeVec(-0.8, 0.6);
    expect(wallNormal(wall)).toBeVec(0, 1);
  });

  it('wallNormal of a zero-length wall is a RangeError', () => {
    expect(() => wallNormal({ a: vec2(1, 1), b: vec2(1, 1) })).toThrow(RangeError);
  });

  it('wallCenter is the midpoint', () => {
    expect(wallCenter({ a: vec2(1, 2), b: vec2(3, 6) })).toBeVec(2, 4);
  });
});

describe('closestPointOnSegment (Ericson §5.1.2)', () => {
  it('interior: the foot of the perpendicular', () => {
    expect(closestPointOnSegment(vec2(1.5, 3), wall)).toBeVec(1.5, 0);
  });
  it('end a: before the start', () => {
    expect(closestPointOnSegment(vec2(-2, 1), wall)).toBeVec(0, 0);
  });
  it('end b: past the end', () => {
    expect(closestPointOnSegment(vec2(9, -1), wall)).toBeVec(4, 0);
  });
  it('a point on the segment is its own closest point', () => {
    expect(closestPointOnSegment(vec2(2, 0), wall)).toBeVec(2, 0);
  });
  it('a zero-length segment is a point', () => {
    expect(closestPointOnSegment(vec2(5, 5), { a: vec2(1, 1), b: vec2(1, 1) })).toBeVec(1, 1);
  });
  it('works on an angled wall', () => {
    const s = { a: vec2(0, 0), b: vec2(2, 2) };
    expect(closestPointOnSegment(vec2(0, 2), s)).toBeVec(1, 1);
  });
});

describe('distances and overlaps', () => {
  it('distanceToSegment in each region', () => {
    expect(distanceToSegment(vec2(2, 3), wall)).toBe(3);
    expect(distanceToSegment(vec2(-3, 4), wall)).toBe(5);
    expect(distanceToSegment(vec2(7, -4), wall)).toBe(5);
  });

  it('circleHitsSegment is distance ≤ radius: touching counts', () => {
    expect(circleHitsSegment({ center: vec2(2, 1), radius: 1 }, wall)).toBe(true);
    expect(circleHitsSegment({ center: vec2(2, 1.0000001), radius: 1 }, wall)).toBe(false);
    expect(circleHitsSegment({ center: vec2(2, 0.5), radius: 1 }, wall)).toBe(true);
    // near an end the segment is round (a capsule)
    expect(circleHitsSegment({ center: vec2(4.6, 0.6), radius: 1 }, wall)).toBe(true);
    expect(circleHitsSegment({ center: vec2(4.8, 0.8), radius: 1 }, wall)).toBe(false);
  });

  it('circleHitsAabb is distance to the box ≤ radius, corners round', () => {
    const box = { min: vec2(0, 0), max: vec2(2, 1) };
    expect(circleHitsAabb({ center: vec2(1, 0.5), radius: 0.1 }, box)).toBe(true); // inside
    expect(circleHitsAabb({ center: vec2(3, 0.5), radius: 1 }, box)).toBe(true); // touching a face
    expect(circleHitsAabb({ center: vec2(3, 0.5), radius: 0.99 }, box)).toBe(false);
    expect(circleHitsAabb({ center: vec2(2.7, 1.7), radius: 1 }, box)).toBe(true); // corner, d ≈ 0.99
    expect(circleHitsAabb({ center: vec2(2.8, 1.8), radius: 1 }, box)).toBe(false); // corner, d ≈ 1.13
  });
});
