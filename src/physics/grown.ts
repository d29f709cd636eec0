/**
 * Typed arrays grown by doubling (amortised O(1) per element, Cormen et al., Introduction to
 * Algorithms §17.4): the event loop's buffers keep their capacity between steps, so steady
 * state allocates nothing. Internal to src/physics.
 */

/** `a` if it holds n, else a copy at least twice as long (and at least n, at least 16). */
export function grownFloat(a: Float64Array<ArrayBuffer>, n: number): Float64Array<ArrayBuffer> {
  if (a.length >= n) return a;
  const b = new Float64Array(Math.max(n, 2 * a.length, 16));
  b.set(a);
  return b;
}

/** grownFloat for Int32Array. */
export function grownInt(a: Int32Array<ArrayBuffer>, n: number): Int32Array<ArrayBuffer> {
  if (a.length >= n) return a;
  const b = new Int32Array(Math.max(n, 2 * a.length, 16));
  b.set(a);
  return b;
}
