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
 * the cull costs nothing in hits tested. Every conservative bound of the solvers on sums of
 * coordinates carries this margin: the boxes of walls and balls (wallContacts.ts boxPad, the
 * discrete pairs' grid boxes) and the pair reject's reach (circleContact.ts cannotTouch), whose
 * few roundings are of the same size.
 */
export const BROAD_PHASE_MARGIN = 1e-12;

/**
 * The absolute floor added to a bound on a squared length (cannotTouch's reach²). Squares of
 * numbers below about 1.5e-154 fall below the smallest normal double (2.2e-308) and lose their
 * relative precision, so a relative margin alone cannot keep such a bound conservative; 1e-150
 * (squared: 1e-300) is far above where that starts and far below any length a scene uses.
 */
export const SQUARED_LENGTH_FLOOR = 1e-150;

/**
 * The smallest cell of a ball grid laid over points that may all coincide (balls.ts
 * separateCoincident): any positive width works there, since the boxes inserted are points and
 * coordinates past the grid are clamped to its border cells; 1e-300 keeps (x − min) / cell a
 * number (or +∞, clamped) for every finite coordinate.
 */
export const TINY_CELL = 1e-300;

/**
 * How far past a wall's end the wall's face still claims a touch its end cap misses (the face
 * claims u ∈ [0, 1], u = where along a → b the centre meets the face; capsule.ts). In real
 * numbers a touch just past the end is on the round cap; in doubles the computed crossing of a
 * touch at the end is off along the wall by about
 *   (ε/2)·[3·(S + M) + 8·(D + r + t·M)·(M / |s_m|)],
 * with S = |p| + |a| + |b| (L1, every coordinate), M = |m|₁ the motion, D = |p − a|₁ and s_m the
 * motion across the wall's line: the signed distance s0 = û × (p − a) and the rate s_m round by
 * a few ulps of D and M, t = (±r − s0)/s_m carries that error along the motion amplified by
 * 1/sin of the crossing angle, M/|s_m|, and p + t·m and u add a few ulps of the sizes. So a
 * crossing at a joint can come out as u = 1 + tiny on one wall and u = −tiny on the next; for a
 * cap large against the rounding its cap takes the touch, but a radius-0 ball's cap is a
 * point, and a path grazing the face (sin θ below the rounding over r) misses the cap by the
 * same rounding. The face therefore claims up to
 *   λ = FACE_END_MARGIN·[(S + M) + (D + r + t·M)·(M / |s_m|)]
 * past its end when that end's cap misses: 16ε = (ε/2)·32, four times the bound's larger
 * coefficient. At ordinary angles λ is a few hundred ulps of the coordinates; only a path
 * within about 1e-10 rad of parallel to the wall, whose crossing point is that uncertain in any
 * arithmetic of doubles, has a λ a scene could see.
 */
export const FACE_END_MARGIN = 16 * EPS;

/**
 * After a wall contact the centre must lie on the normal's side of the wall by more than the
 * rounding of the side test, or the next sweep reads the side wrong: a ball of radius r ≫ the
 * rounding is r away and safe, but a radius-0 ball (or a centre put exactly on a wall) is on
 * the line itself, reads the side from its motion, which the bounce has just reversed, and
 * bounces again at t = 0 for ever (or, a rounding past the line, is let through). The side test
 * s0 = û × (c − a) of a centre c = q + η·n placed off the contact point q rounds by at most
 * about (ε/2)·8·(|c| + |a| + |b|) (q's own distance off the line, the differences and the
 * products), so η = SURFACE_OFFSET·(|q| + |a| + |b|) with SURFACE_OFFSET = 16ε, four times that,
 * always reads the right side. Only centres nearer the surface than η are moved (events.ts), to
 * q + max(r, η)·n: every ball of a size above the rounding is left exactly where it touched.
 */
export const SURFACE_OFFSET = 16 * EPS;

/**
 * A contact "adds energy" when the speeds after exceed those before by more than this relative
 * amount (sim/pool, sim/worksheet: the flag the history and the worksheet panel show). A correct
 * bounce with e ≤ 1 never gains in real numbers; computed in doubles (the student's own code
 * included: a normal normalised by a square root, a projection, a subtraction), |v|² moves by
 * at most a few tens of ε relative. 1e-9 is millions of times that, so no correct bounce is ever
 * flagged, and a restitution above 1 + 5e-10 always is.
 */
export const ENERGY_GAIN_TOLERANCE = 1e-9;

/**
 * A contact's measured restitution, −v_n' / v_n, is a ratio of two normal speeds; on a graze
 * the approach speed v_n is below the rounding of the velocity it is taken from (about
 * ε·|v| per component), so the ratio is noise (or ±∞, NaN at v_n = 0). Below
 * GRAZE_SPEED_RATIO·|v| (64ε: a few times the rounding of a dot product of unit n with v) the
 * contact reports the restitution it was given instead (physics/energy.ts).
 */
export const GRAZE_SPEED_RATIO = 64 * EPS;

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
