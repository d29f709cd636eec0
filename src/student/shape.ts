/**
 * Shape checks for what a student's function returns: a vector must be an object with finite
 * numeric x and y, a collision test a boolean, a boundary answer { position, velocity }. A bad
 * value gives a message that names the field ("result.velocity.y is NaN"), never a silent NaN.
 * A Vector2 (or any object with numeric x and y) counts as a vector.
 */
import type { Vec2 } from '../physics';
import type { ReturnKind } from './exercises';
import type { BallMotion } from './reference';

export type Shaped<T> = { ok: true; value: T } | { ok: false; message: string };

/** A short, readable description of any value, for messages. */
export function describeValue(value: unknown): string {
  if (value === undefined) return 'nothing (undefined)';
  if (value === null) return 'null';
  if (typeof value === 'string') {
    const s = value.length > 40 ? `${value.slice(0, 40)}…` : value;
    return `a string (${JSON.stringify(s)})`;
  }
  if (typeof value === 'number') return Number.isNaN(value) ? 'NaN' : `the number ${value}`;
  if (typeof value === 'boolean') return String(value);
  if (typeof value === 'function') return 'a function';
  if (value instanceof Promise) return 'a Promise (is the function async?)';
  if (typeof value === 'bigint' || typeof value === 'symbol') return `a ${typeof value}`;
  if (Array.isArray(value)) return `an array of ${value.length}`;
  try {
    const s = JSON.stringify(value, (_k, x: unknown) =>
      typeof x === 'number' && !Number.isFinite(x) ? String(x) : x,
    );
    return s.length > 60 ? `${s.slice(0, 60)}…` : s;
  } catch {
    return 'an object';
  }
}

function numberField(obj: Record<string, unknown>, key: string, path: string): Shaped<number> {
  const x = obj[key];
  if (typeof x !== 'number') {
    return { ok: false, message: `${path}.${key} is ${describeValue(x)}, not a number` };
  }
  if (Number.isNaN(x)) return { ok: false, message: `${path}.${key} is NaN` };
  if (!Number.isFinite(x)) return { ok: false, message: `${path}.${key} is ${x}` };
  return { ok: true, value: x };
}

/** `value` as a plain {x, y}, or a message naming `path`'s bad field. */
export function readVector(value: unknown, path: string): Shaped<Vec2> {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    return { ok: false, message: `${path} is ${describeValue(value)}, not a vector {x, y}` };
  }
  const o = value as Record<string, unknown>;
  const x = numberField(o, 'x', path);
  if (!x.ok) return x;
  const y = numberField(o, 'y', path);
  if (!y.ok) return y;
  return { ok: true, value: { x: x.value, y: y.value } };
}

function readMotion(value: unknown, path: string): Shaped<BallMotion> {
  if (typeof value !== 'object' || value === null) {
    return {
      ok: false,
      message: `${path} is ${describeValue(value)}: return the ball, { position, velocity }`,
    };
  }
  const o = value as Record<string, unknown>;
  const position = readVector(o.position, `${path}.position`);
  if (!position.ok) return position;
  const velocity = readVector(o.velocity, `${path}.velocity`);
  if (!velocity.ok) return velocity;
  return { ok: true, value: { position: position.value, velocity: velocity.value } };
}

export type Returned = Vec2 | boolean | BallMotion;

/** Reads a student's return value as `kind` ('order' returns a ball motion, like the boundary). */
export function readReturned(kind: ReturnKind, value: unknown, fn: string): Shaped<Returned> {
  const path = `${fn}'s result`;
  if (kind === 'boolean') {
    if (typeof value === 'boolean') return { ok: true, value };
    return { ok: false, message: `${path} is ${describeValue(value)}: return true or false` };
  }
  if (kind === 'vector') return readVector(value, path);
  return readMotion(value, path);
}

/** "TypeError: x is undefined" from anything thrown (in the player, on raw values). */
export function errorText(err: unknown): string {
  if (err instanceof Error) return `${err.name}: ${err.message}`;
  return `${describeValue(err)} was thrown`;
}
