/**
 * The starter code for each exercise: the worksheet's C# skeletons translated to TypeScript, with
 * the same names and comments and the parts to complete left empty. Each starter runs as it is
 * (so the checks can say what is missing) and fails its cases until it is completed.
 *
 * Every exercise can use `Vector2` (Unity's names: Vector2.Perpendicular, .normalized,
 * Vector2.Dot, .magnitude, Vector2.Project, plus .plus/.minus/.times for C#'s + − *), or plain
 * {x, y} objects: both work.
 */
import type { Exercise } from './exercises';

const TYPES = `// Plain shapes: a vector is { x, y }; Vector2 (Unity's names) is there if you want it.
type Vec2 = { x: number; y: number };
`;

export const STARTERS: Readonly<Record<Exercise, string>> = {
  boundary: `${TYPES}type Ball = { position: Vec2; velocity: Vec2; radius: number };
type Bounds = { min: Vec2; max: Vec2 }; // top wall at max.y, bottom wall at min.y

// PongBall.cs — Part 2, Question 3
// Called every FixedUpdate, after the ball has moved.
// Return the ball's new position and velocity.
function handleBoundaryCollision(ball: Ball, bounds: Bounds): { position: Vec2; velocity: Vec2 } {
  const position = { x: ball.position.x, y: ball.position.y };
  const velocity = { x: ball.velocity.x, y: ball.velocity.y };

  // Check the top boundary
  // (if the ball's edge has reached the top wall: put it back inside and bounce it)


  // Check the bottom boundary


  // The left and right edges are the goals: leave the ball alone there,
  // the game scores the point.

  return { position, velocity };
}
`,
  updateOrder: `${TYPES}type Ball = { position: Vec2; velocity: Vec2; radius: number };
type Bounds = { min: Vec2; max: Vec2 };

// PongBall.cs — Part 2, Question 3c
// moveBall(ball, dt) and handleBoundaryCollision(ball, bounds) are given to you here.
function fixedUpdate(ball: Ball, bounds: Bounds, dt: number): Ball {
  // Move the ball by its velocity
  ball = moveBall(ball, dt);

  // Handle collisions with the boundary  <-- the highlighted code
  ball = handleBoundaryCollision(ball, bounds);

  // Q3c: move the highlighted code to the *top* of the function.
  // What happens? A bug! Run the checks, then play it, and explain why.
  return ball;
}
`,
  wallVector: `${TYPES}type Wall = { a: Vec2; b: Vec2 }; // a = bottom, b = top

// Wall2D.cs — Part 3, Question 4
// wallVec: the vector from the bottom of the wall to the top (parallel to the wall).
function wallVector(wall: Wall): Vec2 {
  const bottom = wall.a;
  const top = wall.b;

  // wallVec = ...

  return { x: 0, y: 0 };
}
`,
  normalVector: `${TYPES}type Wall = { a: Vec2; b: Vec2 }; // a = bottom, b = top

// Wall2D.cs — Part 3, Question 4
// normalVec: the normalised perpendicular vector to the wall.
// (Unity: Vector2.Perpendicular(wallVec).normalized)
function normalVector(wall: Wall): Vec2 {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);

  // normalVec = ...

  return { x: 0, y: 0 };
}
`,
  isColliding: `${TYPES}type Ball = { position: Vec2; velocity: Vec2; radius: number };
type Wall = { a: Vec2; b: Vec2 }; // a = bottom, b = top

// Ball2D.cs — Part 3, Question 4
// IsCollidingWith(Wall2D other): true if the ball touches or overlaps the wall.
function isCollidingWith(ball: Ball, wall: Wall): boolean {
  // Find the point on the wall closest to the ball's centre
  // (project the centre onto the wall, and keep it between bottom and top)


  // Find the distance from the ball's centre to that point


  // Colliding if that distance is no more than the radius
  return false;
}
`,
  response: `${TYPES}type Wall = { a: Vec2; b: Vec2 }; // a = bottom, b = top

// Table2D.cs Update() — Part 4, Question 5
// vi is the ball's velocity before the collision. Return vf, the velocity after.
function collisionResponse(vi: Vec2, wall: Wall): Vec2 {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);

  // 1. Find the perpendicular vector to the wall, perp

  // 2. Normalise the perpendicular vector, n

  // 3. Project (Proj) the negative of the ball's velocity (-vi) onto n

  // 4. Set the ball's post-collision velocity (vf) to 2 * P + vi
  let vf: Vec2 = { x: vi.x, y: vi.y };

  return vf;
}
`,
};
