/* eslint-disable @typescript-eslint/no-unused-vars -- the file is one function, embedded as text (realm/script.ts) */
/**
 * Vector2 for the student's code, with Unity's names (Vector2.Perpendicular, .normalized,
 * Vector2.Dot, .magnitude, Vector2.Project as Unity's Vector3.Project), so a C# answer reads across
 * line by line. Offered, never required: every method also takes a plain {x, y}, and the checks
 * accept any object with numeric x and y.
 *
 * It lives in the student's worker, which must hold nothing of ours (realm/script.ts), so it
 * carries its own few lines of maths instead of importing src/physics; tests/app/student/
 * realm.test.ts checks them against src/physics on random vectors: perpendicular(v) = (−y, x),
 * project(v, onto) = (v·onto / onto·onto)·onto (0 onto the zero vector), normalize keeps the zero
 * vector zero (as Unity does) and divides by the larger component first, so a tiny vector still
 * comes out of length 1.
 */
class Vector2 {
  constructor(x, y) {
    this.x = x;
    this.y = y;
  }

  /** A Vector2 from any {x, y}. */
  static from(v) {
    return new Vector2(v.x, v.y);
  }

  static get zero() {
    return new Vector2(0, 0);
  }

  /** Unity's Vector2.Perpendicular: v turned 90° counter-clockwise, (−y, x). */
  static Perpendicular(v) {
    return new Vector2(-v.y, v.x);
  }

  /** Unity's Vector2.Dot: a·b. */
  static Dot(a, b) {
    return a.x * b.x + a.y * b.y;
  }

  /** Like Unity's Vector3.Project: the part of v along `onto`; onto = 0 gives 0. */
  static Project(v, onto) {
    const oo = onto.x * onto.x + onto.y * onto.y;
    if (oo === 0) return new Vector2(0, 0);
    const k = (v.x * onto.x + v.y * onto.y) / oo;
    return new Vector2(k * onto.x, k * onto.y);
  }

  /** Unity's Vector2.Distance: |a − b|. */
  static Distance(a, b) {
    return Math.hypot(a.x - b.x, a.y - b.y);
  }

  /** |v| (Unity's .magnitude). */
  get magnitude() {
    return Math.hypot(this.x, this.y);
  }

  /** |v|² (Unity's .sqrMagnitude). */
  get sqrMagnitude() {
    return this.x * this.x + this.y * this.y;
  }

  /** v / |v|; zero stays zero (Unity's .normalized). */
  get normalized() {
    const m = Math.max(Math.abs(this.x), Math.abs(this.y));
    if (m === 0 || !Number.isFinite(m)) return new Vector2(0, 0);
    const sx = this.x / m;
    const sy = this.y / m;
    const len = Math.hypot(sx, sy);
    return new Vector2(sx / len, sy / len);
  }

  /** C#'s `a + b`. */
  plus(v) {
    return new Vector2(this.x + v.x, this.y + v.y);
  }

  /** C#'s `a - b`. */
  minus(v) {
    return new Vector2(this.x - v.x, this.y - v.y);
  }

  /** C#'s `k * v`. */
  times(k) {
    return new Vector2(this.x * k, this.y * k);
  }

  /** C#'s `-v`. */
  negated() {
    return new Vector2(-this.x, -this.y);
  }

  toString() {
    return `(${this.x}, ${this.y})`;
  }
}
