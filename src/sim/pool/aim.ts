/**
 * The ghost-ball aim line: where the cue ball would go along `direction` until its first contact,
 * and what it would do there. The ghost ball is the cue ball at the moment of contact.
 */
import { type Vec2, normalize, sweepCircleSegment, sweepCircles } from '../../physics';
import { tableWalls } from './rules';
import type { TableState } from './types';

export type AimPreview = Readonly<{
  from: Vec2; // the cue ball's centre now
  ghost: Vec2; // the cue ball's centre at first contact
  contact: Vec2 | null; // the contact point (null when nothing is hit, which a closed table never allows)
  normal: Vec2 | null; // unit, from what it hits toward the ghost
  ballId: number | null; // the object ball hit first, or null for a cushion
  objectDirection: Vec2 | null; // where a hit object ball goes: along −normal
  cueDirection: Vec2 | null; // where the cue ball goes after: its tangent part (ball) or reflection (cushion)
}>;

/**
 * Sweeps the cue ball along `direction` for twice the table's diagonal against every ball and
 * cushion and keeps the earliest hit. For a ball hit (equal masses, ignoring restitution's small
 * part) the object ball leaves along −n and the cue ball along the tangent d − (d·n)n.
 */
export function aimPreview(state: TableState, direction: Vec2): AimPreview | null {
  const cue = state.balls.find((b) => b.id === 0);
  if (!cue || cue.pocketed) return null;
  const d = normalize(direction);
  if (d.x === 0 && d.y === 0) return null;
  const reach = 2 * Math.hypot(state.table.dimensions.length, state.table.dimensions.width);
  const motion = { x: d.x * reach, y: d.y * reach };
  const circle = { center: cue.position, radius: cue.radius };
  let bestT = Infinity;
  let best: { point: Vec2; normal: Vec2; ballId: number | null } | null = null;
  for (const c of tableWalls(state.table, state.rules)) {
    const hit = sweepCircleSegment(circle, motion, c);
    if (hit && hit.t < bestT) {
      bestT = hit.t;
      best = { point: hit.point, normal: hit.normal, ballId: null };
    }
  }
  for (const b of state.balls) {
    if (b.id === 0 || b.pocketed) continue;
    const hit = sweepCircles(
      circle,
      motion,
      { center: b.position, radius: b.radius },
      { x: 0, y: 0 },
    );
    if (hit && hit.t < bestT) {
      bestT = hit.t;
      best = { point: hit.point, normal: hit.normal, ballId: b.id };
    }
  }
  if (!best) {
    return {
      from: cue.position,
      ghost: { x: cue.position.x + motion.x, y: cue.position.y + motion.y },
      contact: null,
      normal: null,
      ballId: null,
      objectDirection: null,
      cueDirection: null,
    };
  }
  const ghost = { x: cue.position.x + motion.x * bestT, y: cue.position.y + motion.y * bestT };
  const n = best.normal;
  const dn = d.x * n.x + d.y * n.y;
  const tangent = { x: d.x - dn * n.x, y: d.y - dn * n.y };
  return {
    from: cue.position,
    ghost,
    contact: best.point,
    normal: n,
    ballId: best.ballId,
    objectDirection: best.ballId !== null ? { x: -n.x, y: -n.y } : null,
    // A full hit leaves no tangent part: the cue ball stops (null), rather than a made-up direction.
    cueDirection:
      best.ballId !== null
        ? Math.hypot(tangent.x, tangent.y) > 1e-6
          ? normalize(tangent)
          : null
        : normalize({ x: d.x - 2 * dn * n.x, y: d.y - 2 * dn * n.y }),
  };
}
