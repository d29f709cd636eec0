/**
 * The truth's number type: decimal.js at TRUTH_DIGITS significant digits, and the few vector
 * operations it needs. Written here, not borrowed from src/physics, so that the truth shares no
 * code with the methods it judges (tests/lab/truth/independence.test.ts reads the imports).
 */
import Decimal from 'decimal.js';

/**
 * 40 significant digits: the round-off of one contact is then ~1e-40 relative, so even a case
 * whose errors grow by 1e20 over its trusted span stays within 1e-20 of the real answer (and
 * the lockstep check at 24 digits, truth/index.ts, stops the truth where growth would make it
 * less). The truth's tests re-solve cases at 80 digits to show the digits are enough.
 */
export const TRUTH_DIGITS = 40;

/** A Decimal constructor at `digits` significant digits, rounding half to even. */
export function decimalAt(digits: number): typeof Decimal {
  return Decimal.clone({ precision: digits, rounding: Decimal.ROUND_HALF_EVEN });
}

export type Dec = Decimal;
export type DVec = Readonly<{ x: Decimal; y: Decimal }>;

export function dsub(a: DVec, b: DVec): DVec {
  return { x: a.x.minus(b.x), y: a.y.minus(b.y) };
}

export function dadd(a: DVec, b: DVec): DVec {
  return { x: a.x.plus(b.x), y: a.y.plus(b.y) };
}

/** a + s·b. */
export function dmulAdd(a: DVec, s: Decimal, b: DVec): DVec {
  return { x: a.x.plus(s.times(b.x)), y: a.y.plus(s.times(b.y)) };
}

export function ddot(a: DVec, b: DVec): Decimal {
  return a.x.times(b.x).plus(a.y.times(b.y));
}

/** a.x·b.y − a.y·b.x. */
export function dcross(a: DVec, b: DVec): Decimal {
  return a.x.times(b.y).minus(a.y.times(b.x));
}

export function dscale(a: DVec, s: Decimal): DVec {
  return { x: a.x.times(s), y: a.y.times(s) };
}

/** The double nearest each component. */
export function toPlain(v: DVec): { x: number; y: number } {
  return { x: v.x.toNumber(), y: v.y.toNumber() };
}

/**
 * The exact value of the double x as a Decimal. `new Decimal(x)` would take x's shortest decimal
 * form (0.1 for the double 0.1000000000000000055…), which is off by up to half an ulp: enough
 * to turn a graze into a miss. toPrecision(p) is the exact binary value to p digits; 20 digits
 * beyond D's precision make it exact for every purpose here.
 */
export function exactly(D: typeof Decimal, x: number): Decimal {
  if (!Number.isFinite(x)) throw new RangeError(`the truth needs finite numbers (got ${x})`);
  return new D(x.toPrecision(D.precision + 20 > 100 ? 100 : D.precision + 20));
}

/** The exact vector of two doubles. */
export function exactVec(D: typeof Decimal, v: Readonly<{ x: number; y: number }>): DVec {
  return { x: exactly(D, v.x), y: exactly(D, v.y) };
}

/** The wall quantities the solves need, exactly: d = b − a, |d|², and |d| to the precision. */
export function exactWall(
  D: typeof Decimal,
  w: Readonly<{ a: Readonly<{ x: number; y: number }>; b: Readonly<{ x: number; y: number }> }>,
): { a: DVec; b: DVec; d: DVec; dd: Decimal; len: Decimal; left: DVec } {
  const a = exactVec(D, w.a);
  const b = exactVec(D, w.b);
  const d = dsub(b, a);
  const dd = ddot(d, d);
  const len = dd.sqrt();
  // The unit normal on the left of a → b, (−d.y, d.x) / |d| (zero for a point wall).
  const left = len.isZero() ? d : { x: d.y.neg().div(len), y: d.x.div(len) };
  return { a, b, d, dd, len, left };
}
