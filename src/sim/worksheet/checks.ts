/**
 * Kept only while src/sim/pool/poolScene.ts still imports it: the one validation module is
 * src/physics/validate.ts. These are its functions under their old names; remove once nothing
 * imports this file.
 */
import {
  requireFinite,
  requireIntegerIn,
  requirePoint,
  requirePositive,
  requireSegment,
} from '../../physics/validate';

export const finite = (field: string, value: number): number => requireFinite(field, value);
export const positive = requirePositive;
export const finiteVec = requirePoint;
export const wallSegment = requireSegment;
export const integerIn = requireIntegerIn;
