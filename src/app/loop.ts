/**
 * Fixed-timestep game loop with an accumulator (after Glenn Fiedler, "Fix Your Timestep!", and
 * the loops in LittleJS and Excalibur).
 *
 * - `update(dt)` always receives the same fixed `dt` (seconds), so scene rules are deterministic.
 * - The real frame time is clamped to `maxFrame` seconds, so a long frame or a hidden tab never
 *   triggers a burst of catch-up updates (no spiral of death).
 * - `render(alpha)` runs once per frame with `alpha = accumulator / dt` in [0, 1) for
 *   interpolation between the previous and current fixed states.
 * - The clock and the frame scheduler are injected, so tests step time by hand.
 * - `pause()` stops simulated time (rendering goes on, so dragging while paused is drawn);
 *   `step(n)` advances exactly n fixed steps while paused; `timeScale` gives slow motion.
 * - `resume()` restarts the frame clock, so the time spent paused is never replayed.
 * - A frame runs at most `maxStepsPerFrame` steps and stops stepping once `budgetMs` of real time
 *   went into updates; the time it could not simulate is dropped, so a tiny dt or an expensive
 *   method makes the scene run slower than real time instead of freezing the page (a frame that
 *   tries to catch up with everything is how `?dt=0.000001` once ran at 5 fps and took almost a
 *   second to answer Space). `onBehind(true)` says so; `onBehind(false)` after a second of frames
 *   that kept up.
 * - With `settled`, a loop whose scene is at rest (paused, or nothing moving) sleeps: after a
 *   frame that ends settled it requests no more frames, so a paused scene or the menu in a tab in
 *   the background costs no CPU, until `wake()` (the page calls it on any input), `resume()`,
 *   `pause()` or `step()`. The first frame after waking simulates no time.
 */

/** Milliseconds since an arbitrary origin, like `performance.now()`. */
export type Clock = { now(): number };

/** Schedules one callback for the next frame, like `requestAnimationFrame`. */
export type FrameScheduler = {
  request(callback: () => void): number;
  cancel(handle: number): void;
};

/** Why the loop was paused; `'user'` for the pause button, the rest from `pauseWhenHidden`. */
export type PauseReason = 'user' | 'hidden' | 'blur' | 'step';

export type LoopOptions = Readonly<{
  /** Fixed step in seconds, e.g. 1/120. */
  dt: number;
  /** Advances the simulation by exactly `dt` seconds. */
  update(dt: number): void;
  /** Draws the current state; `alpha` is the fraction of a step accumulated but not simulated. */
  render(alpha: number): void;
  /** Longest real frame (seconds) counted; longer frames are clamped. Default 0.25. */
  maxFrame?: number;
  clock?: Clock;
  scheduler?: FrameScheduler;
  /** Called whenever the loop pauses or resumes (to update a pause button, say). */
  onPausedChange?(paused: boolean, reason: PauseReason): void;
  /** Most fixed steps one frame may run. Default `DEFAULT_MAX_STEPS_PER_FRAME`. */
  maxStepsPerFrame?: number;
  /** Real milliseconds of updates after which a frame stops stepping. Default 12. */
  budgetMs?: number;
  /** Called when the loop starts dropping time (`true`) and when it keeps up again (`false`). */
  onBehind?(behind: boolean): void;
  /**
   * True when another frame would draw the same picture: the scene is paused or nothing in it
   * moves. Given, the loop sleeps after such a frame until woken; absent, it never sleeps.
   */
  settled?(): boolean;
}>;

export type Loop = {
  /** Starts requesting frames. Idempotent. */
  start(): void;
  /** Stops requesting frames. Idempotent. */
  stop(): void;
  pause(reason?: PauseReason): void;
  resume(): void;
  /** Pauses (if running) and advances exactly `n` fixed steps, then renders. */
  step(n?: number): void;
  /** Runs one frame now (the scheduler calls this; tests may too). */
  frame(): void;
  /** Asks for a frame if the loop sleeps (something changed: an input, a resize). */
  wake(): void;
  /** True while a settled loop requests no frames. */
  readonly sleeping: boolean;
  readonly paused: boolean;
  readonly pauseReason: PauseReason | null;
  readonly running: boolean;
  /** Simulated seconds not yet turned into a step, in [0, dt). */
  readonly accumulator: number;
  /** Fixed steps run since creation. */
  readonly ticks: number;
  /**
   * Frames run since creation, paused or not (each renders once): proof that the loop is alive
   * while nothing moves, which `ticks` cannot give for a paused scene.
   */
  readonly frames: number;
  readonly dt: number;
  /** Multiplies real time: 1 normal, 0.25 and 0.0625 slow motion. Must be finite and > 0. */
  timeScale: number;
  /** True while frames hit the step cap or the budget (the scene runs slower than real time). */
  readonly behind: boolean;
};

