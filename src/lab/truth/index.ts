/**
 * The lab's independent truth: solveTruth at TRUTH_DIGITS, checked against a
 * second solve at CHECK_DIGITS, so that the truth also says how long it is itself to be trusted.
 *
 * Why the check: in a chaotic case (a break, a ball among corners) an error grows by a constant
 * factor per contact, so any fixed precision runs out. Two solves that differ only in precision
 * agree until the cheaper one's round-off (~10^-CHECK_DIGITS × growth) shows. Where they first
 * differ by DIVERGED radii (or contact for contact), the growth is ~DIVERGED × 10^CHECK_DIGITS, so
 * the TRUTH_DIGITS solve is still within DIVERGED × 10^(CHECK_DIGITS − TRUTH_DIGITS) = 1e-26 r of
 * the real answer. `validUntil` is that moment (or the whole run when they never part).
 */
import type { Track, Truth, TruthScene } from './model';
import { createTruthSolver } from './solve';

export { createTruthSolver, solveTruth, truthAt } from './solve';
export type { Track, Truth, TruthBall, TruthEvent, TruthScene } from './model';
export type { TruthOptions, TruthSolver } from './solve';
export { TRUTH_DIGITS } from './decimal';

/** The precision of the checking solve. */
export const CHECK_DIGITS = 24;
/** Disagreement (radii, and relative velocity) at which the checking solve is said to have parted. */
export const DIVERGED = 1e-6;

export type CheckedTruth = Truth &
  Readonly<{
    /** The truth is trusted to ~1e-26 r on [0, validUntil]. */
    validUntil: number;
    /** The checking solve's contacts up to the point it parted (or all of them). */
    checkedEvents: number;
  }>;

/** The position and velocity of piece k of a track, as doubles. */
function piece(tr: Track, k: number): [number, number, number, number] {
  return [tr.xHi[k]! + tr.xLo[k]!, tr.yHi[k]! + tr.yLo[k]!, tr.vx[k]!, tr.vy[k]!];
}

/**
 * solveTruth at TRUTH_DIGITS plus the precision check, the two solves stepped in lockstep so
 * that both stop where they part (past that the truth is not to be trusted, so solving on would
 * only cost time: a chaotic break at speed parts within a few hundred contacts). maxEvents
 * bounds both solves.
 */
export function solveCheckedTruth(scene: TruthScene, maxEvents = 1_000_000): CheckedTruth {
  const hi = createTruthSolver(scene, { maxEvents });
  const lo = createTruthSolver(scene, { digits: CHECK_DIGITS, maxEvents });
  const parted = (a: Track, b: Track, r: number): boolean => {
    const k = a.vx.length - 1;
    if (k !== b.vx.length - 1) return true;
    const [x, y, vx, vy] = piece(a, k);
    const [X, Y, VX, VY] = piece(b, k);
    return (
      !(Math.hypot(x - X, y - Y) <= DIVERGED * r) ||
      !(Math.hypot(vx - VX, vy - VY) <= DIVERGED * Math.max(Math.hypot(VX, VY), 1e-300))
    );
  };
  let checked = 0;
  for (;;) {
    const h = hi.step();
    const l = lo.step();
    if (h === null && l === null) break;
    const same =
      h !== null &&
      l !== null &&
      h.i === l.i &&
      h.j === l.j &&
      h.wall === l.wall &&
      Math.abs(h.time - l.time) <= DIVERGED * (scene.duration + 1e-300) &&
      !parted(hi.truth.tracks[h.i]!, lo.truth.tracks[h.i]!, hi.truth.radii[h.i]!) &&
      (h.j < 0 || !parted(hi.truth.tracks[h.j]!, lo.truth.tracks[h.j]!, hi.truth.radii[h.j]!));
    if (!same) {
      // They part at the earlier of the two contacts: the truth is vouched for up to there.
      const at = Math.min(h?.time ?? Infinity, l?.time ?? Infinity);
      hi.stop(at);
      break;
    }
    checked++;
  }
  const t = hi.truth;
  const validUntil = Math.min(t.until, scene.duration);
  return { ...t, until: t.until, complete: t.complete, validUntil, checkedEvents: checked };
}
