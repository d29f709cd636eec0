/**
 * The table's option checks, on src/physics's validators (one validation module): a bad value
 * is a RangeError naming the field.
 */
import {
  type Method,
  METHODS,
  requireFinite,
  requireInteger,
  requireNonNegative,
} from '../../physics';

/** `value` when it is one of the four methods. */
export function checkMethod(method: unknown): Method {
  if (typeof method !== 'string' || !(METHODS as readonly string[]).includes(method)) {
    throw new RangeError(`method must be one of ${METHODS.join(', ')} (got ${String(method)})`);
  }
  return method as Method;
}

/** `value` when it is finite and > 0 (or ≥ 0 with allowZero). */
export function positive(field: string, value: unknown, allowZero = false): number {
  const v = requireNonNegative(field, value);
  if (!allowZero && v === 0) throw new RangeError(`${field} must be > 0 (got 0)`);
  return v;
}

/** `value` when it is a whole number in [min, max]. */
export function integerIn(field: string, value: unknown, min: number, max: number): number {
  const v = requireInteger(field, value, min);
  if (v > max)
    throw new RangeError(`${field} must be a whole number from ${min} to ${max} (got ${v})`);
  return v;
}

export { requireFinite as finite };
