/**
 * Typed values: the ball's position and velocity and the wall's ends typed as
 * text (to match a worksheet or a lecture slide), checked field by field. Pure. A bad field gives
 * a sentence naming it and the scene is not touched: the caller applies only an `ok` result.
 */
import type { Aabb, Segment, Vec2 } from '../../physics';
import { SPEED_LIMIT, minWallLengthFor } from './spec';

export const TYPED_FIELDS = ['ballX', 'ballY', 'vX', 'vY', 'aX', 'aY', 'bX', 'bY'] as const;
export type TypedField = (typeof TYPED_FIELDS)[number];
export type TypedText = Readonly<Record<TypedField, string>>;

export type TypedScene = Readonly<{ ball: Vec2; velocity: Vec2; wall: Segment }>;

export type TypedResult =
  | Readonly<{ ok: true; scene: TypedScene }>
  | Readonly<{ ok: false; errors: Readonly<Partial<Record<TypedField, string>>>; message: string }>;

const NAMES: Record<TypedField, string> = {
  ballX: 'ball x',
  ballY: 'ball y',
  vX: 'velocity x',
  vY: 'velocity y',
  aX: 'bottom (a) x',
  aY: 'bottom (a) y',
  bX: 'top (b) x',
  bY: 'top (b) y',
};

/** "−2.5" (a typographic minus, as the page prints it), "2,5" is refused: one number per box. */
function parse(text: string): number | null {
  const t = text.trim().replace(/\u2212/g, '-');
  if (t === '' || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t)) return null;
  const n = Number(t);
  return Number.isFinite(n) ? n : null;
}

/**
 * Reads the typed boxes for a table `table` and a ball of `radius`. Positions must be on the
 * table (a typed position is never silently clamped), the speed at most SPEED_LIMIT, and the
 * wall at least half a radius long (the same rule as dragging a handle).
 */
export function readTypedScene(text: TypedText, table: Aabb, radius: number): TypedResult {
  const errors: Partial<Record<TypedField, string>> = {};
  const n: Partial<Record<TypedField, number>> = {};
  for (const f of TYPED_FIELDS) {
    const v = parse(text[f] ?? '');
    if (v === null)
      errors[f] =
        `${NAMES[f]}: type a number (got ${JSON.stringify(String(text[f] ?? '').slice(0, 20))}).`;
    else n[f] = v;
  }
  const onTable = (fx: TypedField, fy: TypedField): void => {
    const x = n[fx];
    const y = n[fy];
    if (x !== undefined && (x < table.min.x || x > table.max.x))
      errors[fx] = `${NAMES[fx]} is off the table (${table.min.x} to ${table.max.x}).`;
    if (y !== undefined && (y < table.min.y || y > table.max.y))
      errors[fy] = `${NAMES[fy]} is off the table (${table.min.y} to ${table.max.y}).`;
  };
  onTable('ballX', 'ballY');
  onTable('aX', 'aY');
  onTable('bX', 'bY');
  if (Object.keys(errors).length === 0) {
    const velocity = { x: n.vX!, y: n.vY! };
    if (Math.hypot(velocity.x, velocity.y) > SPEED_LIMIT)
      errors.vX = `velocity is faster than ${SPEED_LIMIT} units/s.`;
    const wall = { a: { x: n.aX!, y: n.aY! }, b: { x: n.bX!, y: n.bY! } };
    const len = Math.hypot(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
    if (len < minWallLengthFor(radius))
      errors.bX = `the wall would be ${len.toFixed(2)} long; it needs at least ${minWallLengthFor(radius)} to have a normal.`;
    if (Object.keys(errors).length === 0)
      return { ok: true, scene: { ball: { x: n.ballX!, y: n.ballY! }, velocity, wall } };
  }
  const list = TYPED_FIELDS.flatMap((f) => (errors[f] ? [errors[f]] : []));
  return { ok: false, errors, message: `Not applied: ${list.join(' ')}` };
}
