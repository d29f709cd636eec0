/**
 * Judging one answer against the reference, and the one-line hint that names the mistake it shows:
 * for the vector exercises here (wallVec, normalVec, the response), for the ball exercises in
 * hintsBall.ts. Each hint is checked by the catalogue of typical wrong answers
 * (tests/student/catalogue.ts): every one of them fails with its own hint.
 */
import {
  type Vec2,
  dot,
  length,
  normalize,
  perpendicular,
  project,
  reflect,
  wallCenter,
  wallVector,
} from '../physics';
import type { Case } from './cases';
import type { StudentWall } from './exercises';
import { type BallMotion, referenceNormalVector } from './reference';
import type { Returned } from './shape';
import type { HelperCall } from './sandboxProtocol';
import { collidingHint, motionHint } from './hintsBall';
import {
  commonVectorHint,
  differs,
  fmt,
  fmtVec,
  near,
  neg,
  plus,
  sameVec,
  swap,
  times,
} from './hintText';

export { beyondEndHint } from './hintsBall';
export { fmt, fmtVec, sameVec } from './hintText';

export type Verdict = Readonly<{ ok: boolean; hint: string | null }>;

function wallVectorHint(c: Case, got: Vec2, expected: Vec2): string {
  const w = c.args[0] as StudentWall;
  if (sameVec(got, plus(w.a, w.b)) && !sameVec(w.a, { x: 0, y: 0 })) {
    return `You added the ends: a + b = ${fmtVec(got)}. wallVec runs from the bottom to the top: b − a.`;
  }
  if (sameVec(got, wallCenter(w))) {
    return `That is the wall's centre, (a + b) / 2 = ${fmtVec(got)}, a point: wallVec is the vector b − a.`;
  }
  if (sameVec(got, w.b) && !sameVec(w.a, { x: 0, y: 0 })) {
    return `You returned the top point b ${fmtVec(got)}: wallVec is the vector from the bottom to the top, b − a.`;
  }
  if (length(expected) > 0 && sameVec(got, normalize(expected)) && !near(length(expected), 1)) {
    return `Normalised: wallVec keeps the wall's length (|b − a| = ${fmt(length(expected))}); only normalVec has length 1.`;
  }
  if (sameVec(got, times(expected, 0.5))) {
    return 'Half of wallVec: (b − a) / 2 runs from the centre to the top; wallVec is all of b − a.';
  }
  return (
    commonVectorHint(got, expected, false) ??
    `${differs(got, expected)} wallVec = top − bottom = b − a.`
  );
}

function normalHint(c: Case, got: Vec2, expected: Vec2): string {
  const wall = c.args[0] as StudentWall;
  const along = wallVector(wall);
  const perp = perpendicular(along);
  if (c.tags.includes('zeroLength')) {
    return 'A wall of zero length (top on bottom): wallVec = (0, 0), so there is no normal; Unity’s .normalized gives (0, 0) there (dividing by |wallVec| = 0 gives NaN).';
  }
  if (c.property === 'unitLength' && !near(length(got), 1)) {
    return `Not normalised: |n| = ${fmt(length(got))}, it must be 1 (use .normalized).`;
  }
  if (c.property === 'perpendicular' && !near(dot(got, along) / length(along), 0, length(got))) {
    return `Wrong axis: n · wallVec = ${fmt(dot(got, along))}, but a normal is perpendicular to the wall (0).`;
  }
  if (sameVec(got, neg(expected)) && length(expected) > 0) {
    return `The other normal: (y, −x) turns wallVec clockwise. Vector2.Perpendicular turns it counter-clockwise, (−y, x): here ${fmtVec(expected)}.`;
  }
  if (sameVec(got, normalize(along)) || sameVec(got, neg(normalize(along)))) {
    return 'Wrong axis: this runs along the wall; the normal is wallVec.Perpendicular().normalized.';
  }
  if (sameVec(got, normalize(swap(along))) && !sameVec(swap(along), perp)) {
    return `x and y swapped but no minus sign: (y, x) is not perpendicular. Perpendicular is (−y, x): ${fmtVec(expected)}.`;
  }
  const l = length(along);
  if (l > 0 && !near(l, 1) && sameVec(got, times(perp, 1 / (l * l)))) {
    return `Divided by |wallVec|² = ${fmt(l * l)} instead of |wallVec| = ${fmt(l)}: normalising divides by the length itself.`;
  }
  if (
    length(wall.b) > 0 &&
    !sameVec(wall.a, { x: 0, y: 0 }) &&
    sameVec(got, normalize(perpendicular(wall.b)))
  ) {
    return 'The perpendicular of the top point b, not of wallVec = b − a: a point is not a direction.';
  }
  return commonVectorHint(got, expected, true) ?? differs(got, expected);
}

