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

/** Returns `value` when it is a finite number > 0, else throws RangeError naming `field`. */
export function requirePositive(field: string, value: unknown): number {
  const v = requireFinite(field, value);
  if (!(v > 0)) throw new RangeError(`${field} must be > 0 (got ${v})`);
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
