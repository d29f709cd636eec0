import { describe, expect, it } from 'vitest';
import {
  DEFAULT_MAX_STEPS_PER_FRAME,
  createLoop,
  stepInChunks,
  type FrameScheduler,
} from '../../src/app/loop';
import { pauseWhenHidden } from '../../src/app/pauseWhenHidden';

/** A clock and frame scheduler driven by hand: `advance(ms)` moves time and runs one frame. */
function fakeTime() {
  let t = 1000;
  let pending: (() => void) | null = null;
  let nextHandle = 1;
  const scheduler: FrameScheduler = {
    request(cb) {
      pending = cb;
      return nextHandle++;
    },
    cancel() {
      pending = null;
    },
  };
  return {
    clock: { now: () => t },
    scheduler,
    /** Moves the clock by `ms` then runs the pending frame, if any. */
    advance(ms: number) {
      t += ms;
      const cb = pending;
      pending = null;
      cb?.();
    },
    get hasPending() {
      return pending !== null;
    },
  };
}

function setup(dt = 1 / 100, maxFrame?: number) {
  const time = fakeTime();
  const updates: number[] = [];
  const alphas: number[] = [];
  const loop = createLoop({
    dt,
    maxFrame,
    clock: time.clock,
    scheduler: time.scheduler,
    update: (d) => updates.push(d),
    render: (a) => alphas.push(a),
  });
  return { time, loop, updates, alphas };
}

describe('createLoop', () => {
  it('runs one fixed update per dt of real time and passes alpha = accumulator / dt', () => {
    const { time, loop, updates, alphas } = setup(1 / 100);
    loop.start();
    time.advance(0); // first frame only sets the timing origin
    expect(updates).toHaveLength(0);
    time.advance(25); // 2.5 steps
    expect(updates).toEqual([0.01, 0.01]);
    expect(alphas.at(-1)).toBeCloseTo(0.5, 9);
    time.advance(5); // +0.5 step -> exactly one more
    expect(updates).toHaveLength(3);
    expect(alphas.at(-1)).toBeCloseTo(0, 6);
    expect(loop.ticks).toBe(3);
  });

  it('keeps exact step counts despite floating-point sums (3 × 1/60 s = 3 steps)', () => {
    const { time, loop, updates } = setup(1 / 60);
    loop.start();
    time.advance(0);
    for (let i = 0; i < 3; i++) time.advance(1000 / 60);
    expect(updates).toHaveLength(3);
  });

  it('clamps a long frame to maxFrame (no spiral of death)', () => {
    const { time, loop, updates } = setup(1 / 100, 0.25);
    loop.start();
    time.advance(0);
    time.advance(10_000); // a 10 s hitch
    expect(updates).toHaveLength(25);
  });

  it('ignores a clock that goes backwards', () => {
    const { time, loop, updates } = setup(1 / 100);
    loop.start();
    time.advance(0);
    time.advance(-500);
    expect(updates).toHaveLength(0);
    time.advance(10);
    expect(updates).toHaveLength(1);
  });

  it('does not simulate while paused but keeps rendering, and does not replay the pause', () => {
    const { time, loop, updates, alphas } = setup(1 / 100);
    loop.start();
    time.advance(0);
    time.advance(15); // 1 step, accumulator 0.5 step
    loop.pause();
    expect(loop.paused).toBe(true);
    const rendersBefore = alphas.length;
    time.advance(100);
    time.advance(100);
    expect(updates).toHaveLength(1);
    expect(alphas.length).toBe(rendersBefore + 2);
    expect(alphas.at(-1)).toBeCloseTo(0.5, 9);
    loop.resume();
    time.advance(100_000); // first frame after resume: timing restarts, nothing replayed
    expect(updates).toHaveLength(1);
    time.advance(5); // the kept half step + 0.5 step = one step
    expect(updates).toHaveLength(2);
  });

  it('counts every frame it runs, paused or not, but not a step(n) between frames', () => {
    // `frames` is what a browser test waits on to know a paused page really ran meanwhile.
    const { time, loop, updates, alphas } = setup(1 / 100);
    loop.start();
    time.advance(0);
    time.advance(20);
    expect(loop.frames).toBe(2);
    expect(loop.ticks).toBe(2);
    loop.pause();
    time.advance(50);
    time.advance(50);
    expect(loop.frames).toBe(4); // frames went on...
    expect(loop.ticks).toBe(2); // ...while nothing was simulated
    expect(updates).toHaveLength(2);
    loop.step(3); // renders once, but is not a frame of the loop
    expect(loop.frames).toBe(4);
    expect(alphas).toHaveLength(5);
    loop.stop();
    time.advance(50); // stopped: no frame runs
    expect(loop.frames).toBe(4);
  });

  it('step(n) advances exactly n fixed steps while paused, pausing first if running', () => {
    const { time, loop, updates, alphas } = setup(1 / 100);
    loop.start();
    time.advance(0);
    loop.step(3);
    expect(loop.paused).toBe(true);
    expect(loop.pauseReason).toBe('step');
    expect(updates).toHaveLength(3);
    expect(alphas.length).toBeGreaterThan(0); // stepped state is drawn at once
    loop.step();
    expect(updates).toHaveLength(4);
    time.advance(1000);
    expect(updates).toHaveLength(4);
    expect(() => loop.step(-1)).toThrow(RangeError);
    expect(() => loop.step(1.5)).toThrow(RangeError);
  });

  it('slows time by timeScale (1/4 and 1/16) with the same fixed dt', () => {
    const { time, loop, updates } = setup(1 / 100);
    loop.start();
    time.advance(0);
    loop.timeScale = 1 / 4;
    time.advance(40); // 10 ms of simulated time
    expect(updates).toEqual([0.01]);
    loop.timeScale = 1 / 16;
    for (let i = 0; i < 16; i++) time.advance(10); // 160 ms real -> 10 ms simulated
    expect(updates).toHaveLength(2);
    expect(() => {
      loop.timeScale = 0;
    }).toThrow(RangeError);
    expect(() => {
      loop.timeScale = Number.NaN;
    }).toThrow(RangeError);
  });

  it('stop() cancels the scheduled frame and start() restarts timing', () => {
    const { time, loop, updates } = setup(1 / 100);
    loop.start();
    time.advance(0);
    loop.stop();
    expect(loop.running).toBe(false);
    expect(time.hasPending).toBe(false);
    time.advance(1000);
    loop.start();
    time.advance(1000); // first frame after start sets the origin only
    expect(updates).toHaveLength(0);
  });

  it('reports pause changes with a reason', () => {
    const time = fakeTime();
    const seen: string[] = [];
    const loop = createLoop({
      dt: 0.01,
      clock: time.clock,
      scheduler: time.scheduler,
      update: () => {},
      render: () => {},
      onPausedChange: (p, r) => seen.push(`${p}:${r}`),
    });
    loop.pause();
    loop.pause(); // no duplicate
    loop.resume();
    expect(seen).toEqual(['true:user', 'false:user']);
  });

  it('rejects a bad dt', () => {
    for (const dt of [0, -1, Number.NaN, Infinity]) {
      expect(() => createLoop({ dt, update: () => {}, render: () => {} })).toThrow(RangeError);
    }
  });
});

