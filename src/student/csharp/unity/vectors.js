/*
 * Unity's Vector2 and Vector3 in plain JavaScript, for the student's own sealed realm (see
 * engine.js, which ends the runtime; compile.ts joins the two inside one function and calls it
 * `$U`). Semantics follow Unity's C# source (UnityCsReference, Runtime/Export/Math/Vector2.cs and
 * Vector3.cs): `float` is IEEE single precision, so every float result is rounded with
 * Math.fround, as Unity's x64 players compute it (SSE, one rounding per operation; a double
 * product or sum of two floats rounded once is the correctly rounded float result). Vectors are
 * values (C# structs): a vector here is never changed after it is made; the compiler turns
 * `v.x = 3` into `v = V2.withX(v, 3)`.
 */
/* global Mathf */
/* exported Vector2, Vector3, V2, V3, f, floatText, FLOAT_EPSILON */
'use strict';

const f = Math.fround;
/** Vector2.kEpsilon / Vector3.kEpsilon: 1e-5f. */
const kEpsilon = f(0.00001);
/** Mathf.Epsilon: the smallest positive float (a denormal; FloatMinDenormal). */
const FLOAT_EPSILON = f(1.401298e-45);

/** C#'s float.ToString() in Unity's Mono: up to 7 significant digits ("G" format). */
function floatText(x) {
  if (Number.isNaN(x)) return 'NaN';
  if (x === Infinity) return 'Infinity';
  if (x === -Infinity) return '-Infinity';
  if (x === 0) return '0';
  const s = String(Number(x.toPrecision(7)));
  return s.replace(/e\+?(-?)(\d+)$/, (_m, sign, d) => `E${sign || '+'}${d.padStart(2, '0')}`);
}
/** Vector2.ToString(): two decimals per component, "(1.00, 2.50)". */
const fixed2 = (x) => (Number.isFinite(x) ? (x === 0 ? 0 : x).toFixed(2) : floatText(x));

class Vector2 {
  constructor(x, y) {
    this.x = f(x);
    this.y = f(y);
  }
  get magnitude() {
    return f(Math.sqrt(f(f(this.x * this.x) + f(this.y * this.y))));
  }
  get sqrMagnitude() {
    return f(f(this.x * this.x) + f(this.y * this.y));
  }
  /** Unity's Normalize(): divide by the magnitude when it is above kEpsilon, else zero. */
  get normalized() {
    const m = this.magnitude;
    return m > kEpsilon ? new Vector2(this.x / m, this.y / m) : new Vector2(0, 0);
  }
  toString() {
    return `(${fixed2(this.x)}, ${fixed2(this.y)})`;
  }
  static get zero() {
    return new Vector2(0, 0);
  }
  static get one() {
    return new Vector2(1, 1);
  }
  static get up() {
    return new Vector2(0, 1);
  }
  static get down() {
    return new Vector2(0, -1);
  }
  static get left() {
    return new Vector2(-1, 0);
  }
  static get right() {
    return new Vector2(1, 0);
  }
  /** (−y, x): a quarter turn counter-clockwise. */
  static Perpendicular(v) {
    return new Vector2(-v.y, v.x);
  }
  static Dot(a, b) {
    return f(f(a.x * b.x) + f(a.y * b.y));
  }
  static Distance(a, b) {
    const dx = f(a.x - b.x);
    const dy = f(a.y - b.y);
    return f(Math.sqrt(f(f(dx * dx) + f(dy * dy))));
  }
  /** −2 (n·d) n + d. */
  static Reflect(d, n) {
    const k = f(f(-2) * Vector2.Dot(n, d));
    return new Vector2(f(k * n.x) + d.x, f(k * n.y) + d.y);
  }
  static Lerp(a, b, t) {
    t = Mathf.Clamp01(t);
    return new Vector2(a.x + f(f(b.x - a.x) * t), a.y + f(f(b.y - a.y) * t));
  }
  static LerpUnclamped(a, b, t) {
    return new Vector2(a.x + f(f(b.x - a.x) * t), a.y + f(f(b.y - a.y) * t));
  }
  static Min(a, b) {
    return new Vector2(Math.min(a.x, b.x), Math.min(a.y, b.y));
  }
  static Max(a, b) {
    return new Vector2(Math.max(a.x, b.x), Math.max(a.y, b.y));
  }
  static Scale(a, b) {
    return new Vector2(a.x * b.x, a.y * b.y);
  }
  static ClampMagnitude(v, max) {
    const sq = v.sqrMagnitude;
    if (sq > f(max * max)) {
      const m = f(Math.sqrt(sq));
      return new Vector2(f(f(v.x / m) * max), f(f(v.y / m) * max));
    }
    return v;
  }
  /** The unsigned angle in degrees (Unity clamps the cosine and returns 0 for a zero vector). */
  static Angle(a, b) {
    const d = f(Math.sqrt(f(a.sqrMagnitude * b.sqrMagnitude)));
    if (d < f(1e-15)) return 0;
    const c = Mathf.Clamp(f(Vector2.Dot(a, b) / d), -1, 1);
    return f(f(Math.acos(c)) * Mathf.Rad2Deg);
  }
  static SignedAngle(a, b) {
    const u = Vector2.Angle(a, b);
    const s = Mathf.Sign(f(f(a.x * b.y) - f(a.y * b.x)));
    return f(u * s);
  }
}

