/**
 * A pool module for benchPoolBreak.test.ts's child process: break k settles after k steps
 * (the part of src/sim/pool the bench calls, nothing else).
 */
type S = { left: number };
export const rackBreak = ({ seed }: { seed: number }): S => ({ left: seed });
export const isSettled = (s: S): boolean => s.left === 0;
export const stepTable = (s: S): { state: S } => ({ state: { left: s.left - 1 } });
