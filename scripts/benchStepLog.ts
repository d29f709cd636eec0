/**
 * The played breaks' record of every step (benchPlayed.ts playPoolBreaks): when it started
 * and ended, its process CPU time, its break and its step in the break, in typed arrays written
 * in place (so the harness makes no garbage while the steps run), grown by doubling between
 * steps. Sized for what a run holds, not for its cap: allocated up front for 100 breaks of
 * MAX_BREAK_STEPS (12.8 MB) the record was enough for V8 to start an incremental mark as the
 * first break began, an 8–16 ms pause at break 1, step 0 or 2, in every run, charged to the game;
 * from INITIAL_STEPS (2 MB, grown once past 65 536 steps) that pause is gone.
 */
export const INITIAL_STEPS = 1 << 16;

export class StepLog {
  count = 0;
  t0 = new Float64Array(INITIAL_STEPS);
  t1 = new Float64Array(INITIAL_STEPS);
  cpuUs = new Float64Array(INITIAL_STEPS);
  seed = new Int32Array(INITIAL_STEPS);
  step = new Int32Array(INITIAL_STEPS);

  /** Room for one more step (call before writing row `count`; the arrays may be replaced). */
  room(): void {
    if (this.count < this.t0.length) return;
    const n = 2 * this.t0.length;
    const grow = <T extends Float64Array | Int32Array>(a: T, b: T): T => (b.set(a), b);
    this.t0 = grow(this.t0, new Float64Array(n));
    this.t1 = grow(this.t1, new Float64Array(n));
    this.cpuUs = grow(this.cpuUs, new Float64Array(n));
    this.seed = grow(this.seed, new Int32Array(n));
    this.step = grow(this.step, new Int32Array(n));
  }

  /** Bytes the record holds now. */
  bytes(): number {
    return this.t0.byteLength * 3 + this.seed.byteLength * 2;
  }
}