/** A document stand-in whose `hidden` flag tests flip. */
function fakeDoc() {
  const target = new EventTarget() as EventTarget & { hidden: boolean };
  target.hidden = false;
  return {
    doc: target,
    setHidden(h: boolean) {
      target.hidden = h;
      target.dispatchEvent(new Event('visibilitychange'));
    },
  };
}

describe('pauseWhenHidden', () => {
  it('pauses when hidden; after showing again the gap is not replayed', () => {
    const { time, loop, updates } = setup(1 / 100);
    const { doc, setHidden } = fakeDoc();
    const win = new EventTarget();
    pauseWhenHidden(loop, doc, { blurTarget: win });
    loop.start();
    time.advance(0);
    time.advance(20);
    expect(updates).toHaveLength(2);
    setHidden(true);
    expect(loop.paused).toBe(true);
    expect(loop.pauseReason).toBe('hidden');
    time.advance(60_000); // the browser throttles frames; a minute passes
    setHidden(false);
    expect(loop.paused).toBe(true); // stays paused until the user resumes
    time.advance(16);
    expect(updates).toHaveLength(2);
    loop.resume();
    time.advance(60_000);
    expect(updates).toHaveLength(2);
  });

  it('resumeOnShow resumes only a pause it made, without replaying the gap', () => {
    const { time, loop, updates } = setup(1 / 100);
    const { doc, setHidden } = fakeDoc();
    pauseWhenHidden(loop, doc, { resumeOnShow: true, blur: false });
    loop.start();
    time.advance(0);
    setHidden(true);
    time.advance(5000);
    setHidden(false);
    expect(loop.paused).toBe(false);
    time.advance(30_000);
    expect(updates).toHaveLength(0);
    time.advance(10);
    expect(updates).toHaveLength(1);

    loop.pause('user');
    setHidden(true);
    setHidden(false);
    expect(loop.paused).toBe(true); // the user's pause is kept
    expect(loop.pauseReason).toBe('user');
  });

  it('pauses on blur and removes its listeners when disposed', () => {
    const { loop } = setup();
    const { doc, setHidden } = fakeDoc();
    const win = new EventTarget();
    const dispose = pauseWhenHidden(loop, doc, { blurTarget: win });
    win.dispatchEvent(new Event('blur'));
    expect(loop.paused).toBe(true);
    expect(loop.pauseReason).toBe('blur');
    loop.resume();
    dispose();
    win.dispatchEvent(new Event('blur'));
    setHidden(true);
    expect(loop.paused).toBe(false);
  });

  it('pauses at once if the document is already hidden', () => {
    const { loop } = setup();
    const { doc } = fakeDoc();
    doc.hidden = true;
    pauseWhenHidden(loop, doc, { blur: false });
    expect(loop.paused).toBe(true);
  });
});

