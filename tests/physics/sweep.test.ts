import { describe, expect, it } from 'vitest';
import {
  dot,
  sub,
  sweepCircleAabb,
  sweepCircleSegment,
  sweepCircles,
  vec2,
} from '../../src/physics';
import '../matchers';

const floor = { a: vec2(0, 0), b: vec2(10, 0) };
const ball = (x: number, y: number, radius = 1) => ({ center: vec2(x, y), radius });

describe('sweepCircleSegment (a capsule; Ericson §5.3.7)', () => {
  it('interior: falls straight onto the wall and touches when distance = radius', () => {
    const hit = sweepCircleSegment(ball(5, 3), vec2(0, -4), floor);
    expect(hit).not.toBeNull();
    expect(hit!.t).toBeCloseTo(0.5, 12); // travels 2 of 4 before the gap closes
    expect(hit!.point).toBeVec(5, 0);
    expect(hit!.normal).toBeVec(0, 1);
  });

  it('interior from below: the normal points toward the centre, away from the wall', () => {
    const hit = sweepCircleSegment(ball(5, -3), vec2(0, 4), floor);
    expect(hit!.t).toBeCloseTo(0.5, 12);
    expect(hit!.normal).toBeVec(0, -1);
  });

  it('an angled approach: t from the normal component only', () => {
    const hit = sweepCircleSegment(ball(2, 2), vec2(4, -2), floor);
    expect(hit!.t).toBeCloseTo(0.5, 12);
    expect(hit!.point).toBeVec(4, 0);
  });

  it('end a: a hit near an end gets the normal from the end point to the centre', () => {
    // moving right at height 0.6 toward end a: touches when (x−0)² + 0.6² = 1 → x = −0.8
    const hit = sweepCircleSegment(ball(-3, 0.6), vec2(4, 0), floor);
    expect(hit!.t).toBeCloseTo((3 - 0.8) / 4, 12);
    expect(hit!.point).toBeVec(0, 0);
    expect(hit!.normal).toBeVec(-0.8, 0.6);
  });

  it('end b: head-on into the far end', () => {
    const hit = sweepCircleSegment(ball(14, 0), vec2(-6, 0), floor);
    expect(hit!.t).toBeCloseTo(3 / 6, 12);
    expect(hit!.point).toBeVec(10, 0);
    expect(hit!.normal).toBeVec(1, 0);
  });

  it('tangent: grazing the wall (touching while moving parallel) is no hit', () => {
    expect(sweepCircleSegment(ball(-5, 1), vec2(20, 0), floor)).toBeNull();
    // grazing an end cap tangentially: passes at exactly distance r from end b
    expect(sweepCircleSegment(ball(11, -5), vec2(0, 10), floor)).toBeNull();
  });

  it('misses: stops short, passes beside, or moves away', () => {
    expect(sweepCircleSegment(ball(5, 3), vec2(0, -1.9), floor)).toBeNull();
    expect(sweepCircleSegment(ball(12, 3), vec2(0, -6), floor)).toBeNull();
    expect(sweepCircleSegment(ball(5, 3), vec2(0, 4), floor)).toBeNull();
  });

  it('touching at the start and approaching: t = 0', () => {
    const hit = sweepCircleSegment(ball(5, 1), vec2(0, -1), floor);
    expect(hit!.t).toBe(0);
    expect(hit!.normal).toBeVec(0, 1);
  });

  it('the broad phase never drops an exact touch, even far from the origin', () => {
    // The bounding-box pre-test is padded for round-off: a ball exactly touching a wall whose
    // box it only just reaches, at coordinates around 1e8, is still hit.
    const far = { a: vec2(1e8, 1e8), b: vec2(1e8 + 10, 1e8) };
    const hit = sweepCircleSegment(ball(1e8 + 5, 1e8 + 1), vec2(0, -1), far);
    expect(hit?.t).toBe(0);
    const corner = sweepCircleSegment(ball(1e8 - 1, 1e8), vec2(1, 0), far);
    expect(corner?.t).toBe(0);
    expect(sweepCircleSegment(ball(1e8 - 1.000001, 1e8), vec2(-1, 0), far)).toBeNull();
  });

  it('overlapping at the start and approaching: t = 0 with the normal toward the centre', () => {
    const hit = sweepCircleSegment(ball(5, 0.5), vec2(1, -1), floor);
    expect(hit!.t).toBe(0);
    expect(hit!.point).toBeVec(5, 0);
    expect(hit!.normal).toBeVec(0, 1);
  });

  it('overlapping and moving away, or sliding parallel: no hit (no sticking)', () => {
    expect(sweepCircleSegment(ball(5, 0.5), vec2(0, 3), floor)).toBeNull();
    expect(sweepCircleSegment(ball(5, 0.5), vec2(3, 0), floor)).toBeNull();
    expect(sweepCircleSegment(ball(5, 1), vec2(0, 0), floor)).toBeNull();
  });

  it('a centre exactly on the wall takes the face normal against the motion', () => {
    const hit = sweepCircleSegment(ball(5, 0), vec2(0, -1), floor);
    expect(hit!.t).toBe(0);
    expect(hit!.normal).toBeVec(0, 1);
    const up = sweepCircleSegment(ball(5, 0), vec2(0, 1), floor);
    expect(up!.normal).toBeVec(0, -1);
  });

  it('a zero-length segment is a point', () => {
    const dot0 = { a: vec2(3, 3), b: vec2(3, 3) };
    const hit = sweepCircleSegment(ball(0, 3), vec2(4, 0), dot0);
    expect(hit!.t).toBeCloseTo(0.5, 12);
    expect(hit!.point).toBeVec(3, 3);
    expect(hit!.normal).toBeVec(-1, 0);
    expect(sweepCircleSegment(ball(0, 5), vec2(4, 0), dot0)).toBeNull();
  });

  it('does not tunnel at absurd speed: a paper wall hit by a ball moving 1e6 radii', () => {
    const paper = { a: vec2(0, -1), b: vec2(0, 1) };
    const hit = sweepCircleSegment(ball(-2, 0, 0.01), vec2(1e4, 0), paper);
    expect(hit).not.toBeNull();
    expect(hit!.t * 1e4).toBeCloseTo(2 - 0.01, 9);
    expect(hit!.normal).toBeVec(-1, 0);
  });

  it('regression: a ball touching a wall to within rounding is hit at once, not let through', () => {
    // Found by fuzzing a triangular table: a ball driven into a 60° corner bounced off one wall
    // and headed straight into the other, which it touched at distance r + 5e−17 by the
    // closest-point test but r − 1e−17 by the line's signed distance. Neither branch claimed the
    // touch and the sweep said "no hit", so the ball sank 1e−7 into the wall. Now the interior
    // branch takes a touch over the interior as t = 0.
    const pts = [vec2(5, 0), vec2(-2.499999999999999, 4.330127018922194)];
    const wall = { a: pts[0]!, b: pts[1]! };
    const hit = sweepCircleSegment(
      { center: vec2(4.9, 0), radius: 0.05 },
      vec2(0.1463322614648004, 0.2534549116434876),
      wall,
    );
    expect(hit).not.toBeNull();
    expect(hit!.t).toBe(0);
    expect(hit!.normal).toBeVec(-0.5, -Math.sqrt(3) / 2);
  });

  it('the hit normal always opposes the motion (Excalibur-style convention pin)', () => {
    const hit = sweepCircleSegment(ball(1, 5), vec2(3, -9), floor)!;
    expect(dot(vec2(3, -9), hit.normal)).toBeLessThan(0);
    const centre = vec2(1 + 3 * hit.t, 5 - 9 * hit.t);
    expect(dot(sub(centre, hit.point), hit.normal)).toBeGreaterThan(0);
  });
});

