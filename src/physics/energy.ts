/**
 * What a contact shows about energy: whether it added any (a bounce with e ≤ 1 never may), and
 * the restitution it measures. One place for the pool table's and the worksheet's contact
 * events, so they judge the same way.
 */
import { ENERGY_GAIN_TOLERANCE, GRAZE_SPEED_RATIO } from './tolerance';

/**
 * True when a contact's kinetic energy after exceeds the energy before by more than
 * ENERGY_GAIN_TOLERANCE of it (tolerance.ts: far above the rounding of any correct bounce, far
 * below any real gain). Energies as Σ|v|² over the balls involved (equal unit masses; the ½ and
 * the mass cancel in the comparison).
 */
export function gainsEnergy(before: number, after: number): boolean {
  return after > before * (1 + ENERGY_GAIN_TOLERANCE);
}

/**
 * The restitution a contact measures, −v_n' / v_n, from the normal speeds before (v_n < 0:
 * approaching) and after; `speed` is the speed the normal speeds were taken from (|v|, or the
 * relative speed of a pair). On a graze, |v_n| ≤ GRAZE_SPEED_RATIO·speed, the ratio is the
 * rounding of the dot product divided by itself (or ±∞, NaN at v_n = 0), so the restitution the
 * contact was given, `given`, is returned instead.
 */
export function measuredRestitution(
  vnBefore: number,
  vnAfter: number,
  speed: number,
  given: number,
): number {
  if (!(Math.abs(vnBefore) > GRAZE_SPEED_RATIO * speed)) return given;
  return -vnAfter / vnBefore;
}