describe('createLoop: a loop that cannot be drowned', () => {
  // The bug: pool.html?scene=pool&dt=0.000001 ran every step the clamped frame asked for
  // (0.25 s / 1e-6 s = 250,000 steps a frame), so the page ran at 5 fps and Space took ~1 s.
  function drowning(options: { dt: number; stepCostMs?: number; maxStepsPerFrame?: number }) {
    let t = 0;
    let pending: (() => void) | null = null;
    const behind: boolean[] = [];
    let updates = 0;
    const loop = createLoop({
      dt: options.dt,
      clock: { now: () => t },
      scheduler: {
        request: (cb) => ((pending = cb), 1),
        cancel: () => (pending = null),
      },
      update: () => {
        updates++;
        t += options.stepCostMs ?? 0; // each step costs this much real time
      },
      render: () => {},
      onBehind: (b) => behind.push(b),
      ...(options.maxStepsPerFrame ? { maxStepsPerFrame: options.maxStepsPerFrame } : {}),
    });
    const frame = (ms: number) => {
      t += ms;
      const cb = pending;
      pending = null;
      cb?.();
    };
    return {
      loop,
      frame,
      behind,
      get updates() {
        return updates;
      },
    };
  }

  it('runs at most maxStepsPerFrame steps in a frame and says it is behind', () => {
    const d = drowning({ dt: 1e-6 });
    d.loop.start();
    d.frame(0);
    d.frame(1000 / 60); // asks for 16,667 steps
    expect(d.updates).toBe(DEFAULT_MAX_STEPS_PER_FRAME);
    expect(d.loop.behind).toBe(true);
    expect(d.behind).toEqual([true]);
    // The dropped time is not owed: the accumulator holds less than one step.
    expect(d.loop.accumulator).toBeLessThan(1e-6);
  });

  it('stops stepping when a frame has spent its budget of real time', () => {
    const d = drowning({ dt: 1 / 120, stepCostMs: 5 }); // 5 ms a step, budget 12 ms
    d.loop.start();
    d.frame(0);
    d.frame(250); // asks for 30 steps
    expect(d.updates).toBe(3); // 0, 5, 10 ms spent before each: the fourth would start at 15
    expect(d.loop.behind).toBe(true);
  });

  it('clears "behind" after a second of frames that kept up, and on pause', () => {
    const d = drowning({ dt: 1 / 100, maxStepsPerFrame: 2 });
    d.loop.start();
    d.frame(0);
    d.frame(50); // 5 steps asked, 2 run
    expect(d.behind).toEqual([true]);
    for (let i = 0; i < 59; i++) d.frame(10); // one step each: keeps up
    expect(d.loop.behind).toBe(true);
    d.frame(10);
    expect(d.loop.behind).toBe(false);
    expect(d.behind).toEqual([true, false]);
    d.frame(50);
    expect(d.loop.behind).toBe(true);
    d.loop.pause();
    expect(d.loop.behind).toBe(false);
  });

  it('rejects a cap that is not a whole number ≥ 1', () => {
    for (const bad of [0, -1, 1.5, Number.NaN]) {
      expect(() =>
        createLoop({ dt: 0.01, update: () => {}, render: () => {}, maxStepsPerFrame: bad }),
      ).toThrow(RangeError);
    }
  });
});

