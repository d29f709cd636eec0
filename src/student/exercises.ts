/**
 * The worksheet's "write it yourself" exercises: which function each one asks for, where it sits
 * in the worksheet, and the plain shapes it takes and returns. Pure data.
 */
import type { Vec2 } from '../physics';

/** The exercises, in the worksheet's order. */
export const EXERCISES = [
  'boundary',
  'updateOrder',
  'wallVector',
  'normalVector',
  'isColliding',
  'response',
] as const;

export type Exercise = (typeof EXERCISES)[number];

/** A ball as the student's functions see it. */
export type StudentBall = { position: Vec2; velocity: Vec2; radius: number };
/** A wall from a (the worksheet's `bottom`) to b (`top`). */
export type StudentWall = { a: Vec2; b: Vec2 };
/** Pong's field: the walls are at min.y and max.y, the scoring edges at min.x and max.x. */
export type StudentBounds = { min: Vec2; max: Vec2 };

/** What each exercise's function returns, for shape checks and messages. */
export type ReturnKind = 'vector' | 'boolean' | 'ballMotion' | 'order';

export type ExerciseInfo = Readonly<{
  id: Exercise;
  /** The function the student's source must define. */
  fn: string;
  /** Its parameters, as shown in messages: `collisionResponse(vi, wall)`. */
  params: readonly string[];
  /** The tab's label. */
  title: string;
  /** Where it is in the worksheet. */
  question: string;
  returns: ReturnKind;
  /** Which scene can play it. */
  scene: 'pong' | 'worksheet';
}>;

export const EXERCISE_INFO: Readonly<Record<Exercise, ExerciseInfo>> = {
  boundary: {
    id: 'boundary',
    fn: 'handleBoundaryCollision',
    params: ['ball', 'bounds'],
    title: 'Boundary',
    question: 'Part 2, Q3a: HandleBoundaryCollision() in PongBall.cs',
    returns: 'ballMotion',
    scene: 'pong',
  },
  updateOrder: {
    id: 'updateOrder',
    fn: 'fixedUpdate',
    params: ['ball', 'bounds', 'dt'],
    title: 'Update order',
    question: 'Part 2, Q3c: the order of move and check in FixedUpdate()',
    returns: 'order',
    scene: 'pong',
  },
  wallVector: {
    id: 'wallVector',
    fn: 'wallVector',
    params: ['wall'],
    title: 'wallVec',
    question: 'Part 3, Q4b: wallVec in Wall2D.cs',
    returns: 'vector',
    scene: 'worksheet',
  },
  normalVector: {
    id: 'normalVector',
    fn: 'normalVector',
    params: ['wall'],
    title: 'normalVec',
    question: 'Part 3, Q4b: normalVec in Wall2D.cs',
    returns: 'vector',
    scene: 'worksheet',
  },
  isColliding: {
    id: 'isColliding',
    fn: 'isCollidingWith',
    params: ['ball', 'wall'],
    title: 'IsCollidingWith',
    question: 'Part 3, Q4c: Ball2D.IsCollidingWith(Wall2D)',
    returns: 'boolean',
    scene: 'worksheet',
  },
  response: {
    id: 'response',
    fn: 'collisionResponse',
    params: ['vi', 'wall'],
    title: 'Response',
    question: 'Part 4, Q5: the collision response in Table2D.Update()',
    returns: 'vector',
    scene: 'worksheet',
  },
};

/** True when `x` names an exercise. */
export function isExercise(x: unknown): x is Exercise {
  return typeof x === 'string' && (EXERCISES as readonly string[]).includes(x);
}

/** The exercises a scene can play. */
export function exercisesFor(scene: 'pong' | 'worksheet'): readonly Exercise[] {
  return EXERCISES.filter((e) => EXERCISE_INFO[e].scene === scene);
}

/** `collisionResponse(vi, wall)`, for messages. */
export function signature(e: Exercise): string {
  const i = EXERCISE_INFO[e];
  return `${i.fn}(${i.params.join(', ')})`;
}
