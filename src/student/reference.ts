/**
 * The right answers, from src/physics (the project's one implementation of the worksheet's
 * maths). The checks compare the student's values with these; nothing here is copied maths.
 */
import {
  type Vec2,
  circleHitsSegment,
  dot,
  normalize,
  perpendicular,
  reflect,
  sub,
  wallCenter,
  wallVector as physicsWallVector,
} from '../physics';
import type { StudentBall, StudentBounds, StudentWall } from './exercises';

/** What handleBoundaryCollision returns: the ball's new position and velocity. */
export type BallMotion = { position: Vec2; velocity: Vec2 };

/** The update orders of Q3c; the sim hook takes the same names. */
export type UpdateOrder = 'move-then-check' | 'check-then-move';

/** wallVec = top − bottom = b − a (physics `wallVector`). */
export function referenceWallVector(wall: StudentWall): Vec2 {
  return physicsWallVector(wall);
}

/**
 * normalVec = Vector2.Perpendicular(wallVec).normalized = normalize((−y, x)). A wall of zero
 * length (top dragged onto bottom) has wallVec = 0, and Unity's .normalized of the zero vector
 * is the zero vector (physics `normalize` keeps it so): dividing by |wallVec| by hand gives NaN.
 */
export function referenceNormalVector(wall: StudentWall): Vec2 {
  return normalize(perpendicular(physicsWallVector(wall)));
}

/**
 * The worksheet's IsCollidingWith (Part 3, Q4: the wall "is basically a line, as in your lecture
 * slides"): the lecture's point–line distance |n·(p − centre)| against the radius, touching
 * counting. `beyond`: the wall as the segment it is (physics `circleHitsSegment`, the distance to
 * its nearest point, an end past one), for the "beyond the worksheet" cases only.
 */
export function referenceIsColliding(
  ball: StudentBall,
  wall: StudentWall,
  beyond = false,
): boolean {
  if (beyond) return circleHitsSegment({ center: ball.position, radius: ball.radius }, wall);
  const n = referenceNormalVector(wall);
  return Math.abs(dot(sub(ball.position, wallCenter(wall)), n)) <= ball.radius;
}

/**
 * vf = vi + 2·P with P = Proj(−vi, n) (physics `reflect`, the worksheet's formula). A zero-length
 * wall's n is 0, so P = 0 and vf = vi (Unity's Project onto the zero vector is zero).
 */
export function referenceResponse(vi: Vec2, wall: StudentWall): Vec2 {
  return reflect(vi, referenceNormalVector(wall));
}

/**
 * Pong's HandleBoundaryCollision, the worksheet's axis-aligned way: a ball whose edge touches or
 * is past the top wall (y + r ≥ max.y) is put back just touching it (y = max.y − r) and sent
 * down (vy = −|vy|); the bottom likewise. This is reflect(v, n) with n = (0, ∓1) for a ball
 * that approaches. The left and right edges are goals: the ball is left as it is, so the scene
 * scores the point.
 */
export function referenceBoundary(ball: StudentBall, bounds: StudentBounds): BallMotion {
  const r = ball.radius;
  const x = ball.position.x;
  const vx = ball.velocity.x;
  let y = ball.position.y;
  let vy = ball.velocity.y;
  if (y + r >= bounds.max.y) {
    y = bounds.max.y - r;
    vy = -Math.abs(vy);
  } else if (y - r <= bounds.min.y) {
    y = bounds.min.y + r;
    vy = Math.abs(vy);
  }
  return { position: { x, y }, velocity: { x: vx, y: vy } };
}

/** The worksheet's "move": position += velocity·dt. */
export function moveBall(ball: StudentBall, dt: number): StudentBall {
  return {
    position: {
      x: ball.position.x + ball.velocity.x * dt,
      y: ball.position.y + ball.velocity.y * dt,
    },
    velocity: { x: ball.velocity.x, y: ball.velocity.y },
    radius: ball.radius,
  };
}

/** One fixed update in the given order, with the reference boundary. */
export function referenceFixedUpdate(
  ball: StudentBall,
  bounds: StudentBounds,
  dt: number,
  order: UpdateOrder = 'move-then-check',
): BallMotion {
  if (order === 'move-then-check') return referenceBoundary(moveBall(ball, dt), bounds);
  const checked = referenceBoundary(ball, bounds);
  const moved = moveBall({ ...checked, radius: ball.radius }, dt);
  return { position: moved.position, velocity: moved.velocity };
}