describe('stepInChunks', () => {
  it('advances exactly n steps, paused, spread over frames by the budget', async () => {
    let t = 0;
    const queue: Array<() => void> = [];
    const scheduler = { request: (cb: () => void) => (queue.push(cb), queue.length), cancel() {} };
    const clock = { now: () => t };
    const loop = createLoop({
      dt: 0.01,
      update: () => (t += 1), // 1 ms a step
      render: () => {},
      clock,
      scheduler,
    });
    const progress: number[] = [];
    const run = stepInChunks(loop, 100, {
      budgetMs: 10,
      clock,
      scheduler,
      onProgress: (done) => progress.push(done),
    });
    expect(loop.paused).toBe(true);
    expect(loop.ticks).toBeGreaterThan(0);
    expect(loop.ticks).toBeLessThan(100); // the first chunk stopped at its budget
    while (queue.length > 0) queue.shift()!();
    await expect(run.done).resolves.toBe(100);
    expect(loop.ticks).toBe(100);
    expect(progress.at(-1)).toBe(100);
    expect(progress.length).toBeGreaterThan(2);
  });

  it('stops early when cancelled', async () => {
    let t = 0;
    const queue: Array<() => void> = [];
    const scheduler = { request: (cb: () => void) => (queue.push(cb), 1), cancel() {} };
    const clock = { now: () => t };
    const loop = createLoop({
      dt: 0.01,
      update: () => (t += 1),
      render: () => {},
      clock,
      scheduler,
    });
    const run = stepInChunks(loop, 1000, { budgetMs: 5, clock, scheduler });
    const first = loop.ticks;
    run.cancel();
    while (queue.length > 0) queue.shift()!();
    await expect(run.done).resolves.toBe(first);
    expect(loop.ticks).toBe(first);
  });
});

describe('a settled loop sleeps', () => {
  function sleepy(settledWhen: () => boolean) {
    const time = fakeTime();
    const updates: number[] = [];
    let renders = 0;
    const loop = createLoop({
      dt: 1 / 100,
      clock: time.clock,
      scheduler: time.scheduler,
      update: (d) => updates.push(d),
      render: () => renders++,
      settled: settledWhen,
    });
    return { time, loop, updates, renders: () => renders };
  }

  it('requests no frame after one that ends paused, and draws once more on pause', () => {
    let paused = false;
    const s = sleepy(() => paused);
    s.loop.start();
    s.time.advance(0);
    s.time.advance(10);
    expect(s.time.hasPending).toBe(true);
    s.loop.pause();
    paused = true;
    s.time.advance(10); // the frame that draws the paused state
    expect(s.loop.sleeping).toBe(true);
    expect(s.time.hasPending).toBe(false);
    const drawn = s.renders();
    s.time.advance(5000); // nothing is scheduled: no frame, no render
    expect(s.renders()).toBe(drawn);
  });

  it('wakes on wake() and on resume(), and simulates none of the time asleep', () => {
    let rest = true;
    const s = sleepy(() => rest);
    s.loop.start();
    s.time.advance(0);
    expect(s.loop.sleeping).toBe(true);
    s.time.advance(10_000); // ten seconds asleep
    s.loop.wake();
    expect(s.loop.sleeping).toBe(false);
    rest = false;
    const before = s.updates.length;
    s.time.advance(0); // first frame after waking: the timing origin only
    expect(s.updates.length).toBe(before);
    s.time.advance(30);
    expect(s.updates.length - before).toBe(3); // 30 ms at dt 10 ms, not 0.25 s of catch-up
    rest = true;
    s.time.advance(10);
    expect(s.loop.sleeping).toBe(true);
    s.loop.pause();
    s.time.advance(10);
    s.loop.resume();
    expect(s.time.hasPending).toBe(true);
  });

  it('step() draws while asleep; a loop without `settled` never sleeps', () => {
    const s = sleepy(() => true);
    s.loop.start();
    s.time.advance(0);
    const drawn = s.renders();
    s.loop.step(2);
    expect(s.updates).toHaveLength(2);
    expect(s.renders()).toBe(drawn + 1);
    const plain = setup();
    plain.loop.start();
    plain.loop.pause();
    for (let i = 0; i < 5; i++) plain.time.advance(10);
    expect(plain.loop.sleeping).toBe(false);
    expect(plain.time.hasPending).toBe(true);
  });
});

describe('a loop that falls asleep at rest', () => {
  it('clears "behind": a scene at rest is not running slow, so its notice must go', () => {
    // Without the clear, a table that came to rest while the loop was dropping time kept
    // "Can't keep up" on screen until the next input, with no frames left to clear it.
    const time = fakeTime();
    const behind: boolean[] = [];
    let rest = false;
    const loop = createLoop({
      dt: 1 / 100,
      maxStepsPerFrame: 1,
      clock: time.clock,
      scheduler: time.scheduler,
      update: () => {},
      render: () => {},
      onBehind: (b) => behind.push(b),
      settled: () => rest,
    });
    loop.start();
    time.advance(0);
    time.advance(50); // five steps due, one allowed: time is dropped
    expect(loop.behind).toBe(true);
    rest = true;
    time.advance(50);
    expect(loop.sleeping).toBe(true);
    expect(loop.paused).toBe(false);
    expect(loop.behind).toBe(false);
    expect(behind).toEqual([true, false]);
  });
});
