/**
 * Checks for the public boundary (advanceBall, scene builders, anything parsed from a URL or
 * storage): a bad value throws a RangeError that names the field, never a silent NaN.
 */
import type { Vec2 } from './vec2';

function describe(value: unknown): string {
  if (typeof value === 'number') return String(value);
  if (value === undefined) return 'undefined';
  try {
    return JSON.stringify(value) ?? String(value);
  } catch {
    return String(value);
  }
}

/** Returns `value` when it is a finite number, else throws RangeError naming `field`. */
export function requireFinite(field: string, value: unknown): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new RangeError(`${field} must be a finite number (got ${describe(value)})`);
  }
  return value;
}

/** Returns `value` when it is a finite number ≥ 0, else throws RangeError naming `field`. */
export function requireNonNegative(field: string, value: unknown): number {
  const v = requireFinite(field, value);
  if (v < 0) throw new RangeError(`${field} must be ≥ 0 (got ${v})`);
  return v;
}

/** Returns `value` when it is an integer ≥ min, else throws RangeError naming `field`. */
export function requireInteger(field: string, value: unknown, min: number): number {
  const v = requireFinite(field, value);
  if (!Number.isInteger(v) || v < min) {
    throw new RangeError(`${field} must be a whole number ≥ ${min} (got ${v})`);
  }
  return v;
}

/** Returns `value` when both of its components are finite, else throws RangeError naming the bad component. */
export function requireVec(field: string, value: unknown): Vec2 {
  if (typeof value !== 'object' || value === null) {
    throw new RangeError(`${field} must be a vector {x, y} (got ${describe(value)})`);
  }
  const v = value as { x?: unknown; y?: unknown };
  requireFinite(`${field}.x`, v.x);
  requireFinite(`${field}.y`, v.y);
  return value as Vec2;
}

/** Returns `value` when it is finite and > 0 (≥ 0 with `allowZero`), else throws RangeError naming `field`. */
export function requirePositive(field: string, value: unknown, allowZero = false): number {
  const v = requireFinite(field, value);
  if (allowZero ? v < 0 : v <= 0) {
    throw new RangeError(`${field} must be ${allowZero ? '≥ 0' : '> 0'} (got ${v})`);
  }
  return v;
}

/** Returns `value` when it is a whole number in [min, max], else throws RangeError naming `field`. */
export function requireIntegerIn(field: string, value: unknown, min: number, max: number): number {
  const v = requireFinite(field, value);
  if (!Number.isInteger(v) || v < min || v > max) {
    throw new RangeError(`${field} must be a whole number from ${min} to ${max} (got ${v})`);
  }
  return v;
}

/** A copy `{x, y}` of a vector whose components are finite, else RangeError naming the bad one. */
export function requirePoint(field: string, value: unknown): Vec2 {
  const v = requireVec(field, value);
  return { x: v.x, y: v.y };
}

/**
 * A copy of a segment `{a, b}` with finite ends and a ≠ b (a wall needs a direction for its
 * normal), else RangeError naming `field`.
 */
export function requireSegment(field: string, value: unknown): { a: Vec2; b: Vec2 } {
  if (typeof value !== 'object' || value === null) {
    throw new RangeError(`${field} must be a segment {a, b} (got ${describe(value)})`);
  }
  const s = value as { a?: unknown; b?: unknown };
  const a = requirePoint(`${field}.a`, s.a);
  const b = requirePoint(`${field}.b`, s.b);
  if (a.x === b.x && a.y === b.y) {
    throw new RangeError(`${field} has a = b, so it has no direction and no normal`);
  }
  return { a, b };
}
