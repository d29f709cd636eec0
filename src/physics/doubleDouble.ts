/**
 * Double-double arithmetic: a value held as an unevaluated sum hi + lo of two doubles, good to
 * about ε² ≈ 5e-32 relative (Dekker 1971; Shewchuk, "Adaptive Precision Floating-Point
 * Arithmetic", 1997, §2; the QD library's "sloppy" add and multiply). Used only on the rare
 * near-tangent path of the sweeps, where a plain double discriminant would decide a graze by
 * round-off. Pure and allocation-light; no other dependency.
 */

/** hi + lo with |lo| ≤ ulp(hi) / 2. */
export type DD = readonly [hi: number, lo: number];

/** a + b exactly, as s + e (Knuth's TwoSum: six flops, no branch, any order of magnitude). */
function twoSum(a: number, b: number): DD {
  const s = a + b;
  const bv = s - a;
  return [s, a - (s - bv) + (b - bv)];
}

/** Renormalises hi + lo when |hi| ≥ |lo| (Dekker's FastTwoSum). */
function fastTwoSum(a: number, b: number): DD {
  const s = a + b;
  return [s, b - (s - a)];
}

/** 2²⁷ + 1: splits a double into two 26-bit halves whose products are exact (Dekker). */
const SPLITTER = 134217729;

/** a·b exactly, as p + e (Dekker's TwoProduct; valid while |a|, |b| < 2⁹⁹⁶). */
function twoProduct(a: number, b: number): DD {
  const p = a * b;
  const ca = SPLITTER * a;
  const ah = ca - (ca - a);
  const al = a - ah;
  const cb = SPLITTER * b;
  const bh = cb - (cb - b);
  const bl = b - bh;
  return [p, ah * bh - p + ah * bl + al * bh + al * bl];
}

/** The exact difference a − b of two doubles. */
export function ddDiff(a: number, b: number): DD {
  return twoSum(a, -b);
}

/** The exact sum a + b of two doubles. */
export function ddSum(a: number, b: number): DD {
  return twoSum(a, b);
}

export function ddAdd(a: DD, b: DD): DD {
  const [s, e] = twoSum(a[0], b[0]);
  return fastTwoSum(s, e + a[1] + b[1]);
}

export function ddSub(a: DD, b: DD): DD {
  return ddAdd(a, [-b[0], -b[1]]);
}

export function ddMul(a: DD, b: DD): DD {
  const [p, e] = twoProduct(a[0], b[0]);
  return fastTwoSum(p, e + (a[0] * b[1] + a[1] * b[0]));
}

/** The double nearest hi + lo. */
export function ddValue(a: DD): number {
  return a[0] + a[1];
}

/**
 * The ray–circle discriminant |m|²R² − cross(f, m)² in double-double, from the raw inputs so that
 * no rounding happens before it: f = p − q, m = ma − mb, R = ra + rb, all formed exactly. The
 * identity behind it: (f·m)² − |m|²(|f|² − R²) = |m|²R² − (|f|²|m|² − (f·m)²) and Lagrange's
 * |f|²|m|² − (f·m)² = cross(f, m)², so the difference of two nearly equal squares becomes the
 * difference |m|²R² − cross², which the double-double products keep to ~ε² of its terms.
 */
export function ddDiscriminant(
  px: number,
  py: number,
  qx: number,
  qy: number,
  max: number,
  may: number,
  mbx: number,
  mby: number,
  ra: number,
  rb: number,
): number {
  const fx = ddDiff(px, qx);
  const fy = ddDiff(py, qy);
  const mx = ddDiff(max, mbx);
  const my = ddDiff(may, mby);
  const R = ddSum(ra, rb);
  const cross = ddSub(ddMul(fx, my), ddMul(fy, mx));
  const mm = ddAdd(ddMul(mx, mx), ddMul(my, my));
  return ddValue(ddSub(ddMul(mm, ddMul(R, R)), ddMul(cross, cross)));
}
