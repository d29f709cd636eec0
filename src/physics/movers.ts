/**
 * Movers: kinematic boxes that move at a constant velocity through a step (Pong's paddles), which
 * a swept ball meets at its exact time of impact: each is swept in its own moving frame, the
 * ball's motion relative to the box against the box where it is at the prediction's time
 * (sweepCircleAabb; Ericson §5.5.7, moving boxes by relative motion, §5.5.5). A mover's response
 * is its own (`respond`), or by default a bounce in its frame, v' = v_m + bounce(v − v_m, n, e).
 */
import type { Aabb } from './shapes';
import { sweepCircleAabb } from './sweep';
import { requireVec } from './validate';
import { bounce, type Vec2 } from './vec2';

/** A contact with a mover, as its response sees it. */
export type MoverContact = Readonly<{
  /** Which mover (an index into the movers given). */
  mover: number;
  /** Seconds into the step. */
  time: number;
  /** The ball's centre, the contact point on the box, the unit normal box → ball. */
  position: Vec2;
  point: Vec2;
  normal: Vec2;
  /** The ball's velocity just before, and the box where it is at that moment. */
  velocity: Vec2;
  box: Aabb;
}>;

/**
 * A kinematic box: where it is at the step's start, its velocity through the step, and the
 * ball's velocity after a contact (default: the bounce in its frame with the step's
 * restitution).
 */
export type Mover = Readonly<{
  box: Aabb;
  velocity: Vec2;
  respond?: (contact: MoverContact) => Vec2;
}>;

const NO_MOVERS: readonly Mover[] = Object.freeze([]);

/** Checks movers (RangeError naming the field). */
export function checkMovers(movers: unknown): readonly Mover[] {
  if (movers === undefined) return NO_MOVERS;
  if (!Array.isArray(movers)) throw new RangeError('options.movers must be an array of movers');
  movers.forEach((m: Mover, i) => {
    if (typeof m !== 'object' || m === null) {
      throw new RangeError(`options.movers[${i}] must be a mover`);
    }
    requireVec(`options.movers[${i}].box.min`, m.box?.min);
    requireVec(`options.movers[${i}].box.max`, m.box?.max);
    if (!(m.box.min.x <= m.box.max.x && m.box.min.y <= m.box.max.y)) {
      throw new RangeError(`options.movers[${i}].box must have min ≤ max`);
    }
    requireVec(`options.movers[${i}].velocity`, m.velocity);
    if (m.respond !== undefined && typeof m.respond !== 'function') {
      throw new RangeError(`options.movers[${i}].respond must be a function`);
    }
  });
  return movers as readonly Mover[];
}

/** Mover m's box at time t (seconds since the step's start). */
export function boxAt(m: Mover, t: number): Aabb {
  const dx = m.velocity.x * t;
  const dy = m.velocity.y * t;
  return {
    min: { x: m.box.min.x + dx, y: m.box.min.y + dy },
    max: { x: m.box.max.x + dx, y: m.box.max.y + dy },
  };
}

/** Where a mover touch was found: t of the motion, the world point, the normal. */
export type MoverTouch = { t: number; qx: number; qy: number; nx: number; ny: number };

/**
 * The first touch of the ball (p, r) moving by (mx, my) over `left` seconds from time `now`
 * with mover m, into `out`; returns t ∈ [0, 1] or −1. The point is where the box is at the
 * touch.
 */
export function moverTouch(
  m: Mover,
  px: number,
  py: number,
  r: number,
  mx: number,
  my: number,
  now: number,
  left: number,
  out: MoverTouch,
): number {
  const ox = m.velocity.x * left;
  const oy = m.velocity.y * left;
  const hit = sweepCircleAabb(
    { center: { x: px, y: py }, radius: r },
    { x: mx - ox, y: my - oy },
    boxAt(m, now),
  );
  if (hit === null) return -1;
  out.t = hit.t;
  out.qx = hit.point.x + ox * hit.t;
  out.qy = hit.point.y + oy * hit.t;
  out.nx = hit.normal.x;
  out.ny = hit.normal.y;
  return hit.t;
}

/** The default response: the bounce in the mover's frame, v' = v_m + bounce(v − v_m, n, e). */
export function bounceOffMover(m: Mover, v: Vec2, n: Vec2, e: number): Vec2 {
  const rel = bounce({ x: v.x - m.velocity.x, y: v.y - m.velocity.y }, n, e);
  return { x: rel.x + m.velocity.x, y: rel.y + m.velocity.y };
}
