/**
 * 2D vectors as plain readonly values. Every function returns a new value and never modifies
 * its inputs (Box2D v3 style: `b2LeftPerp(v)` returns `{ -v.y, v.x }`).
 */

/** A 2D vector or point, in world units. */
export type Vec2 = Readonly<{ x: number; y: number }>;

/** The vector (x, y). */
export function vec2(x: number, y: number): Vec2 {
  return { x, y };
}

/** The zero vector. */
export const ZERO: Vec2 = Object.freeze({ x: 0, y: 0 });

/** a + b. */
export function add(a: Vec2, b: Vec2): Vec2 {
  return { x: a.x + b.x, y: a.y + b.y };
}

/** a − b. */
export function sub(a: Vec2, b: Vec2): Vec2 {
  return { x: a.x - b.x, y: a.y - b.y };
}

/** v scaled by s. */
export function scale(v: Vec2, s: number): Vec2 {
  return { x: v.x * s, y: v.y * s };
}

/** a + s·b (multiply-add, like Box2D's b2MulAdd). */
export function mulAdd(a: Vec2, s: number, b: Vec2): Vec2 {
  return { x: a.x + s * b.x, y: a.y + s * b.y };
}

/** −v. */
export function negate(v: Vec2): Vec2 {
  return { x: -v.x, y: -v.y };
}

/** The dot product a·b = |a||b|cos θ. */
export function dot(a: Vec2, b: Vec2): number {
  return a.x * b.x + a.y * b.y;
}

/** The 2D cross product (z of the 3D one): a.x·b.y − a.y·b.x = |a||b|sin θ, positive when b is counter-clockwise of a. */
export function cross(a: Vec2, b: Vec2): number {
  return a.x * b.y - a.y * b.x;
}

/** The Euclidean length |v|. */
export function length(v: Vec2): number {
  return Math.hypot(v.x, v.y);
}

/**
 * √(x² + y²) as V8's Math.hypot computes it, bit for bit, without its call: the builtin copies
 * its arguments into a new array on every call (and the engine does not inline it), which in a
 * table step of sixteen balls was a tenth of the garbage. V8's algorithm (src/builtins/math.tq
 * MathHypot): Infinity if either is ±Infinity, else NaN if either is NaN, else 0 if both are 0;
 * otherwise each |a| is divided by the larger, m, and the squares summed with Kahan's
 * compensation, then √sum · m. For two numbers the first compensation is exactly 0, so the sum
 * is one addition of the two scaled squares (one of them exactly 1). Tested against Math.hypot
 * over every magnitude (tests/physics/vec2.test.ts).
 */
export function hypot(x: number, y: number): number {
  const ax = Math.abs(x);
  const ay = Math.abs(y);
  if (ax === Infinity || ay === Infinity) return Infinity;
  if (ax !== ax || ay !== ay) return NaN;
  const m = ax > ay ? ax : ay;
  if (m === 0) return 0;
  const nx = ax / m;
  const ny = ay / m;
  return Math.sqrt(nx * nx + ny * ny) * m;
}

/** |v|², cheaper than length when only comparing. */
export function lengthSquared(v: Vec2): number {
  return v.x * v.x + v.y * v.y;
}

/** |a − b|. */
export function distance(a: Vec2, b: Vec2): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}

/** v / |v|; the zero vector stays zero (Unity's Vector2.normalized does the same). */
export function normalize(v: Vec2): Vec2 {
  return unitOrNull(v.x, v.y) ?? ZERO;
}

/**
 * The unit vector along (x, y), or null for the zero vector. Dividing by the larger component
 * first keeps it unit even for subnormal inputs, where x / hypot(x, y) loses all precision
 * (found by a property test: (−5e−324, 5e−324) normalised to (−1, 1)).
 */
export function unitOrNull(x: number, y: number): Vec2 | null {
  const m = Math.max(Math.abs(x), Math.abs(y));
  if (m === 0 || !Number.isFinite(m)) return null;
  const sx = x / m;
  const sy = y / m;
  const len = Math.hypot(sx, sy);
  return { x: sx / len, y: sy / len };
}

/** v turned 90° counter-clockwise: (−y, x), like Unity's Vector2.Perpendicular and Box2D's b2LeftPerp. */
export function perpendicular(v: Vec2): Vec2 {
  return { x: -v.y, y: v.x };
}

/**
 * The vector projection of v onto `onto`: (v·onto / onto·onto)·onto, the component of v along
 * `onto`. Projecting onto the zero vector gives zero.
 */
export function project(v: Vec2, onto: Vec2): Vec2 {
  const oo = onto.x * onto.x + onto.y * onto.y;
  if (oo === 0) return ZERO;
  const k = (v.x * onto.x + v.y * onto.y) / oo;
  return { x: k * onto.x, y: k * onto.y };
}

/**
 * The worksheet's reflection: vf = vi + 2·P with P = proj(−vi, n). P is the part of −vi along
 * the normal, so adding it twice flips the normal component and keeps the tangential one:
 * vf = vi − 2(vi·n̂)n̂. `normal` need not be unit length (the projection divides by n·n).
 */
export function reflect(v: Vec2, normal: Vec2): Vec2 {
  const p = project(negate(v), normal);
  return { x: v.x + 2 * p.x, y: v.y + 2 * p.y };
}

/**
 * The velocity after a bounce with restitution e against a unit normal n:
 * v' = v − (1 + e)(v·n)n. The tangential part is kept, the normal part is reversed and scaled
 * by e; with e = 1 this equals reflect(v, n).
 */
export function bounce(v: Vec2, n: Vec2, e: number): Vec2 {
  const k = (1 + e) * (v.x * n.x + v.y * n.y);
  return { x: v.x - k * n.x, y: v.y - k * n.y };
}

/** The point a + t·(b − a). */
export function lerp(a: Vec2, b: Vec2, t: number): Vec2 {
  return { x: a.x + t * (b.x - a.x), y: a.y + t * (b.y - a.y) };
}

/** True when both components are finite numbers. */
export function isFiniteVec(v: Vec2): boolean {
  return Number.isFinite(v.x) && Number.isFinite(v.y);
}
