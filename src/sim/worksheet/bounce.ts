/** The lecture slide's reflection construction. */
import { type Vec2, add, negate, project, scale } from '../../physics';

export type Construction = Readonly<{ negVi: Vec2; projection: Vec2; twoP: Vec2; vf: Vec2 }>;

/**
 * The lecture slide's construction for a velocity vi meeting a wall with normal n:
 * P = proj(−vi, n), vf = vi + 2P. P is the part of −vi along n, so vi + 2P flips the normal part
 * of vi and keeps the tangential part (|vf| = |vi|). The sign of n does not matter.
 */
export function bounceConstruction(vi: Vec2, n: Vec2): Construction {
  const negVi = negate(vi);
  const projection = project(negVi, n);
  const twoP = scale(projection, 2);
  return { negVi, projection, twoP, vf: add(vi, twoP) };
}
