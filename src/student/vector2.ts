/**
 * A small Vector2 for the student's code, with Unity's names (Vector2.Perpendicular, .normalized,
 * Vector2.Dot, .magnitude, and Project as in Unity's Vector3.Project), so a C# answer reads across
 * line by line. It is offered, never required: every function here also takes a plain {x, y},
 * and the checks accept any object with numeric x and y.
 *
 * The maths is src/physics's (one implementation): perpendicular(v) = (−y, x), project(v, onto)
 * = (v·onto / onto·onto)·onto, normalize keeps the zero vector zero (as Unity does).
 */
import {
  type Vec2,
  add,
  dot,
  length,
  lengthSquared,
  negate,
  normalize,
  perpendicular,
  project,
  scale,
  sub,
} from '../physics';

export class Vector2 {
  readonly x: number;
  readonly y: number;

  constructor(x: number, y: number) {
    this.x = x;
    this.y = y;
  }

  /** A Vector2 from any {x, y}. */
  static from(v: Vec2): Vector2 {
    return new Vector2(v.x, v.y);
  }

  static get zero(): Vector2 {
    return new Vector2(0, 0);
  }

  /** Unity's Vector2.Perpendicular: v turned 90° counter-clockwise, (−y, x). */
  static Perpendicular(v: Vec2): Vector2 {
    return Vector2.from(perpendicular(v));
  }

  /** Unity's Vector2.Dot: a·b. */
  static Dot(a: Vec2, b: Vec2): number {
    return dot(a, b);
  }

  /** Like Unity's Vector3.Project: the part of v along `onto`; onto = 0 gives 0. */
  static Project(v: Vec2, onto: Vec2): Vector2 {
    return Vector2.from(project(v, onto));
  }

  /** Unity's Vector2.Distance: |a − b|. */
  static Distance(a: Vec2, b: Vec2): number {
    return length(sub(a, b));
  }

  /** |v| (Unity's .magnitude). */
  get magnitude(): number {
    return length(this);
  }

  /** |v|² (Unity's .sqrMagnitude). */
  get sqrMagnitude(): number {
    return lengthSquared(this);
  }

  /** v / |v|, zero stays zero (Unity's .normalized). */
  get normalized(): Vector2 {
    return Vector2.from(normalize(this));
  }

  /** C#'s `a + b`. */
  plus(v: Vec2): Vector2 {
    return Vector2.from(add(this, v));
  }

  /** C#'s `a - b`. */
  minus(v: Vec2): Vector2 {
    return Vector2.from(sub(this, v));
  }

  /** C#'s `k * v`. */
  times(k: number): Vector2 {
    return Vector2.from(scale(this, k));
  }

  /** C#'s `-v`. */
  negated(): Vector2 {
    return Vector2.from(negate(this));
  }

  toString(): string {
    return `(${this.x}, ${this.y})`;
  }
}
