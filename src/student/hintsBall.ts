/**
 * The hints of the exercises about a ball: Pong's HandleBoundaryCollision and FixedUpdate order
 * (from the ball it returns and, for FixedUpdate, the helper calls it made), and IsCollidingWith
 * (from where the ball is: the distances a typical wrong test would use, worked out for the case).
 * A hint names a mistake only when the case shows it; otherwise it says what differs.
 */
import {
  type Vec2,
  closestPointOnSegment,
  dot,
  length,
  normalize,
  perpendicular,
  sub,
  wallCenter,
  wallVector,
} from '../physics';
import type { Case } from './cases';
import type { StudentBall, StudentBounds, StudentWall } from './exercises';
import { type BallMotion, referenceNormalVector } from './reference';
import type { HelperCall } from './sandboxProtocol';
import { commonVectorHint, differs, fmt, fmtVec, near, sameVec, swap } from './hintText';

/**
 * A ball past an end that the worksheet's line test calls colliding: |n·(p − centre)|, the
 * distance from the wall's line, is within r, but the nearest point of the wall is the end
 * itself and it is farther than r (a "beyond the worksheet" case).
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

/** IsCollidingWith's hint: which of the usual wrong distances explains the answer here. */
export function collidingHint(c: Case, got: boolean): string {
  const b = c.args[0] as StudentBall;
  const w = c.args[1] as StudentWall;
  const r = b.radius;
  const p = b.position;
  if (c.challenge && c.tags.includes('zeroLength')) {
    return `A wall of zero length is a point ${fmtVec(w.a)}: its normal is (0, 0), so a line test cannot see it. The ball is ${fmt(length(sub(p, w.a)))} from that point (r = ${fmt(r)}).`;
  }
  if (c.tags.includes('beyondEnd') && got) return beyondEndHint(b, w);
  const d = lineDistance(b, w);
  const tail = `the centre is ${fmt(d)} from the wall (r = ${fmt(r)})`;
  if (got) return `Says colliding, but ${tail}: the ball is clear of the wall.`;
  if (c.tags.includes('touching') && near(d, r)) {
    return '`<` for `<=`? The ball exactly touches (distance = radius), which counts as colliding.';
  }
  // Which wrong test it is, the answers over all the cases tell (collidingModels, judge.ts).
  return `Says not colliding, but ${tail}: the ball overlaps the wall.`;
}

function orderHint(c: Case, got: BallMotion, calls: readonly HelperCall[] | null): string | null {
  if (calls === null) return null;
  const seq = calls.map((k) => (k.fn === 'moveBall' ? 'move' : 'check')).join(',');
  const moves = calls.filter((k) => k.fn === 'moveBall');
  const b = c.args[0] as StudentBall;
  const dt = c.args[2] as number;
  if (moves.length === 0 && seq.includes('check'))
    return 'fixedUpdate never calls moveBall: the ball is checked but never moves.';
  if (seq === '') {
    return sameVec(got.position, b.position)
      ? 'fixedUpdate calls neither moveBall nor handleBoundaryCollision: the ball stays where it was.'
      : 'fixedUpdate calls neither moveBall nor handleBoundaryCollision: move the ball with moveBall(ball, dt), then check it.';
  }
  if (moves.length >= 2)
    return `moveBall is called ${moves.length} times: the ball moves ${moves.length} · v · dt in one step. Move once, then check.`;
  if (moves.some((k) => k.dt !== null && !near(k.dt, dt)))
    return `moveBall was given dt = ${fmt(moves[0]!.dt!)}, not the step's dt (${fmt(dt)}).`;
  if (!seq.includes('check'))
    return 'fixedUpdate never calls handleBoundaryCollision: nothing turns the ball at the wall. Check after moving.';
  if (seq === 'check,move') {
    const bounds = c.args[1] as StudentBounds;
    const y = got.position.y;
    if (y + b.radius > bounds.max.y || y - b.radius < bounds.min.y) {
      return `The ball ends the step inside the wall (y = ${fmt(y)}), still heading ${fmtVec(got.velocity)}: it moved after the check, so nothing corrected it. Check after moving (Q3c).`;
    }
    return 'It checks, then moves: the move comes after the check, so a ball that reaches the wall this step is not turned until the next. Check after moving (Q3c).';
  }
  if (sameVec(got.position, b.position) && sameVec(got.velocity, b.velocity)) {
    return 'It returns the ball it was given: keep what moveBall and handleBoundaryCollision return (ball = moveBall(ball, dt)).';
  }
  return null;
}