class Vector3 {
  constructor(x, y, z) {
    this.x = f(x);
    this.y = f(y);
    this.z = f(z === undefined ? 0 : z);
  }
  get sqrMagnitude() {
    return f(f(f(this.x * this.x) + f(this.y * this.y)) + f(this.z * this.z));
  }
  get magnitude() {
    return f(Math.sqrt(this.sqrMagnitude));
  }
  get normalized() {
    const m = this.magnitude;
    return m > kEpsilon ? new Vector3(this.x / m, this.y / m, this.z / m) : new Vector3(0, 0, 0);
  }
  toString() {
    return `(${fixed2(this.x)}, ${fixed2(this.y)}, ${fixed2(this.z)})`;
  }
  static get zero() {
    return new Vector3(0, 0, 0);
  }
  static get one() {
    return new Vector3(1, 1, 1);
  }
  static get up() {
    return new Vector3(0, 1, 0);
  }
  static get down() {
    return new Vector3(0, -1, 0);
  }
  static get left() {
    return new Vector3(-1, 0, 0);
  }
  static get right() {
    return new Vector3(1, 0, 0);
  }
  static get forward() {
    return new Vector3(0, 0, 1);
  }
  static get back() {
    return new Vector3(0, 0, -1);
  }
  static Dot(a, b) {
    return f(f(f(a.x * b.x) + f(a.y * b.y)) + f(a.z * b.z));
  }
  static Cross(a, b) {
    return new Vector3(
      f(a.y * b.z) - f(a.z * b.y),
      f(a.z * b.x) - f(a.x * b.z),
      f(a.x * b.y) - f(a.y * b.x),
    );
  }
  static Distance(a, b) {
    return V3.sub(a, b).magnitude;
  }
  static Normalize(v) {
    return v.normalized;
  }
  /** The part of v along n: (v·n / n·n) n; zero when n·n < Mathf.Epsilon. */
  static Project(v, n) {
    const sq = Vector3.Dot(n, n);
    if (sq < FLOAT_EPSILON) return new Vector3(0, 0, 0);
    const d = Vector3.Dot(v, n);
    return new Vector3(f(f(n.x * d) / sq), f(f(n.y * d) / sq), f(f(n.z * d) / sq));
  }
  static ProjectOnPlane(v, n) {
    return V3.sub(v, Vector3.Project(v, n));
  }
  static Reflect(d, n) {
    const k = f(f(-2) * Vector3.Dot(n, d));
    return new Vector3(f(k * n.x) + d.x, f(k * n.y) + d.y, f(k * n.z) + d.z);
  }
  static Lerp(a, b, t) {
    t = Mathf.Clamp01(t);
    return new Vector3(
      a.x + f(f(b.x - a.x) * t),
      a.y + f(f(b.y - a.y) * t),
      a.z + f(f(b.z - a.z) * t),
    );
  }
}

/** The operators and conversions the compiler calls for Vector2 (C#'s operator overloads). */
const V2 = {
  add: (a, b) => new Vector2(a.x + b.x, a.y + b.y),
  sub: (a, b) => new Vector2(a.x - b.x, a.y - b.y),
  mul: (a, b) => new Vector2(a.x * b.x, a.y * b.y),
  div: (a, b) => new Vector2(a.x / b.x, a.y / b.y),
  scale: (a, k) => new Vector2(a.x * k, a.y * k),
  divide: (a, k) => new Vector2(a.x / k, a.y / k),
  neg: (a) => new Vector2(-a.x, -a.y),
  /** Unity's ==: the squared distance below kEpsilon² (false with a NaN). */
  eq: (a, b) => {
    const dx = f(a.x - b.x);
    const dy = f(a.y - b.y);
    return f(f(dx * dx) + f(dy * dy)) < f(kEpsilon * kEpsilon);
  },
  withX: (a, x) => new Vector2(x, a.y),
  withY: (a, y) => new Vector2(a.x, y),
  /** The implicit Vector3 → Vector2 conversion: z is dropped. */
  fromV3: (a) => new Vector2(a.x, a.y),
};
const V3 = {
  add: (a, b) => new Vector3(a.x + b.x, a.y + b.y, a.z + b.z),
  sub: (a, b) => new Vector3(a.x - b.x, a.y - b.y, a.z - b.z),
  scale: (a, k) => new Vector3(a.x * k, a.y * k, a.z * k),
  divide: (a, k) => new Vector3(a.x / k, a.y / k, a.z / k),
  neg: (a) => new Vector3(-a.x, -a.y, -a.z),
  eq: (a, b) => {
    const dx = f(a.x - b.x);
    const dy = f(a.y - b.y);
    const dz = f(a.z - b.z);
    return f(f(f(dx * dx) + f(dy * dy)) + f(dz * dz)) < f(kEpsilon * kEpsilon);
  },
  withX: (a, x) => new Vector3(x, a.y, a.z),
  withY: (a, y) => new Vector3(a.x, y, a.z),
  withZ: (a, z) => new Vector3(a.x, a.y, z),
  /** The implicit Vector2 → Vector3 conversion: z = 0. */
  fromV2: (a) => new Vector3(a.x, a.y, 0),
};
