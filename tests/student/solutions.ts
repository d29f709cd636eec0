/**
 * Answers written the way a student would (TypeScript, some with the Vector2 helper, some with
 * plain {x, y}), and a few mutants (the full catalogue of wrong answers is catalogue.ts). `load`
 * gives a source's function as a plain node function (sucrase, then the exercise's factory with
 * the sandbox's Vector2 and the worksheet's moveBall and handleBoundaryCollision in scope), for
 * the tests of the scene players, which call functions directly; the checks themselves are tested
 * through the sandbox (tests/app/student/realmNode.ts).
 */
import { EXERCISE_INFO, type Exercise } from '../../src/student/exercises';
import { compileJavaScript } from '../../src/student/program';
import { moveBall, referenceBoundary } from '../../src/student/reference';
import VECTOR2 from '../../src/app/student/realm/vector2.js?raw';

const Vector2 = new Function(`return (${VECTOR2.trim().replace(/;\s*$/, '')});`)() as unknown;

export const SOLUTIONS: Readonly<Record<Exercise, string>> = {
  boundary: `type Vec2 = { x: number; y: number };
function handleBoundaryCollision(ball: { position: Vec2; velocity: Vec2; radius: number }, bounds: { min: Vec2; max: Vec2 }) {
  const position = { x: ball.position.x, y: ball.position.y };
  const velocity = { x: ball.velocity.x, y: ball.velocity.y };
  // Top: the ball's edge reached the wall, put it back and bounce
  if (position.y + ball.radius >= bounds.max.y) {
    position.y = bounds.max.y - ball.radius;
    velocity.y = -velocity.y;
  }
  // Bottom
  else if (position.y - ball.radius <= bounds.min.y) {
    position.y = bounds.min.y + ball.radius;
    velocity.y = -velocity.y;
  }
  return { position, velocity };
}`,
  updateOrder: `function fixedUpdate(ball, bounds, dt) {
  ball = moveBall(ball, dt);
  ball = handleBoundaryCollision(ball, bounds);
  return ball;
}`,
  wallVector: `function wallVector(wall: { a: { x: number; y: number }; b: { x: number; y: number } }) {
  const bottom = Vector2.from(wall.a);
  const top = Vector2.from(wall.b);
  return top.minus(bottom);
}`,
  normalVector: `function normalVector(wall) {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const normalVec = Vector2.Perpendicular(wallVec).normalized;
  return normalVec;
}`,
  isColliding: `function isCollidingWith(ball, wall) {
  const ab = { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
  let t = ((ball.position.x - wall.a.x) * ab.x + (ball.position.y - wall.a.y) * ab.y) / (ab.x * ab.x + ab.y * ab.y);
  t = Math.max(0, Math.min(1, t));
  const closest = { x: wall.a.x + t * ab.x, y: wall.a.y + t * ab.y };
  const distance = Math.hypot(ball.position.x - closest.x, ball.position.y - closest.y);
  return distance <= ball.radius;
}`,
  response: `function collisionResponse(vi: Vec2, wall: { a: Vec2; b: Vec2 }): Vec2 {
  const wallVec = new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y);
  const perp = Vector2.Perpendicular(wallVec);
  const n = perp.normalized;
  const P = Vector2.Project(Vector2.from(vi).negated(), n);
  const vf = P.times(2).plus(vi);
  return vf;
}`,
};

export type Mutant = Readonly<{
  exercise: Exercise;
  name: string;
  /** The hint must match this (it names what differs). */
  hint: RegExp;
  source: string;
}>;

function mutate(exercise: Exercise, name: string, from: string, to: string, hint: RegExp): Mutant {
  const s = SOLUTIONS[exercise];
  if (!s.includes(from)) throw new Error(`mutant ${name}: '${from}' is not in the solution`);
  return { exercise, name, hint, source: s.replace(from, to) };
}