/**
 * 64 steps: at the pages' 1/120 s step a frame normally runs 1–2 steps, and a 0.25 s frame clamp
 * asks for 30, so the cap only bites when dt is tiny or a step is expensive.
 */
export const DEFAULT_MAX_STEPS_PER_FRAME = 64;
/** Frames in a row that must keep up before `behind` clears (about a second at 60 fps). */
const CAUGHT_UP_FRAMES = 60;

/** The time scales offered by the pages' slow-motion control. */
export const TIME_SCALES = [1, 1 / 4, 1 / 16] as const;

const browserClock: Clock = { now: () => performance.now() };
const browserScheduler: FrameScheduler = {
  request: (cb) => requestAnimationFrame(() => cb()),
  cancel: (h) => cancelAnimationFrame(h),
};

// Floating-point slack: 3 × (1/60) accumulated in pieces may land a hair under 3/60.
const EPS = 1e-9;

/** The options' limits, defaulted and checked (a bad one throws a RangeError naming it). */
function checkedOptions(options: LoopOptions) {
  const { dt } = options;
  if (!Number.isFinite(dt) || dt <= 0) throw new RangeError(`loop dt must be > 0, got ${dt}`);
  const maxFrame = options.maxFrame ?? 0.25;
  if (!Number.isFinite(maxFrame) || maxFrame <= 0) {
    throw new RangeError(`loop maxFrame must be > 0, got ${maxFrame}`);
  }
  const maxSteps = options.maxStepsPerFrame ?? DEFAULT_MAX_STEPS_PER_FRAME;
  if (!Number.isInteger(maxSteps) || maxSteps < 1) {
    throw new RangeError(`loop maxStepsPerFrame must be a whole number ≥ 1, got ${maxSteps}`);
  }
  const budgetMs = options.budgetMs ?? 12;
  if (!(budgetMs > 0)) throw new RangeError(`loop budgetMs must be > 0, got ${budgetMs}`);
  const clock = options.clock ?? browserClock;
  const scheduler = options.scheduler ?? browserScheduler;
  return { maxFrame, maxSteps, budgetMs, clock, scheduler };
}

/**
 * Whether the loop is dropping time: true from the first frame that dropped some, false again
 * after CAUGHT_UP_FRAMES frames in a row that simulated all theirs (or on a pause).
 */
function behindTracker(onBehind: ((behind: boolean) => void) | undefined) {
  let now = false;
  let keptUp = 0; // frames in a row that simulated all their time
  const set = (b: boolean): void => {
    if (b === now) return;
    now = b;
    onBehind?.(b);
  };
  return {
    get now() {
      return now;
    },
    dropped(): void {
      keptUp = 0;
      set(true);
    },
    keptUp(): void {
      if (now && ++keptUp >= CAUGHT_UP_FRAMES) set(false);
    },
    clear(): void {
      keptUp = 0;
      set(false);
    },
  };
}

