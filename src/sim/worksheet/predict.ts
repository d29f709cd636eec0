/**
 * Predict, then reveal: the student types n, P and vf for the coming bounce;
 * this checks each against the worksheet's construction and, when wrong, names the usual mistake.
 * Pure: no DOM, no state.
 *
 * The truth is the worksheet's Q4–Q5 recipe: perp = Vector2.Perpendicular(wallVec) = (−y, x)
 * (Unity's Perpendicular turns a quarter turn anticlockwise), n = perp.normalized,
 * P = proj(−vi, n) = ((−vi·n)/(n·n))·n, vf = vi + 2P (see bounce.ts for why |vf| = |vi|).
 */
import {
  type Segment,
  type Vec2,
  add,
  length,
  normalize,
  perpendicular,
  scale,
  sub,
  wallVector,
} from '../../physics';
import { bounceConstruction } from './bounce';

export type Prediction = Readonly<{ n: Vec2; P: Vec2; vf: Vec2 }>;

export type FieldVerdict = Readonly<{ ok: boolean; hint: string | null }>;

export type PredictionVerdict = Readonly<{
  /** All three within tolerance. */
  ok: boolean;
  n: FieldVerdict;
  P: FieldVerdict;
  vf: FieldVerdict;
  /** The expected values (shown at the reveal). */
  expected: Prediction;
}>;

/** The worksheet's answers for a ball arriving with `vi` at `wall` (a = bottom, b = top). */
export function expectedPrediction(vi: Vec2, wall: Segment): Prediction {
  const perp = perpendicular(wallVector(wall));
  const n = normalize(perp);
  const c = bounceConstruction(vi, n);
  return { n, P: c.projection, vf: c.vf };
}

/**
 * How far a typed vector may be from the answer: the page shows numbers to two decimals, so a
 * student working from the shown vi and wall ends is off by a few hundredths; more than that
 * scales with the speed (P and vf are as long as vi).
 */
export function tolerance(scaleOf: number): number {
  return 0.02 + 0.005 * Math.abs(scaleOf);
}

const near = (a: Vec2, b: Vec2, tol: number): boolean => length(sub(a, b)) <= tol;

/**
 * Checks a prediction. Each field is judged on its own against the answer; a wrong field gets
 * the hint for the mistake it matches (first match wins), else the recipe for that field.
 * A non-finite number in a field is wrong with "type two numbers" (never NaN in a verdict).
 */
export function checkPrediction(vi: Vec2, wall: Segment, guess: Prediction): PredictionVerdict {
  const expected = expectedPrediction(vi, wall);
  const speed = length(vi);
  const tolN = tolerance(1);
  const tolV = tolerance(speed);
  const finite = (v: Vec2) => Number.isFinite(v.x) && Number.isFinite(v.y);
  const bad: FieldVerdict = { ok: false, hint: 'Type two numbers, x and y.' };

  const nVerdict = ((): FieldVerdict => {
    const g = guess.n;
    if (!finite(g)) return bad;
    if (near(g, expected.n, tolN)) return { ok: true, hint: null };
    const len = length(g);
    if (near(g, scale(expected.n, -1), tolN))
      return {
        ok: false,
        hint:
          'Sign of n flipped: Perpendicular(b − a) turns b − a a quarter turn anticlockwise, (x, y) → (−y, x). ' +
          '(−n would give the same P, but it is not the worksheet’s normalVec.)',
      };
    if (len > 0 && Math.abs(len - 1) > tolN) {
      const dir = scale(g, 1 / len);
      if (near(dir, expected.n, tolN) || near(dir, scale(expected.n, -1), tolN))
        return {
          ok: false,
          hint: `n is not unit length (|n| = ${len.toFixed(2)}): normalise it, divide perp by its length.`,
        };
    }
    return {
      ok: false,
      hint: 'n = normalise(Perpendicular(b − a)): swap the parts of b − a, negate the new x, divide by the length.',
    };
  })();

  const pVerdict = ((): FieldVerdict => {
    const g = guess.P;
    if (!finite(g)) return bad;
    if (near(g, expected.P, tolV)) return { ok: true, hint: null };
    if (near(g, scale(expected.P, -1), tolV))
      return {
        ok: false,
        hint: 'P points along +vi: you projected vi, not −vi. P = proj(−vi, n) points away from the wall.',
      };
    return { ok: false, hint: 'P = proj(−vi, n) = ((−vi · n) / (n · n)) n: a multiple of n.' };
  })();

  const vfVerdict = ((): FieldVerdict => {
    const g = guess.vf;
    if (!finite(g)) return bad;
    if (near(g, expected.vf, tolV)) return { ok: true, hint: null };
    if (near(g, add(vi, expected.P), tolV))
      return { ok: false, hint: 'vf = vi + P: you added P once. vf = vi + 2P.' };
    if (near(g, sub(vi, scale(expected.P, 2)), tolV))
      return {
        ok: false,
        hint: 'That is vi − 2P, which sends the ball further into the wall: P was projected from vi, not −vi.',
      };
    if (near(g, scale(vi, -1), tolV))
      return {
        ok: false,
        hint: 'That is −vi: straight back. Only the part of vi along n turns round; vf = vi + 2P.',
      };
    return { ok: false, hint: 'vf = vi + 2P: add P twice to vi.' };
  })();

  return {
    ok: nVerdict.ok && pVerdict.ok && vfVerdict.ok,
    n: nVerdict,
    P: pVerdict,
    vf: vfVerdict,
    expected,
  };
}
