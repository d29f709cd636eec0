/**
 * Guards for the scenes' public boundary (builders and actions): a bad number is a RangeError
 * that names the field, never a silent NaN further on.
 */
import type { Segment, Vec2 } from '../../physics';

/** `value` if it is a finite number; RangeError naming `field` otherwise. */
export function finite(field: string, value: number): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    throw new RangeError(`${field} must be a finite number (got ${String(value)})`);
  }
  return value;
}

/** `value` if it is finite and > 0 (or ≥ 0 with allowZero). */
export function positive(field: string, value: number, allowZero = false): number {
  finite(field, value);
  if (allowZero ? value < 0 : value <= 0) {
    throw new RangeError(`${field} must be ${allowZero ? '≥ 0' : '> 0'} (got ${value})`);
  }
  return value;
}

/** `v` if both components are finite; RangeError naming `field` otherwise. */
export function finiteVec(field: string, v: Vec2): Vec2 {
  if (v === null || typeof v !== 'object') throw new RangeError(`${field} must be a point {x, y}`);
  finite(`${field}.x`, v.x);
  finite(`${field}.y`, v.y);
  return { x: v.x, y: v.y };
}

/** A segment with finite ends and a ≠ b (a wall needs a direction for its normal). */
export function wallSegment(field: string, s: Segment): Segment {
  if (s === null || typeof s !== 'object')
    throw new RangeError(`${field} must be a segment {a, b}`);
  const a = finiteVec(`${field}.a`, s.a);
  const b = finiteVec(`${field}.b`, s.b);
  if (a.x === b.x && a.y === b.y) {
    throw new RangeError(`${field} has a = b, so it has no direction and no normal`);
  }
  return { a, b };
}

/** An integer in [min, max]. */
export function integerIn(field: string, value: number, min: number, max: number): number {
  finite(field, value);
  if (!Number.isInteger(value) || value < min || value > max) {
    throw new RangeError(`${field} must be a whole number from ${min} to ${max} (got ${value})`);
  }
  return value;
}
