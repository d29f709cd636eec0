/**
 * The scenes' one seeded pseudo-random generator (Pong's serve angles and AI errors, the pool
 * rack's gaps, the generated sounds' noise). It lives in sim, not physics: physics has no
 * randomness. The generator's whole state is one 32-bit integer kept in the scene state, so
 * every step stays a pure function; `mulberry32(seed)` wraps it as a closure where that is simpler.
 *
 * Algorithm: mulberry32 (Tommy Ettinger, public domain) — a 32-bit counter passed through an
 * integer hash; period 2^32, good enough for games, not for cryptography.
 */

/** One draw: `value` uniform in [0, 1) and the generator's next state. */
export type RandomDraw = Readonly<{ value: number; state: number }>;

/** Turns any finite number into a generator state (an unsigned 32-bit integer). */
export function seedRandom(seed: number): number {
  if (!Number.isFinite(seed)) throw new RangeError(`seed must be a finite number (got ${seed})`);
  return Math.floor(Math.abs(seed)) >>> 0;
}

/** The next uniform value in [0, 1) after generator state `state`, with the following state. */
export function nextRandom(state: number): RandomDraw {
  const s = (state + 0x6d2b79f5) >>> 0;
  let t = s;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return { value: ((t ^ (t >>> 14)) >>> 0) / 4294967296, state: s };
}

/**
 * A bell-shaped value with mean 0 and standard deviation 1, bounded to [−3, 3]: the sum of three
 * uniforms (Irwin–Hall, variance 3/12) shifted by −1.5 and scaled by 2 (so variance 1).
 */
export function nextGaussian(state: number): RandomDraw {
  const a = nextRandom(state);
  const b = nextRandom(a.state);
  const c = nextRandom(b.state);
  return { value: (a.value + b.value + c.value - 1.5) * 2, state: c.state };
}

/** A uniform value in [min, max) with the following state. */
export function nextInRange(state: number, min: number, max: number): RandomDraw {
  const d = nextRandom(state);
  return { value: min + (max - min) * d.value, state: d.state };
}

/** The same generator as a closure: each call returns the next uniform value in [0, 1). */
export function mulberry32(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    const d = nextRandom(state);
    state = d.state;
    return d.value;
  };
}
