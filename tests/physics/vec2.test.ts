import { describe, expect, it } from 'vitest';
import {
  hypot,
  add,
  bounce,
  cross,
  dot,
  length,
  normalize,
  perpendicular,
  project,
  reflect,
  scale,
  sub,
  vec2,
} from '../../src/physics';
import '../matchers';

describe('vector basics', () => {
  it('builds, adds, subtracts and scales', () => {
    expect(vec2(1, 2)).toBeVec(1, 2);
    expect(add(vec2(1, 2), vec2(3, -5))).toBeVec(4, -3);
    expect(sub(vec2(1, 2), vec2(3, -5))).toBeVec(-2, 7);
    expect(scale(vec2(1, -2), -3)).toBeVec(-3, 6);
  });

  it('dot and cross follow the contract (cross = a.x·b.y − a.y·b.x)', () => {
    expect(dot(vec2(1, 2), vec2(3, 4))).toBe(11);
    expect(cross(vec2(1, 0), vec2(0, 1))).toBe(1);
    expect(cross(vec2(0, 1), vec2(1, 0))).toBe(-1);
    expect(cross(vec2(2, 3), vec2(4, 6))).toBe(0);
  });

  it('length and normalize, the zero vector staying zero', () => {
    expect(length(vec2(3, 4))).toBe(5);
    expect(normalize(vec2(3, 4))).toBeVec(0.6, 0.8);
    expect(normalize(vec2(0, 0))).toBeVec(0, 0);
    expect(length(normalize(vec2(1e-200, 1e-200)))).toBeCloseTo(1, 12);
    expect(length(normalize(vec2(1e200, -1e200)))).toBeCloseTo(1, 12);
  });

  it('regression: normalize keeps subnormal vectors unit', () => {
    // The property test "a hit is a real touch" found a ball overlapping a wall by 5e−324 whose
    // contact normal came out as (−1, 1): x / hypot(x, y) has no precision left for subnormal
    // numbers. unitOrNull now divides by the larger component first.
    expect(length(normalize(vec2(-5e-324, 5e-324)))).toBeCloseTo(1, 12);
    expect(normalize(vec2(-5e-324, 5e-324))).toBeVec(-Math.SQRT1_2, Math.SQRT1_2);
  });

  it('perpendicular is (−y, x), counter-clockwise like Unity Vector2.Perpendicular', () => {
    expect(perpendicular(vec2(1, 0))).toBeVec(0, 1);
    expect(perpendicular(vec2(0, 1))).toBeVec(-1, 0);
    expect(perpendicular(vec2(2, 3))).toBeVec(-3, 2);
  });

  it('project onto a non-unit vector, and onto zero gives zero', () => {
    expect(project(vec2(3, 4), vec2(2, 0))).toBeVec(3, 0);
    expect(project(vec2(1, 1), vec2(0, 5))).toBeVec(0, 1);
    expect(project(vec2(1, 1), vec2(0, 0))).toBeVec(0, 0);
    expect(project(vec2(2, 0), vec2(1, 1))).toBeVec(1, 1);
  });
});

describe('reflect (the worksheet: vf = vi + 2·proj(−vi, n))', () => {
  it('bounces a ball straight back off a wall it hits head-on', () => {
    expect(reflect(vec2(0, -3), vec2(0, 1))).toBeVec(0, 3);
  });

  it('keeps the tangential part at 45°', () => {
    expect(reflect(vec2(1, -1), vec2(0, 1))).toBeVec(1, 1);
  });

  it('does not need a unit normal', () => {
    expect(reflect(vec2(1, -1), vec2(0, 7))).toBeVec(1, 1);
    expect(reflect(vec2(2, 0), vec2(-3, -3))).toBeVec(0, -2);
  });

  it('matches the worksheet steps on an angled wall', () => {
    // wall from bottom (0,0) to top (1,2): perp = (−2, 1), n = perp/√5
    const vi = vec2(3, -1);
    const n = normalize(perpendicular(vec2(1, 2)));
    const P = project(scale(vi, -1), n);
    const vf = add(vi, scale(P, 2));
    expect(reflect(vi, n)).toBeVec(vf.x, vf.y);
    expect(length(vf)).toBeCloseTo(length(vi), 12);
    // vi·n = −7/√5, so P = (7/5)·(−2, 1)/… = (−2.8, 1.4) and vf = (−2.6, 1.8)
    expect(P).toBeVec(-2.8, 1.4);
    expect(vf).toBeVec(-2.6, 1.8);
  });

  it('a velocity along the wall is unchanged', () => {
    expect(reflect(vec2(4, 0), vec2(0, 1))).toBeVec(4, 0);
  });
});

describe('bounce with restitution: v − (1 + e)(v·n)n', () => {
  it('e = 1 equals reflect', () => {
    const v = vec2(2.5, -1.25);
    const n = normalize(vec2(1, 3));
    const r = reflect(v, n);
    expect(bounce(v, n, 1)).toBeVec(r.x, r.y);
  });

  it('e = 0 removes the normal part and keeps the tangent', () => {
    expect(bounce(vec2(3, -4), vec2(0, 1), 0)).toBeVec(3, 0);
  });

  it('e = 0.5 halves the normal part', () => {
    expect(bounce(vec2(3, -4), vec2(0, 1), 0.5)).toBeVec(3, 2);
  });
});

describe('hypot (V8 Math.hypot, bit for bit, without the call)', () => {
  it('agrees with Math.hypot over every magnitude, signs, zeros and non-finite values', () => {
    // A seeded spread of exponents from subnormal to near overflow, both signs, plus the edge
    // values; Object.is, so −0, NaN and every last bit count.
    let seed = 12345;
    const random = () => {
      seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
      return seed / 2 ** 32;
    };
    const edges = [0, -0, 1, -1, 5e-324, -5e-324, 1.7976931348623157e308, Infinity, -Infinity, NaN];
    const values: number[] = [...edges];
    for (let k = 0; k < 4000; k++) {
      const e = Math.floor(random() * 2098) - 1074;
      values.push((random() < 0.5 ? -1 : 1) * (1 + random()) * 2 ** e);
    }
    let compared = 0;
    for (let i = 0; i < values.length; i++) {
      for (let j = i % 50; j < values.length; j += 50) {
        const x = values[i]!;
        const y = values[j]!;
        if (!Object.is(hypot(x, y), Math.hypot(x, y))) {
          throw new Error(`hypot(${x}, ${y}) = ${hypot(x, y)}, Math.hypot = ${Math.hypot(x, y)}`);
        }
        compared++;
      }
    }
    expect(compared).toBeGreaterThan(300_000);
    // Close magnitudes too: the scaled squares then both matter to the last bit.
    let differ = 0;
    for (let k = 0; k < 100_000; k++) {
      const x = (random() - 0.5) * 20;
      const y = (random() - 0.5) * 20;
      if (!Object.is(hypot(x, y), Math.hypot(x, y))) differ++;
    }
    expect(differ).toBe(0);
  });
});
