/**
 * Judging a student's answer against the reference, and the one-line hint that names what
 * differs: the sign, not normalised, the wrong axis, x and y swapped, `<` for `<=`, vf = vi,
 * the ball left inside the wall. Tolerance: 1e-6 relative (an equivalent formula may round
 * differently; a real mistake is far larger).
 */
import {
  type Vec2,
  closestPointOnSegment,
  dot,
  length,
  sub,
  wallCenter,
  wallVector,
} from '../physics';
import type { Case } from './cases';
import type { StudentBall, StudentWall } from './exercises';
import { type BallMotion, referenceNormalVector } from './reference';
import type { Returned } from './shape';

export type Verdict = Readonly<{ ok: boolean; hint: string | null }>;

const TOL = 1e-6;

function near(a: number, b: number, scale = 1): boolean {
  return Math.abs(a - b) <= TOL * Math.max(1, Math.abs(scale));
}

/** a ≈ b, component-wise, relative to the larger length. */
export function sameVec(a: Vec2, b: Vec2): boolean {
  const s = Math.max(length(a), length(b));
  return near(a.x, b.x, s) && near(a.y, b.y, s);
}

/** Numbers as the hints print them. */
export function fmt(x: number): string {
  if (Object.is(x, -0)) return '0';
  const r = Math.round(x * 1000) / 1000;
  return String(r === 0 ? 0 : r);
}

export function fmtVec(v: Vec2): string {
  return `(${fmt(v.x)}, ${fmt(v.y)})`;
}

const neg = (v: Vec2): Vec2 => ({ x: -v.x, y: -v.y });
const swap = (v: Vec2): Vec2 => ({ x: v.y, y: v.x });

/** Same direction, different length: the ratio |got| / |expected|, else null. */
function parallelRatio(got: Vec2, expected: Vec2): number | null {
  const lg = length(got);
  const le = length(expected);
  if (lg === 0 || le === 0) return null;
  const cos = dot(got, expected) / (lg * le);
  return cos > 1 - 1e-9 ? lg / le : null;
}

/** The hints every vector answer shares, tried in order; null when none fits. */
function commonVectorHint(got: Vec2, expected: Vec2, unit: boolean): string | null {
  if (length(expected) > 0 && sameVec(got, neg(expected))) {
    return `Sign: your vector ${fmtVec(got)} points the opposite way to ${fmtVec(expected)}.`;
  }
  if (expected.x !== expected.y && sameVec(got, swap(expected))) {
    return `x and y swapped: you returned ${fmtVec(got)}, the answer is ${fmtVec(expected)}.`;
  }
  const ratio = parallelRatio(got, expected);
  if (ratio !== null) {
    if (unit) {
      return `Not normalised: right direction, but |n| = ${fmt(length(got))}; a normal has length 1 (use .normalized).`;
    }
    return `Right direction, wrong length: ${fmt(ratio)} × the answer ${fmtVec(expected)}.`;
  }
  const lg = length(got);
  if (
    lg > 0 &&
    length(expected) > 0 &&
    Math.abs(dot(got, expected)) <= 1e-9 * lg * length(expected)
  ) {
    return `Wrong axis: your vector ${fmtVec(got)} is at 90° to the answer ${fmtVec(expected)}.`;
  }
  return null;
}

function differs(got: Vec2, expected: Vec2): string {
  return `Expected ${fmtVec(expected)}, got ${fmtVec(got)}.`;
}

function wallVectorHint(got: Vec2, expected: Vec2): string {
  return (
    commonVectorHint(got, expected, false) ??
    `${differs(got, expected)} wallVec = top − bottom = b − a.`
  );
}

function normalHint(c: Case, got: Vec2, expected: Vec2): string {
  const wall = c.args[0] as StudentWall;
  const along = wallVector(wall);
  if (c.property === 'unitLength' && !near(length(got), 1)) {
    return `Not normalised: |n| = ${fmt(length(got))}, it must be 1 (use .normalized).`;
  }
  if (c.property === 'perpendicular' && !near(dot(got, along) / length(along), 0, length(got))) {
    return `Wrong axis: n · wallVec = ${fmt(dot(got, along))}, but a normal is perpendicular to the wall (0).`;
  }
  if (parallelRatio(got, along) !== null || parallelRatio(neg(got), along) !== null) {
    return 'Wrong axis: this runs along the wall; the normal is wallVec.Perpendicular().normalized.';
  }
  return commonVectorHint(got, expected, true) ?? differs(got, expected);
}