export const MUTANTS: readonly Mutant[] = [
  mutate(
    'boundary',
    'velocity not flipped (vf = vi)',
    'velocity.y = -velocity.y;\n  }\n  // Bottom',
    '\n  }\n  // Bottom',
    /velocity|nothing changed/i,
  ),
  mutate(
    'boundary',
    '`>` for `>=`',
    'position.y + ball.radius >= bounds.max.y',
    'position.y + ball.radius > bounds.max.y',
    /`>` for `>=`/,
  ),
  mutate(
    'boundary',
    'x and y swapped (wrong axis)',
    'velocity.y = -velocity.y;\n  }\n  // Bottom',
    'velocity.x = -velocity.x;\n  }\n  // Bottom',
    /wrong axis/i,
  ),
  mutate(
    'boundary',
    'no position correction',
    'position.y = bounds.max.y - ball.radius;',
    '',
    /left inside the wall/,
  ),
  mutate(
    'boundary',
    'sign flipped in the correction',
    'position.y = bounds.max.y - ball.radius;',
    'position.y = bounds.max.y + ball.radius;',
    /sign|edge, not its centre/i,
  ),
  mutate(
    'updateOrder',
    'check, then move (Q3c)',
    `ball = moveBall(ball, dt);
  ball = handleBoundaryCollision(ball, bounds);`,
    `ball = handleBoundaryCollision(ball, bounds);
  ball = moveBall(ball, dt);`,
    /inside the wall|check after moving/i,
  ),
  mutate('wallVector', 'sign flipped (a − b)', 'top.minus(bottom)', 'bottom.minus(top)', /sign/i),
  mutate(
    'wallVector',
    'x and y swapped',
    'return top.minus(bottom);',
    'const d = top.minus(bottom);\n  return { x: d.y, y: d.x };',
    /x and y swapped/,
  ),
  mutate(
    'normalVector',
    'not normalised',
    'Vector2.Perpendicular(wallVec).normalized',
    'Vector2.Perpendicular(wallVec)',
    /not normalised/i,
  ),
  mutate(
    'normalVector',
    'sign flipped (clockwise)',
    'Vector2.Perpendicular(wallVec).normalized',
    'Vector2.Perpendicular(wallVec).normalized.negated()',
    /other normal.*\(−y, x\)/,
  ),
  mutate(
    'normalVector',
    'wrong axis (the wall vector itself)',
    'Vector2.Perpendicular(wallVec).normalized',
    'wallVec.normalized',
    /wrong axis/i,
  ),
  mutate(
    'normalVector',
    'x and y swapped',
    'return normalVec;',
    'return { x: normalVec.y, y: normalVec.x };',
    /x and y swapped|sign|wrong axis/i,
  ),
  mutate(
    'isColliding',
    '`<` for `<=`',
    'distance <= ball.radius',
    'distance < ball.radius',
    /`<` for `<=`/,
  ),
  mutate(
    'isColliding',
    'x and y swapped',
    'ball.position.x - closest.x, ball.position.y - closest.y',
    'ball.position.y - closest.x, ball.position.x - closest.y',
    /colliding|clear/i,
  ),
  mutate('response', 'vf = vi', 'const vf = P.times(2).plus(vi);', 'const vf = vi;', /vf = vi/),
  mutate(
    'response',
    'sign flipped (vi − 2P)',
    'P.times(2).plus(vi)',
    'Vector2.from(vi).minus(P.times(2))',
    /sign/i,
  ),
  mutate('response', 'P added once', 'P.times(2).plus(vi)', 'P.plus(vi)', /once/),
  mutate(
    'response',
    'x and y swapped',
    'return vf;',
    'return { x: vf.y, y: vf.x };',
    /x and y swapped|speed|vf · n|expected/i,
  ),
  mutate(
    'response',
    'normal not normalised (hand-written projection)',
    'const P = Vector2.Project(Vector2.from(vi).negated(), n);',
    'const P = perp.times(-Vector2.Dot(vi, perp));',
    /not normalised/i,
  ),
];

/** Compiles and loads one exercise's function as a plain function (node, tests only). */
export function load(exercise: Exercise, source: string): unknown {
  const compiled = compileJavaScript(exercise, source);
  if (!compiled.ok) throw new Error(compiled.message);
  const fn = EXERCISE_INFO[exercise].fn;
  const factory = new Function(
    'Vector2',
    'moveBall',
    'handleBoundaryCollision',
    `"use strict";\n${compiled.program.code}\n;return typeof ${fn} === "function" ? ${fn} : undefined;`,
  ) as (...a: unknown[]) => unknown;
  const check = (
    b: { position: { x: number; y: number }; velocity: { x: number; y: number }; radius: number },
    bounds: Parameters<typeof referenceBoundary>[1],
  ) => ({
    ...referenceBoundary(b, bounds),
    radius: b.radius,
  });
  return factory(Vector2, moveBall, check);
}