/** Creates a stopped, unpaused loop; call `start()`. */
export function createLoop(options: LoopOptions): Loop {
  const { dt, update, render } = options;
  const { maxFrame, maxSteps, budgetMs, clock, scheduler } = checkedOptions(options);

  let running = false;
  let handle: number | null = null;
  let last: number | null = null; // clock reading at the previous frame; null = restart timing
  let accumulator = 0;
  let ticks = 0;
  let frames = 0;
  let paused = false;
  let pauseReason: PauseReason | null = null;
  let timeScale = 1;
  const behind = behindTracker(options.onBehind);

  const schedule = (): void => {
    handle = scheduler.request(onFrame);
  };
  let sleeping = false;
  const onFrame = (): void => {
    handle = null;
    if (!running) return;
    loop.frame();
    if (!running || handle !== null) return;
    if (options.settled?.()) {
      sleeping = true;
      behind.clear(); // asleep, nothing is behind
    } else schedule();
  };
  const wake = (): void => {
    if (!sleeping || !running) return;
    sleeping = false;
    last = null; // the time asleep is not simulated
    if (handle === null) schedule();
  };

  const loop: Loop = {
    start() {
      if (running) return;
      running = true;
      sleeping = false;
      last = null;
      schedule();
    },
    stop() {
      running = false;
      sleeping = false;
      if (handle !== null) scheduler.cancel(handle);
      handle = null;
    },
    wake,
    pause(reason = 'user') {
      if (paused) return;
      paused = true;
      pauseReason = reason;
      behind.clear(); // paused, nothing is behind
      options.onPausedChange?.(true, reason);
      wake(); // one more frame draws the paused state
    },
    resume() {
      if (!paused) return;
      const reason = pauseReason ?? 'user';
      paused = false;
      pauseReason = null;
      last = null; // the time spent paused is not simulated
      options.onPausedChange?.(false, reason);
      wake();
    },
    step(n = 1) {
      if (!Number.isInteger(n) || n < 0)
        throw new RangeError(`step(n) needs an integer n ≥ 0, got ${n}`);
      loop.pause('step');
      for (let i = 0; i < n; i++) {
        update(dt);
        ticks++;
      }
      render(accumulator / dt);
    },
    frame() {
      const now = clock.now();
      let elapsed = last === null ? 0 : (now - last) / 1000;
      last = now;
      if (!Number.isFinite(elapsed) || elapsed < 0) elapsed = 0; // clock went backwards
      if (elapsed > maxFrame) elapsed = maxFrame;
      if (!paused) {
        accumulator += elapsed * timeScale;
        let steps = 0;
        let dropped = false;
        while (accumulator + EPS >= dt) {
          if (steps >= maxSteps || (steps > 0 && clock.now() - now >= budgetMs)) {
            dropped = true;
            accumulator %= dt; // the rest of this frame's time is not simulated
            break;
          }
          update(dt);
          ticks++;
          steps++;
          accumulator -= dt;
        }
        if (accumulator < 0) accumulator = 0;
        if (dropped) behind.dropped();
        else behind.keptUp();
      }
      frames++;
      render(accumulator / dt);
    },
    get paused() {
      return paused;
    },
    get pauseReason() {
      return pauseReason;
    },
    get running() {
      return running;
    },
    get sleeping() {
      return sleeping;
    },
    get accumulator() {
      return accumulator;
    },
    get ticks() {
      return ticks;
    },
    get frames() {
      return frames;
    },
    get behind() {
      return behind.now;
    },
    get dt() {
      return dt;
    },
    get timeScale() {
      return timeScale;
    },
    set timeScale(s: number) {
      if (!Number.isFinite(s) || s <= 0) throw new RangeError(`timeScale must be > 0, got ${s}`);
      timeScale = s;
    },
  };
  return loop;
}

export type ChunkOptions = Readonly<{
  /** Real milliseconds of steps per chunk (default 25), so the page answers between chunks. */
  budgetMs?: number;
  clock?: Clock;
  scheduler?: FrameScheduler;
  /** Called after each chunk with the steps done so far. */
  onProgress?(done: number, total: number): void;
}>;

/**
 * Pauses `loop` and advances it `n` fixed steps, a budget's worth per frame (a link's `steps=K`
 * with a large K must not freeze the page while it loads). Resolves with the steps run; `cancel()`
 * stops early (a user who presses play does not wait for the rest).
 */
export function stepInChunks(
  loop: Loop,
  n: number,
  options: ChunkOptions = {},
): { readonly done: Promise<number>; cancel(): void } {
  if (!Number.isInteger(n) || n < 0)
    throw new RangeError(`steps must be a whole number ≥ 0, got ${n}`);
  const clock = options.clock ?? browserClock;
  const scheduler = options.scheduler ?? browserScheduler;
  const budgetMs = options.budgetMs ?? 25;
  let left = n;
  let batch = 1; // doubled while a batch takes under half the budget (step() renders once each)
  let cancelled = false;
  loop.pause('user');
  const done = new Promise<number>((resolve) => {
    const chunk = (): void => {
      if (cancelled) return resolve(n - left);
      const start = clock.now();
      do {
        const t0 = clock.now();
        const k = Math.min(batch, left);
        loop.step(k);
        left -= k;
        if (clock.now() - t0 < budgetMs / 2) batch *= 2;
      } while (left > 0 && clock.now() - start < budgetMs);
      options.onProgress?.(n - left, n);
      if (left > 0) scheduler.request(chunk);
      else resolve(n);
    };
    if (n === 0) resolve(0);
    else chunk();
  });
  return {
    done,
    cancel() {
      cancelled = true;
    },
  };
}