function responseHint(c: Case, got: Vec2, expected: Vec2): string {
  const vi = c.args[0] as Vec2;
  const wall = c.args[1] as StudentWall;
  const n = referenceNormalVector(wall);
  const perp = { x: -wallVector(wall).y, y: wallVector(wall).x };
  const k = -2 * dot(vi, perp);
  if (
    length(perp) !== 1 &&
    length(vi) > 0 &&
    sameVec(got, { x: vi.x + k * perp.x, y: vi.y + k * perp.y })
  ) {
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
  const p = { x: (expected.x - vi.x) / 2, y: (expected.y - vi.y) / 2 };
  if (length(p) > 0 && sameVec(got, { x: vi.x + p.x, y: vi.y + p.y })) {
    return 'P was added once: vf = 2 * P + vi (twice, to flip the normal part).';
  }
  if (length(p) > 0 && sameVec(got, { x: vi.x - 2 * p.x, y: vi.y - 2 * p.y })) {
    return 'Sign: vf = vi − 2P pushes the ball into the wall; P = Proj(−vi, n), vf = 2 * P + vi.';
  }
  if (sameVec(got, neg(vi)) && !sameVec(neg(vi), expected)) {
    return 'vf = −vi only works head-on: reflect just the part of vi along n.';
  }
  return commonVectorHint(got, expected, false) ?? differs(got, expected);
}

/**
 * A ball past an end that an infinite-line test calls colliding (docs/architecture.md, "Student
 * code": the wall is a segment). The numbers: |n·(p − centre)|, the distance from the wall's line,
 * is within r, but the nearest point of the wall is the end itself and it is farther than r.
 */
export function beyondEndHint(ball: StudentBall, wall: StudentWall): string {
  const p = ball.position;
  const line = Math.abs(dot(sub(p, wallCenter(wall)), referenceNormalVector(wall)));
  const q = closestPointOnSegment(p, wall);
  const end = length(sub(q, wall.a)) <= length(sub(q, wall.b)) ? 'bottom end a' : 'top end b';
  return (
    `Past the ${end} ${fmtVec(q)}: the centre is ${fmt(line)} from the wall's infinite line ` +
    `(n·(p − centre) ≤ r = ${fmt(ball.radius)}), but ${fmt(length(sub(p, q)))} from the wall's ` +
    `nearest point, its end, so the ball misses. The wall ends at a and b: keep the projection ` +
    `between them (clamp t to 0…1) and measure to that point.`
  );
}

function collidingHint(c: Case, got: boolean): string {
  const b = c.args[0] as StudentBall;
  if (c.tags.includes('touching') && !got) {
    return '`<` for `<=`: the ball exactly touches (distance = radius), which counts as colliding.';
  }
  if (c.tags.includes('beyondEnd') && got) return beyondEndHint(b, c.args[1] as StudentWall);
  if (c.tags.includes('wallEnd') && !got) {
    return 'Near a wall end: the closest point is the end itself, and it is within the radius.';
  }
  return got
    ? `Says colliding, but the ball (r = ${fmt(b.radius)}) is clear of the wall.`
    : `Says not colliding, but the wall is within the radius (${fmt(b.radius)}) of the centre.`;
}

function motionHint(c: Case, got: BallMotion, expected: BallMotion): string {
  const b = c.args[0] as StudentBall;
  const vi = b.velocity;
  const pi = b.position;
  const unchanged = sameVec(got.position, pi) && sameVec(got.velocity, vi);
  if (c.tags.includes('scoring') && !unchanged && c.exercise === 'boundary') {
    return 'The left and right edges are goals: leave the ball as it is, so the game scores the point.';
  }
  if (unchanged) {
    if (c.tags.includes('touching')) {
      return '`>` for `>=`: the ball exactly touches the wall (y + radius = the wall), so it bounces.';
    }
    return 'Nothing changed: the ball is past the wall, so flip velocity.y and move it back inside.';
  }
  if (c.exercise === 'updateOrder') {
    const bounds = c.args[1] as { min: Vec2; max: Vec2 };
    const y = got.position.y;
    if (y + b.radius > bounds.max.y || y - b.radius < bounds.min.y) {
      return `The ball ends the step inside the wall (y = ${fmt(y)}), still heading ${fmtVec(got.velocity)}: it moved after the check, so nothing corrected it. Check after moving (Q3c).`;
    }
  }
  const vOk = sameVec(got.velocity, expected.velocity);
  const pOk = sameVec(got.position, expected.position);
  if (
    !vOk &&
    sameVec(got.velocity, { x: -vi.x, y: vi.y }) &&
    !sameVec(expected.velocity, got.velocity)
  ) {
    return 'Wrong axis: you flipped velocity.x; the top and bottom walls flip velocity.y.';
  }
  if (!vOk && sameVec(got.velocity, swap(expected.velocity))) {
    return `x and y swapped in the velocity: got ${fmtVec(got.velocity)}, expected ${fmtVec(expected.velocity)}.`;
  }
  if (vOk && !pOk) {
    if (sameVec(got.position, pi)) {
      return 'The velocity is flipped but the ball is left inside the wall: put it back at the wall minus its radius (Q3b).';
    }
    const edge =
      expected.position.y > 0 ? expected.position.y + b.radius : expected.position.y - b.radius;
    if (near(got.position.y, 2 * edge - expected.position.y, edge)) {
      return `Sign: the centre is put past the wall (y = ${fmt(got.position.y)}); inside is the wall ∓ radius = ${fmt(expected.position.y)}.`;
    }
    if (near(got.position.y, edge, edge)) {
      return `The ball's edge, not its centre, should touch the wall: y = ${fmt(edge)} ∓ radius.`;
    }
    if (near(got.position.y, expected.position.y) && !near(got.position.x, expected.position.x)) {
      return `Wrong axis: position.x changed (${fmt(pi.x)} → ${fmt(got.position.x)}); the top and bottom walls only move y.`;
    }
    return `Position: expected ${fmtVec(expected.position)}, got ${fmtVec(got.position)}.`;
  }
  if (!vOk && pOk) {
    const common = commonVectorHint(got.velocity, expected.velocity, false);
    return `Velocity: ${common ?? differs(got.velocity, expected.velocity)}`;
  }
  if (c.exercise === 'updateOrder') {
    return `Expected the ball at ${fmtVec(expected.position)} heading ${fmtVec(expected.velocity)}, got ${fmtVec(got.position)} heading ${fmtVec(got.velocity)}: check after moving (Q3c).`;
  }
  return `Expected position ${fmtVec(expected.position)} and velocity ${fmtVec(expected.velocity)}, got ${fmtVec(got.position)} and ${fmtVec(got.velocity)}.`;
}

function motionOk(got: BallMotion, expected: BallMotion): boolean {
  return sameVec(got.position, expected.position) && sameVec(got.velocity, expected.velocity);
}

/** Is the answer right (or, for a property case, does it keep the property), and if not, why. */
export function judge(c: Case, got: Returned, expected: Returned): Verdict {
  switch (c.exercise) {
    case 'isColliding': {
      const ok = got === expected;
      return { ok, hint: ok ? null : collidingHint(c, got as boolean) };
    }
    case 'boundary':
    case 'updateOrder': {
      const ok = motionOk(got as BallMotion, expected as BallMotion);
      return { ok, hint: ok ? null : motionHint(c, got as BallMotion, expected as BallMotion) };
    }
    case 'wallVector': {
      const ok = sameVec(got as Vec2, expected as Vec2);
      return { ok, hint: ok ? null : wallVectorHint(got as Vec2, expected as Vec2) };
    }
    case 'normalVector': {
      const g = got as Vec2;
      const wall = c.args[0] as StudentWall;
      let ok: boolean;
      if (c.property === 'unitLength') ok = near(length(g), 1);
      else if (c.property === 'perpendicular') {
        const along = wallVector(wall);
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