function responseHint(c: Case, got: Vec2, expected: Vec2): string {
  const vi = c.args[0] as Vec2;
  const wall = c.args[1] as StudentWall;
  const n = referenceNormalVector(wall);
  const perp = perpendicular(wallVector(wall));
  const p = project(neg(vi), n); // P = Proj(−vi, n)
  if (c.tags.includes('zeroLength')) {
    return 'A wall of zero length has no normal (n = (0, 0)), so P = 0 and vf = vi. Dividing by |wallVec| = 0 by hand gives NaN: use .normalized and Project.';
  }
  const k = -2 * dot(vi, perp);
  if (length(perp) !== 1 && length(vi) > 0 && sameVec(got, plus(vi, times(perp, k)))) {
    return 'Not normalised: P = (−vi · perp) perp needs a unit n = perp.normalized (or use Project).';
  }
  if (c.property === 'speedKept' && !near(length(got), length(vi), length(vi))) {
    return `Speed changed: |vf| = ${fmt(length(got))} but |vi| = ${fmt(length(vi))}; a bounce keeps the speed.`;
  }
  if (c.property === 'normalReversed' && !near(dot(got, n), -dot(vi, n), length(vi))) {
    return `vf · n = ${fmt(dot(got, n))} should be −vi · n = ${fmt(-dot(vi, n))}: only the part along n flips.`;
  }
  if (length(vi) > 0 && !sameVec(vi, expected) && sameVec(got, vi)) {
    return 'vf = vi: the velocity did not change; set vf = 2 * P + vi.';
  }
  if (length(p) > 0 && sameVec(got, times(p, 2))) {
    return `You returned 2P = ${fmtVec(got)} only: vf = 2 * P + vi (add vi back).`;
  }
  if (length(p) > 0 && sameVec(got, plus(vi, p))) {
    return 'P was added once: vf = 2 * P + vi (twice, to flip the normal part).';
  }
  if (length(p) > 0 && sameVec(got, plus(vi, neg(p)))) {
    return 'P was subtracted once: vf = vi − P only halves the normal part; vf = 2 * P + vi flips it.';
  }
  if (length(p) > 0 && sameVec(got, plus(vi, times(p, -2)))) {
    return 'Sign: vf = vi − 2P pushes the ball into the wall; P = Proj(−vi, n) (of minus vi), vf = 2 * P + vi.';
  }
  const along = normalize(wallVector(wall));
  if (length(along) > 0 && !sameVec(expected, got) && sameVec(got, reflect(vi, along))) {
    return 'You reflected across the wall’s own direction: n must be the normal (Perpendicular of wallVec), not wallVec.';
  }
  if (sameVec(got, neg(vi)) && !sameVec(neg(vi), expected)) {
    return 'vf = −vi only works head-on: reflect just the part of vi along n.';
  }
  return commonVectorHint(got, expected, false) ?? differs(got, expected);
}

function motionOk(got: BallMotion, expected: BallMotion): boolean {
  return sameVec(got.position, expected.position) && sameVec(got.velocity, expected.velocity);
}

/**
 * Is the answer right (or, for a property case, does it keep the property), and if not, why.
 * `calls`: the helpers the update order's code called, in order (the sandbox records them).
 */
export function judge(
  c: Case,
  got: Returned,
  expected: Returned,
  calls: readonly HelperCall[] | null = null,
): Verdict {
  switch (c.exercise) {
    case 'isColliding': {
      const ok = got === expected;
      return { ok, hint: ok ? null : collidingHint(c, got as boolean) };
    }
    case 'boundary':
    case 'updateOrder': {
      const ok = motionOk(got as BallMotion, expected as BallMotion);
      return {
        ok,
        hint: ok ? null : motionHint(c, got as BallMotion, expected as BallMotion, calls),
      };
    }
    case 'wallVector': {
      const ok = sameVec(got as Vec2, expected as Vec2);
      return { ok, hint: ok ? null : wallVectorHint(c, got as Vec2, expected as Vec2) };
    }
    case 'normalVector': {
      const g = got as Vec2;
      const along = wallVector(c.args[0] as StudentWall);
      let ok: boolean;
      if (c.property === 'unitLength') ok = near(length(g), 1);
      else if (c.property === 'perpendicular') {
        ok = near(dot(g, along) / length(along), 0) && length(g) > 0.5;
      } else ok = sameVec(g, expected as Vec2);
      return { ok, hint: ok ? null : normalHint(c, g, expected as Vec2) };
    }
    case 'response': {
      const g = got as Vec2;
      const vi = c.args[0] as Vec2;
      const n = referenceNormalVector(c.args[1] as StudentWall);
      let ok: boolean;
      if (c.property === 'speedKept') ok = near(length(g), length(vi), length(vi));
      else if (c.property === 'normalReversed') ok = near(dot(g, n), -dot(vi, n), length(vi));
      else ok = sameVec(g, expected as Vec2);
      return { ok, hint: ok ? null : responseHint(c, g, expected as Vec2) };
    }
  }
}