describe('sweepCircleAabb (a rounded box)', () => {
  const box = { min: vec2(0, 0), max: vec2(2, 4) };

  it('face: hits the left face', () => {
    const hit = sweepCircleAabb(ball(-3, 2), vec2(4, 0), box);
    expect(hit!.t).toBeCloseTo(0.5, 12);
    expect(hit!.point).toBeVec(0, 2);
    expect(hit!.normal).toBeVec(-1, 0);
  });

  it('face: hits the top face', () => {
    const hit = sweepCircleAabb(ball(1, 7), vec2(0, -4), box);
    expect(hit!.t).toBeCloseTo(0.5, 12);
    expect(hit!.normal).toBeVec(0, 1);
  });

  it('corner: a diagonal approach to a corner is rounded', () => {
    const s = Math.SQRT1_2;
    const hit = sweepCircleAabb(ball(5, 7), vec2(-3, -3), box);
    // the centre is (2, 4) + (3, 3)(1 − t); it touches the corner when 3√2(1 − t) = 1
    expect(hit!.t).toBeCloseTo(1 - 1 / (3 * Math.SQRT2), 12);
    expect(hit!.point).toBeVec(2, 4);
    expect(hit!.normal).toBeVec(s, s);
  });

  it('passes a corner without touching: no hit', () => {
    expect(sweepCircleAabb(ball(3.8, 6), vec2(0, -10), box)).toBeNull();
  });

  it('starting inside the box and approaching the nearest face: t = 0', () => {
    const hit = sweepCircleAabb(ball(0.2, 2, 0.1), vec2(1, 0), box);
    expect(hit!.t).toBe(0);
    expect(hit!.normal).toBeVec(-1, 0);
    expect(sweepCircleAabb(ball(0.2, 2, 0.1), vec2(-1, 0), box)).toBeNull();
  });

  it('touching and moving away is no hit', () => {
    expect(sweepCircleAabb(ball(3, 2), vec2(1, 0), box)).toBeNull();
  });

  it('never lets a fast ball through a thin paddle', () => {
    const paddle = { min: vec2(0, -1), max: vec2(0.1, 1) };
    const hit = sweepCircleAabb(ball(-5, 0.3, 0.2), vec2(1e5, 0), paddle);
    expect(hit).not.toBeNull();
    expect(hit!.normal).toBeVec(-1, 0);
  });
});