/** A hint for Pong's boundary (and the ball after a FixedUpdate). */
export function motionHint(
  c: Case,
  got: BallMotion,
  expected: BallMotion,
  calls: readonly HelperCall[] | null,
): string {
  const b = c.args[0] as StudentBall;
  const vi = b.velocity;
  const pi = b.position;
  const bounds = c.args[1] as StudentBounds;
  if (c.exercise === 'updateOrder') {
    const h = orderHint(c, got, calls);
    if (h) return h;
    return `Expected the ball at ${fmtVec(expected.position)} heading ${fmtVec(expected.velocity)}, got ${fmtVec(got.position)} heading ${fmtVec(got.velocity)}: move, then check (Q3c).`;
  }
  const unchanged = sameVec(got.position, pi) && sameVec(got.velocity, vi);
  if (c.tags.includes('scoring') && !unchanged) {
    return 'The left and right edges are goals: leave the ball as it is, so the game scores the point.';
  }
  const top = pi.y > 0;
  const wallY = top ? bounds.max.y : bounds.min.y;
  const edge = top ? pi.y + b.radius : pi.y - b.radius;
  if (unchanged) {
    if (c.tags.includes('touching')) {
      return '`>` for `>=`? The ball exactly touches the wall (y + radius = the wall), so it bounces.';
    }
    const centreIn = top ? pi.y < wallY : pi.y > wallY;
    if (vi.y === 0) {
      return `The ball is sunk into the ${top ? 'top' : 'bottom'} wall with no speed: flipping a zero velocity leaves it there, so move it back inside (y = the wall ∓ radius).`;
    }
    if (centreIn) {
      return `Nothing changed, but the ball's edge is past the ${top ? 'top' : 'bottom'} wall (y ${top ? '+' : '−'} radius = ${fmt(edge)}) though its centre is not: test the edge, y ${top ? '+' : '−'} radius, not y.`;
    }
    return `Nothing changed: the ball is past the ${top ? 'top' : 'bottom'} wall, so flip velocity.y and move it back inside${top ? '' : ' (is the bottom wall checked?)'}.`;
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
  if (
    !vOk &&
    sameVec(got.velocity, { x: -expected.velocity.x, y: expected.velocity.y }) &&
    vi.x !== 0
  ) {
    return 'velocity.x flipped too: only velocity.y turns at the top and bottom; x keeps going.';
  }
  if (!vOk && pOk && sameVec(got.velocity, vi)) {
    return `The ball is put back but its velocity is unchanged (still heading ${fmtVec(vi)}): flip velocity.y.`;
  }
  if (!vOk && sameVec(got.velocity, swap(expected.velocity))) {
    return `x and y swapped in the velocity: got ${fmtVec(got.velocity)}, expected ${fmtVec(expected.velocity)}.`;
  }
  if (vOk && !pOk) {
    if (sameVec(got.position, pi)) {
      return 'The velocity is flipped but the ball is left inside the wall: put it back at the wall minus its radius (Q3b).';
    }
    const other = top ? bounds.min.y + b.radius : bounds.max.y - b.radius;
    if (near(got.position.y, other, other)) {
      return `The ${top ? 'top' : 'bottom'} wall put the ball at the other wall (y = ${fmt(got.position.y)}): use bounds.${top ? 'max' : 'min'}.y here.`;
    }
    if (near(got.position.y, 2 * wallY - expected.position.y, wallY)) {
      return `Sign: the centre is put past the wall (y = ${fmt(got.position.y)}); inside is the wall ∓ radius = ${fmt(expected.position.y)}.`;
    }
    if (near(got.position.y, wallY, wallY)) {
      return `The ball's edge, not its centre, should touch the wall: y = ${fmt(wallY)} ∓ radius.`;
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
  return `Expected position ${fmtVec(expected.position)} and velocity ${fmtVec(expected.velocity)}, got ${fmtVec(got.position)} and ${fmtVec(got.velocity)}.`;
}

export type { Vec2 };

/**
 * The usual wrong IsCollidingWith tests, each as what it answers for a ball and a wall, with the
 * sentence that names it. A student's answers are compared with every one over all the worksheet
 * cases: the mistakes that explain every answer are the ones the hints name (collidingModels).
 */
const MODELS: readonly {
  name: string;
  answers(b: StudentBall, w: StudentWall): boolean;
  says: string;
}[] = [
  {
    name: 'strict',
    answers: (b, w) => lineDistance(b, w) < b.radius,
    says: '`<` for `<=`: touching (distance = radius) counts as colliding.',
  },
  {
    name: 'squared',
    answers: (b, w) => lineDistance(b, w) ** 2 <= b.radius,
    says: 'Your answers are those of comparing d² with r: compare d with r (or d² with r²).',
  },
  {
    name: 'noAbs',
    answers: (b, w) => dot(sub(b.position, wallCenter(w)), referenceNormalVector(w)) <= b.radius,
    says: 'Your answers are those of a signed distance: n·(p − centre) is negative on the other side of the wall. Take its absolute value (Math.abs).',
  },
  {
    name: 'noRadius',
    answers: (b, w) => lineDistance(b, w) <= 1e-12,
    says: 'Your answers are those of a test with the radius left out: colliding when the distance is ≤ r, not only 0.',
  },
  {
    name: 'diameter',
    answers: (b, w) => lineDistance(b, w) <= 2 * b.radius,
    says: 'Your answers are those of comparing with the diameter 2r: the ball touches when the distance is ≤ r.',
  },
  {
    name: 'centre',
    answers: (b, w) => length(sub(b.position, wallCenter(w))) <= b.radius,
    says: 'Your answers are those of measuring to the wall’s centre point: measure to the wall, along normalVec, not to its centre.',
  },
  {
    name: 'ends',
    answers: (b, w) =>
      Math.min(length(sub(b.position, w.a)), length(sub(b.position, w.b))) <= b.radius,
    says: 'Your answers are those of measuring to the wall’s ends a and b only: the wall is everything between them.',
  },
  {
    name: 'along',
    answers: (b, w) =>
      Math.abs(dot(sub(b.position, wallCenter(w)), normalize(wallVector(w)))) <= b.radius,
    says: 'Your answers are those of measuring along the wall (wallVec): the distance to the wall is across it, along normalVec.',
  },
  {
    name: 'unnormalised',
    answers: (b, w) =>
      Math.abs(dot(sub(b.position, wallCenter(w)), perpendicular(wallVector(w)))) <= b.radius,
    says: 'Your answers are those of an un-normalised normal: the distance comes out |wallVec| times too big. Normalise it.',
  },
];

function lineDistance(b: StudentBall, w: StudentWall): number {
  return Math.abs(dot(sub(b.position, wallCenter(w)), referenceNormalVector(w)));
}

/** The sentences of the wrong tests that give every one of the student's answers, if any. */
export function collidingModels(
  answered: readonly { args: readonly unknown[]; got: boolean }[],
): string[] {
  return MODELS.filter((m) =>
    answered.every((a) => m.answers(a.args[0] as StudentBall, a.args[1] as StudentWall) === a.got),
  ).map((m) => m.says);
}
