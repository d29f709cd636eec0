/**
 * Question 1, the practice quiz (worksheet Part 1: "basic Unity Physics and math-related topics in
 * the context of making a simple Pong game"): Rigidbody2D body types, colliders, a bouncy Physics
 * Material 2D, gravity scale, Update and FixedUpdate, moving a kinematic paddle, velocity and
 * AddForce, continuous collision detection, the dot product, a normal and a reflection. Each
 * question has one right answer and a short why; some can be shown on Pong (`showMe`: the
 * physics, the debugger and the demo to load, as a guide step sets Pong up). Pure data.
 */
import type { BugName } from '../../sim/pong';

export type ShowMe = Readonly<{
  label: string;
  physics: 'engine' | 'hand-written';
  debug: boolean;
  demo: BugName | null;
}>;

export type QuizQuestion = Readonly<{
  id: string;
  topic: string;
  question: string;
  choices: readonly string[];
  /** Index of the right choice. */
  answer: number;
  /** Why the right answer is right, in a sentence or two. */
  why: string;
  showMe?: ShowMe;
}>;

const ENGINE_WATCH: ShowMe = {
  label: 'Show me on the engine Pong',
  physics: 'engine',
  debug: true,
  demo: null,
};

export const QUIZ: readonly QuizQuestion[] = [
  {
    id: 'ball-body',
    topic: 'Rigidbody2D body types',
    question:
      'The ball must be moved by the physics engine: pushed by collisions and keeping its velocity. Which body type does its Rigidbody2D need?',
    choices: ['Static', 'Kinematic', 'Dynamic'],
    answer: 2,
    why: 'Only a Dynamic body is moved by the engine: it has a velocity and mass, and collisions and forces change them. A Kinematic body moves only when your script moves it; a Static one never moves.',
    showMe: ENGINE_WATCH,
  },
  {
    id: 'paddle-body',
    topic: 'Rigidbody2D body types',
    question:
      'A paddle follows the player’s keys and must not be knocked back by the ball, but the ball must still bounce off it. Which body type?',
    choices: ['Dynamic, with a large mass', 'Kinematic', 'Static'],
    answer: 1,
    why: 'A Kinematic body is moved by your code, not by collisions, yet Dynamic bodies still collide with it and bounce. A heavy Dynamic paddle would still be pushed a little and could rotate; a Static one is not meant to move at all.',
  },
  {
    id: 'colliders',
    topic: 'Colliders',
    question: 'What must be on the ball and on each wall for the engine to detect their collision?',
    choices: [
      'A Rigidbody2D on each',
      'A Collider2D on each (a CircleCollider2D on the ball, BoxCollider2Ds on the walls)',
      'A Physics Material 2D on each',
    ],
    answer: 1,
    why: 'Collisions are between shapes, and the colliders are the shapes. A Rigidbody2D makes a body move but has no shape; a wall that never moves needs only its collider.',
  },
  {
    id: 'material',
    topic: 'A bouncy Physics Material 2D',
    question:
      'Which Physics Material 2D on the ball keeps it bouncing at the same speed for ever, like Pong?',
    choices: [
      'Bounciness 0, Friction 0.4 (the default)',
      'Bounciness 1, Friction 0',
      'Bounciness 2, Friction 1',
    ],
    answer: 1,
    why: 'Bounciness is the restitution: 1 sends back all of the speed across the surface, and friction 0 takes nothing from the speed along it. (Ricochet’s engine Pong uses exactly this; watch the speed in the debugger.)',
    showMe: ENGINE_WATCH,
  },
  {
    id: 'gravity',
    topic: 'Gravity scale',
    question: 'Pong is seen from above: the ball must not fall. What do you set?',
    choices: [
      'Gravity Scale 0 on the ball’s Rigidbody2D',
      'Mass 0 on the ball’s Rigidbody2D',
      'Make the ball Kinematic',
    ],
    answer: 0,
    why: 'Gravity Scale multiplies the project’s gravity for that body; 0 turns it off for the ball only. Mass cannot be 0, and a Kinematic ball would no longer bounce by itself.',
  },
  {
    id: 'fixed-update',
    topic: 'Update and FixedUpdate',
    question: 'Where do you change a Rigidbody2D’s velocity or add forces?',
    choices: [
      'In Update, once per frame',
      'In FixedUpdate, once per physics step',
      'In Start, once',
    ],
    answer: 1,
    why: 'FixedUpdate runs at the physics engine’s fixed time step (0.02 s by default), just before each step, so physics changes happen in step with the simulation. Update runs once per drawn frame at a varying rate: read input there.',
  },
  {
    id: 'move-paddle',
    topic: 'Moving a kinematic paddle',
    question:
      'How should a script move a Kinematic paddle so the ball still collides with it properly?',
    choices: [
      'transform.position += step, in Update',
      'rb.MovePosition(target), in FixedUpdate',
      'rb.AddForce(step), in FixedUpdate',
    ],
    answer: 1,
    why: 'MovePosition moves the body through the physics engine during the next step, so contacts with the ball are found on the way. Setting transform.position teleports it past the engine, and AddForce does nothing to a Kinematic body.',
  },
  {
    id: 'serve',
    topic: 'Velocity and AddForce',
    question: 'To serve the ball at exactly 6 units per second, what is simplest?',
    choices: [
      'rb.velocity = direction.normalized * 6',
      'rb.AddForce(direction * 6) in every FixedUpdate',
      'rb.AddForce(direction * 6) once in Start',
    ],
    answer: 0,
    why: 'Setting the velocity gives that speed at once, whatever the mass. AddForce accelerates: the speed it gives depends on the mass and on how long the force acts, and every frame of force keeps speeding the ball up.',
  },
  {
    id: 'ccd',
    topic: 'Continuous collision detection',
    question:
      'A very fast ball sometimes passes straight through a thin paddle. Which Rigidbody2D setting fixes it?',
    choices: [
      'Interpolate: Interpolate',
      'Collision Detection: Continuous',
      'Sleeping Mode: Never Sleep',
    ],
    answer: 1,
    why: 'With Discrete detection the engine checks only where the ball is after each step; a ball that moves further than the paddle is thick in one step is never seen overlapping it (tunnelling). Continuous sweeps the ball’s path between steps. Interpolate only smooths the drawing.',
    showMe: {
      label: 'Show me the tunnelling (hand-written, discrete step)',
      physics: 'hand-written',
      debug: true,
      demo: 'discreteStep',
    },
  },
  {
    id: 'dot',
    topic: 'The dot product',
    question: 'a = (3, 4) and b = (−4, 3). What is a · b, and what does it say?',
    choices: ['25: they point the same way', '0: they are perpendicular', '−7: they point apart'],
    answer: 1,
    why: 'a · b = 3 × (−4) + 4 × 3 = 0. A dot product of 0 means the vectors are at 90°: b is a turned a quarter turn, which is exactly Vector2.Perpendicular(a).',
  },
  {
    id: 'normal',
    topic: 'A normal',
    question:
      'Pong’s top wall runs along y = 4.5. Which is its unit normal pointing into the field?',
    choices: ['(0, 1)', '(1, 0)', '(0, −1)'],
    answer: 2,
    why: 'A normal is perpendicular to the wall and has length 1. The top wall is horizontal, so its normal is vertical; the field is below it, so it points down: (0, −1).',
  },
  {
    id: 'reflection',
    topic: 'A reflection',
    question:
      'The ball moves with velocity (4, 3) and bounces off the top wall. Its velocity after?',
    choices: ['(−4, −3)', '(4, −3)', '(−4, 3)'],
    answer: 1,
    why: 'Only the part of the velocity across the wall turns round: vf = vi − 2 (vi · n) n with n = (0, −1) gives (4, −3). The part along the wall (x) is unchanged, so the speed stays 5.',
    showMe: {
      label: 'Show me the bounce in the debugger',
      physics: 'hand-written',
      debug: true,
      demo: null,
    },
  },
  {
    id: 'speed',
    topic: 'A reflection',
    question:
      'After a bounce with vf = vi + 2P (P the projection of −vi onto the normal), the speed…',
    choices: ['doubles', 'stays the same', 'depends on the angle'],
    answer: 1,
    why: 'vi + 2P keeps the part along the wall and reverses the part across it, and reversing a component does not change the length: |vf| = |vi| at every angle.',
  },
];

/** The verdict on one answer: right, and the why either way. */
export function checkAnswer(q: QuizQuestion, choice: number): { ok: boolean; text: string } {
  const ok = choice === q.answer;
  return {
    ok,
    text: ok
      ? `✓ Right. ${q.why}`
      : `✗ Not quite: the answer is “${q.choices[q.answer]}”. ${q.why}`,
  };
}