describe('sweepCircles', () => {
  it('head-on: both move, touch when the gap closes', () => {
    const hit = sweepCircles(ball(0, 0), vec2(2, 0), ball(4, 0), vec2(-2, 0));
    expect(hit!.t).toBeCloseTo(0.5, 12); // centres 4 apart must close to 2, at 4 per unit t
    expect(hit!.normal).toBeVec(-1, 0); // from b toward a
    expect(hit!.point).toBeVec(2, 0); // on b, whose centre is at 3 then
  });

  it('a stationary target hit off-centre', () => {
    const hit = sweepCircles(ball(0, 1), vec2(10, 0), ball(5, 0), vec2(0, 0));
    // |(x−5, 1)| = 2 → x = 5 − √3
    expect(hit!.t).toBeCloseTo((5 - Math.sqrt(3)) / 10, 12);
    expect(hit!.normal).toBeVec(-Math.sqrt(3) / 2, 0.5);
  });

  it('moving together never touch; separating after contact is no hit', () => {
    expect(sweepCircles(ball(0, 0), vec2(1, 0), ball(3, 0), vec2(1, 0))).toBeNull();
    expect(sweepCircles(ball(0, 0), vec2(-1, 0), ball(2, 0), vec2(0, 0))).toBeNull();
  });

  it('overlapping and approaching: t = 0', () => {
    const hit = sweepCircles(ball(0, 0), vec2(1, 0), ball(1.5, 0), vec2(0, 0));
    expect(hit!.t).toBe(0);
    expect(hit!.normal).toBeVec(-1, 0);
  });

  it('grazing: tangent pass is no hit', () => {
    expect(sweepCircles(ball(-5, 2), vec2(10, 0), ball(0, 0), vec2(0, 0))).toBeNull();
  });
});

