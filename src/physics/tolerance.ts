/**
 * Every numerical tolerance of the collision maths, named once (as Box2D names B2_LINEAR_SLOP),
 * each with the derivation of its value. ε = Number.EPSILON = 2⁻⁵² ≈ 2.22e-16 is the spacing of
 * doubles at 1, so one rounding of x moves it by at most ε·|x| / 2 (an "ulp" of x is ε·|x|).
 * Nothing else in src/physics may use a bare small constant.
 */

/** Machine epsilon, 2⁻⁵²: the relative spacing of doubles. */
export const EPS = Number.EPSILON;

/**
 * The broad phase's margin, relative to the sizes summed (|p| + |m| + r). The box test computes
 * p + m and then ± (r + margin), three roundings of at most ε/2 · (|p| + |m| + r) each, so a touch
 * that is exact in real numbers can be lost by at most 1.5ε·(…) ≈ 3.3e-16·(…). 1e-12 is about
 * 3000 times that: it never drops a touch, and it widens the box by far less than any ball, so
 * the cull costs nothing in hits tested. (Kept at the value the sweeps have always used.)
 */
export const BROAD_PHASE_MARGIN = 1e-12;

/**
 * Below this, |d|² of a segment's direction d is subnormal or close to it (the smallest normal
 * double is 2.2e-308, and |d|² of a d of 1e-100 is 1e-200): d / √|d|² then loses digits, so the
 * unit vector is built by unitOrNull, which scales first. Any value between ~1e-290 and ~1e-30
 * works; 1e-200 keeps the ordinary path for every segment longer than 1e-100.
 */
export const TINY_SQUARED_LENGTH = 1e-200;

/**
 * When the ray–circle discriminant D = |m|²R² − cross(f, m)² is this small a fraction of
 * cross(f, m)², the graze is decided and timed again in double-double arithmetic.
 *
 * Why: computed in doubles, cross(f, m) is off by about 2ε·|f||m| (f = p − c is rounded too), so
 * D is off by about 4ε·|m|²·d·|f| with d = |cross| / |m| the ray's distance from the centre.
 * The chord half-length is w = √(D) / |m|, and t = (L − w) / |m| with L ≈ |f|, so the relative
 * error of t is about Δw / |f| = 2ε·d / w, independent of how far away the ray starts. Keeping
 * that below 1e-13 needs w ≥ 2ε·d·1e13 ≈ 4.4e-3·d, i.e. D ≥ 2e-5·cross². Below 1e-4·cross² (a
 * graze shallower than about 5e-5 of the radius: rare) the discriminant is recomputed from the
 * exact differences, which makes t good to a few ε and the hit/miss decision exact to about
 * ε² of the coordinates. |D| is compared, so clear misses (D ≪ 0) never take the slow path.
 */
export const NEAR_TANGENT_RATIO = 1e-4;