describe('radius 0 and bad shapes (issue 13 item 4)', () => {
  it('a radius-0 ball moving along a segment’s own line hits its near tip head-on', () => {
    // Regression: the tangent rule (discriminant 0 → sliding, no hit) also threw away the
    // point-meets-point case, so the point passed straight through the tip and along the wall.
    const hit = sweepCircleSegment(ball(-5, 0, 0), vec2(10, 0), floor);
    expect(hit).not.toBeNull();
    expect(hit!.t).toBe(0.5); // 5 of the 10 units of travel
    expect(hit!.point).toBeVec(0, 0);
    expect(hit!.normal).toBeVec(-1, 0);
    // From the far side it meets end b; along a diagonal the same (exact: the line y = x).
    expect(sweepCircleSegment(ball(14, 0, 0), vec2(-8, 0), floor)!.t).toBe(0.5);
    const diag = sweepCircleSegment(ball(-1, -1, 0), vec2(3, 3), { a: vec2(0, 0), b: vec2(1, 1) });
    expect(diag!.t).toBeCloseTo(1 / 3, 15);
    expect(diag!.normal).toBeVec(-Math.SQRT1_2, -Math.SQRT1_2);
  });

  it('a radius-0 ball crossing a segment hits where its path crosses, and misses beside it', () => {
    const hit = sweepCircleSegment(ball(3, 2, 0), vec2(0, -4), floor)!;
    expect(hit.t).toBe(0.5);
    expect(hit.point).toBeVec(3, 0);
    expect(hit.normal).toBeVec(0, 1);
    expect(sweepCircleSegment(ball(11, 2, 0), vec2(0, -4), floor)).toBeNull();
    // A point sliding along the segment itself, already on it: not approaching, no hit.
    expect(sweepCircleSegment(ball(3, 0, 0), vec2(2, 0), floor)).toBeNull();
  });

  it('two radius-0 balls meet only head-on on one line', () => {
    const hit = sweepCircles(ball(0, 0, 0), vec2(4, 0), ball(3, 0, 0), vec2(-2, 0))!;
    expect(hit.t).toBe(0.5); // the gap of 3 closes at 6 per unit time
    expect(hit.normal).toBeVec(-1, 0);
    expect(hit.point).toBeVec(2, 0);
    expect(sweepCircles(ball(0, 1e-9, 0), vec2(4, 0), ball(3, 0, 0), vec2(-2, 0))).toBeNull();
  });

  it('refuses a negative or NaN radius and non-finite coordinates with a RangeError naming the field', () => {
    expect(() => sweepCircleSegment(ball(0, 5, -1), vec2(0, -1), floor)).toThrow(
      /circle\.radius must be ≥ 0 \(got -1\)/,
    );
    expect(() => sweepCircleSegment(ball(0, 5, NaN), vec2(0, -1), floor)).toThrow(/circle\.radius/);
    expect(() => sweepCircleSegment(ball(0, 5), vec2(NaN, -1), floor)).toThrow(/motion\.x/);
    expect(() =>
      sweepCircleSegment(ball(0, 5), vec2(0, -1), { a: vec2(0, Infinity), b: vec2(1, 0) }),
    ).toThrow(/segment\.a\.y/);
    expect(() => sweepCircles(ball(0, 0), vec2(1, 0), ball(3, 0, -2), vec2(0, 0))).toThrow(
      /b\.radius/,
    );
    expect(() => sweepCircles(ball(0, 0), vec2(1, 0), ball(3, NaN), vec2(0, 0))).toThrow(
      /b\.center\.y/,
    );
    const box = { min: vec2(0, 0), max: vec2(2, 4) };
    expect(() => sweepCircleAabb(ball(-3, 1, -0.5), vec2(4, 0), box)).toThrow(/circle\.radius/);
    expect(() =>
      sweepCircleAabb(ball(-3, 1), vec2(4, 0), { min: vec2(0, 5), max: vec2(2, 4) }),
    ).toThrow(/box\.min\.y must be ≤ box\.max\.y \(got 5 > 4\)/);
    // Coordinates whose sum overflows cannot be swept: said so, not a silent null.
    expect(() =>
      sweepCircleSegment(ball(1e308, 1e308), vec2(1e308, 0), { a: vec2(0, 0), b: vec2(1, 0) }),
    ).toThrow(/too large/);
  });

  it('a box and its edges decide "touching" the same way (one test, not two)', () => {
    // Beside a face the box's test is |o| ≤ r on the one coordinate difference, the edge's s0;
    // beside a corner |o|² − r² ≤ 0, the edge's end test. A ball exactly r from a face or a
    // corner is touching for both, so it is hit at t = 0 when approaching and never at t > 0.
    const box = { min: vec2(0, 0), max: vec2(2, 4) };
    const face = sweepCircleAabb(ball(-1, 2), vec2(1, 0), box)!;
    expect(face.t).toBe(0);
    expect(face.normal).toBeVec(-1, 0);
    // (3, 4, 5): the corner (2, 4) is exactly 5 from the centre (5, 8).
    const corner = sweepCircleAabb({ center: vec2(5, 8), radius: 5 }, vec2(-1, -1), box)!;
    expect(corner.t).toBe(0);
    expect(corner.normal).toBeVec(0.6, 0.8);
    expect(sweepCircleAabb({ center: vec2(5, 8), radius: 5 }, vec2(1, 0), box)).toBeNull();
    expect(sweepCircleAabb(ball(-1, 2), vec2(-1, 0), box)).toBeNull();
  });
});
