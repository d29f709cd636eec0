/**
 * The Worksheet guide's steps as data, in the worksheet's order: Part 1, Q3
 * a–c on Pong, Q4 and Q5 on the pool page's worksheet scene, then "predict, then reveal". Each
 * step says what to do, how the scene is set up for it, why (for a student), and which "Your
 * code" exercise matches it. The ids are the `?guide=STEP` values (docs/guide.md).
 */
import type { BugName } from '../../sim/pong';
import type { WorksheetSpec } from '../../sim/worksheet';
import type { WorksheetLayers } from '../../render/pool/worksheetRender';
import type { Exercise } from '../../student/exercises';
import type { GuideStepId } from './ids';

export type GuidePage = 'pool' | 'pong';

/** How the worksheet scene is set up for a step. */
export type PoolSetup = Readonly<{
  page: 'pool';
  spec: WorksheetSpec;
  /** Overlays shown for the step (the rest off), over the saved choice while the guide is open. */
  layers: readonly (keyof WorksheetLayers)[];
  /** Run the shot until its bounce, then pause there (the construction needs a bounce). */
  toBounce: boolean;
  /** Hide n, P and vf and ask the student for them (predict, then reveal). */
  predict: boolean;
}>;

/** How Pong is set up for a step. */
export type PongSetup = Readonly<{
  page: 'pong';
  /** The physics the step is about; the engine version is `pong.html?physics=engine`. */
  physics: 'engine' | 'hand-written';
  /** Open the debugger (key D). */
  debug: boolean;
  /** A "Show me" demo to load and pause on, or null for computer vs computer. */
  demo: BugName | null;
}>;

export type GuideStep = Readonly<{
  /** The `?guide=` value (./ids.ts keeps the list, for pages that read it before this file loads). */
  id: GuideStepId;
  /** Where it is in the worksheet: "Part 2 · Q3c". */
  where: string;
  title: string;
  /** What to do in the scene, one sentence each. */
  todo: readonly string[];
  /** Why, written for a student. */
  why: string;
  exercise: Exercise | null;
  setup: PoolSetup | PongSetup;
}>;

const ALL_CONSTRUCTION: readonly (keyof WorksheetLayers)[] = [
  'wallVec',
  'wallCentre',
  'normal',
  'vi',
  'negVi',
  'projection',
  'twoP',
  'vf',
  'contacts',
];

/** The worksheet's scene, the ball at rest on the left: Q4's set-up. */
const AT_REST: WorksheetSpec = { ball: { x: -4, y: -1 }, paused: true };
/** A shot that meets the wall near its middle (Q5's bounce and the prediction). */
const SHOT: WorksheetSpec = { ball: { x: -2, y: 1.5 }, velocity: { x: 6, y: -1 }, paused: true };

const pool = (
  spec: WorksheetSpec,
  layers: readonly (keyof WorksheetLayers)[],
  more: Partial<Pick<PoolSetup, 'toBounce' | 'predict'>> = {},
): PoolSetup => ({ page: 'pool', spec, layers, toBounce: false, predict: false, ...more });

export const GUIDE_STEPS: readonly GuideStep[] = [
  {
    id: 'part1',
    where: 'Part 1',
    title: 'Pong on a physics engine',
    todo: [
      'Watch the computer play itself on the engine (Box2D, through planck.js): a ball with restitution 1 and no friction, paddles the engine moves, walls that never move.',
      'Watch the ball’s speed in the debugger (D) over a long rally, then switch to the hand-written physics and compare.',
    ],
    why: 'An engine does the collisions for you: you give it shapes and a bounciness and it moves everything. It is also tuned for stacks of boxes, not for Pong: it mixes the two restitutions, ignores slow bounces under a threshold and caps speed per step, so the ball can drift faster or slower, or settle into a flat loop. Part 2 writes the collisions yourself so nothing happens that you did not write.',
    exercise: null,
    setup: { page: 'pong', physics: 'engine', debug: true, demo: null },
  },
  {
    id: 'q1',
    where: 'Part 1 · Q1',
    title: 'Practice quiz: Unity physics and the maths of Pong',
    todo: [
      'Answer each question: your answer is checked at once, with why.',
      'Where a question has “Show me”, press it to see that idea on Pong.',
    ],
    why: 'Before writing collisions yourself, check what the engine does for you: which body moves and which does not, what makes a ball bounce for ever, where physics code goes, why a fast ball can pass through a paddle, and the three pieces of maths every bounce needs (a dot product, a normal and a reflection).',
    exercise: null,
    setup: { page: 'pong', physics: 'engine', debug: true, demo: null },
  },
  {
    id: 'q3a',
    where: 'Part 2 · Q3a',
    title: 'HandleBoundaryCollision(): the top and bottom walls',
    todo: [
      'Open the debugger (D) and watch the ball’s y against the wall lines as it reaches the top or bottom.',
      'In “Your code”, write handleBoundaryCollision: when the ball passes a wall, put it back inside and flip velocity.y.',
    ],
    why: 'The walls are axis-aligned, so the test is one comparison: is y + r above the top (or y − r below the bottom)? The response is just as short: only the part of the velocity across the wall (y) turns round; x is untouched.',
    exercise: 'boundary',
    setup: { page: 'pong', physics: 'hand-written', debug: true, demo: null },
  },
  {
    id: 'q3b',
    where: 'Part 2 · Q3b',
    title: 'Why the code puts the ball back',
    todo: [
      'This demo turns off position correction: the velocity flips but the ball stays where it landed. Step with “.” and watch it sink into the wall.',
      'Explain in your own words what each line of HandleBoundaryCollision does and what breaks without it.',
    ],
    why: 'A fixed step moves the ball a whole step at once, so when the check runs the ball is usually already inside the wall. Flipping the velocity alone leaves it there, drawn overlapping, and the next check can still see it touching. Moving it back onto the wall makes the picture and the next test right.',
    exercise: 'boundary',
    setup: { page: 'pong', physics: 'hand-written', debug: true, demo: 'noPositionCorrection' },
  },
  {
    id: 'q3c',
    where: 'Part 2 · Q3c',
    title: 'The update-order bug',
    todo: [
      'This demo runs the check before the move (the worksheet’s “move the code to the top”). Step with “.” and watch the ball end up inside the paddle or wall.',
      'Explain why, then fix the order in the “Update order” exercise.',
    ],
    why: 'FixedUpdate checks, then moves. With the check at the top, it looks at where the ball was; then the ball moves with nothing checking where it lands. On the step it reaches a wall it is drawn inside it, still heading in, and only the next step’s check turns it round. Move first, then check, and the check always sees the position that will be drawn.',
    exercise: 'updateOrder',
    setup: { page: 'pong', physics: 'hand-written', debug: true, demo: 'checkBeforeMove' },
  },
  {
    id: 'q4a',
    where: 'Part 3 · Q4a',
    title: 'wallVec = top − bottom',
    todo: [
      'The wall runs from a (bottom) to b (top). Drag either end, or type its numbers under “Type the numbers”.',
      'Check the dashed wallVec arrow and the centre dot: wallVec = b − a, centre = (a + b) / 2.',
    ],
    why: 'Two points are all a straight wall needs. Their difference is a vector along the wall; everything else (the normal, the collision test, the bounce) is built from it.',
    exercise: 'wallVector',
    setup: pool(AT_REST, ['wallVec', 'wallCentre']),
  },
  {
    id: 'q4b',
    where: 'Part 3 · Q4b',
    title: 'normalVec: perpendicular, then normalised',
    todo: [
      'The long dashed arrow is perp = Perpendicular(wallVec); the short one is n = perp.normalized.',
      'Drag the top end further away: perp grows, n stays length 1.',
    ],
    why: 'Perpendicular turns wallVec a quarter turn, (x, y) → (−y, x), so it is as long as the wall. Normalising divides by that length. It matters because the test n·(p − centre) is a distance only when |n| = 1; with a longer n every distance, and every projection onto n, is scaled by the wall’s length.',
    exercise: 'normalVector',
    setup: pool(AT_REST, ['wallVec', 'perp', 'normal', 'wallCentre']),
  },
  {
    id: 'q4c',
    where: 'Part 3 · Q4c',
    title: 'IsCollidingWith: distance against the radius',
    todo: [
      'Read both distances in the numbers: to the segment, and n·(p − centre) to the wall’s line.',
      'Drag the ball past the top end of the wall: the line distance stays small while the ball is clear of the wall.',
    ],
    why: 'The worksheet’s IsCollidingWith compares |n·(p − centre)| with the radius: the distance to the wall’s line, as in the lecture, and that is what Your code checks. Beside the wall it is the true distance. Past an end the line goes on but the wall does not, so the line test says “colliding” where the ball touches nothing. Measuring to the wall’s nearest point (an end, past one) fixes that: a “beyond the worksheet” challenge in Your code.',
    exercise: 'isColliding',
    setup: pool(AT_REST, ['wallVec', 'normal', 'distance']),
  },
  {
    id: 'q4d',
    where: 'Part 3 · Q4d',
    title: 'The drag test: “collision detected”',
    todo: [
      'The ball stops moving (the scene is paused, as when you comment out the position update in Ball2D.Update()).',
      'Drag the ball onto the wall and watch “collision detected” appear; drag it off and it goes.',
    ],
    why: 'Testing a collision by shooting is slow and you rarely stop at the exact moment of contact. With the ball still, you put it exactly where you want and read the test’s answer: a quick check that detection works before you write the response.',
    exercise: 'isColliding',
    setup: pool(AT_REST, ['distance', 'normal']),
  },
  {
    id: 'q5-1',
    where: 'Part 4 · Q5, step 1',
    title: 'perp, the perpendicular to the wall',
    todo: [
      'The ball has just bounced. The long dashed arrow is perp = Perpendicular(wallVec).',
      'Press Next to normalise it.',
    ],
    why: 'The bounce only changes the part of the velocity across the wall, so first we need the direction across the wall: a quarter turn of wallVec.',
    exercise: 'response',
    setup: pool(SHOT, ['wallVec', 'perp', 'vi', 'contacts'], { toBounce: true }),
  },
  {
    id: 'q5-2',
    where: 'Part 4 · Q5, step 2',
    title: 'n, perp normalised',
    todo: ['n has the direction of perp and length 1. Press Next to project −vi onto it.'],
    why: 'Projecting onto n gives the right length only when |n| = 1: proj(v, n) = (v·n / n·n) n, and with a unit n that is just (v·n) n.',
    exercise: 'response',
    setup: pool(SHOT, ['wallVec', 'perp', 'normal', 'vi', 'contacts'], { toBounce: true }),
  },
  {
    id: 'q5-3',
    where: 'Part 4 · Q5, step 3',
    title: 'P = proj(−vi, n)',
    todo: [
      '−vi points back the way the ball came; P is its part along n (the dotted drop shows the projection).',
      'Press Next to add 2P to vi.',
    ],
    why: 'P is how much of the ball’s motion goes into the wall, turned round to point out of it. It points away from the wall whichever way n points, because the projection of −vi does not care about n’s sign.',
    exercise: 'response',
    setup: pool(SHOT, ['normal', 'vi', 'negVi', 'projection', 'contacts'], { toBounce: true }),
  },
  {
    id: 'q5-4',
    where: 'Part 4 · Q5, step 4',
    title: 'vf = vi + 2P',
    todo: [
      'Adding P once stops the motion into the wall (the ball would slide along it); adding it twice sends it back out.',
      'Check |vi| → |vf| in the numbers: the speed is the same.',
    ],
    why: 'vi is two parts: along the wall and across it. P cancels the across part, so vi + P slides along the wall; vi + 2P is that part reversed. The along part is untouched and the across part only changes sign, so by Pythagoras the speed |vf| equals |vi|: no energy is added or lost.',
    exercise: 'response',
    setup: pool(SHOT, ALL_CONSTRUCTION, { toBounce: true }),
  },
  {
    id: 'predict',
    where: 'Part 4 · Q5, check yourself',
    title: 'Predict, then reveal',
    todo: [
      'The ball is about to hit the wall with the vi shown. Work out n, P and vf on paper, type them and press Check.',
      'Then press Reveal: the ball bounces and the construction is drawn.',
    ],
    why: 'Predicting before you look is the quickest way to find the step you are unsure of: each wrong number gets a hint naming the usual mistake.',
    exercise: 'response',
    setup: pool(SHOT, ['wallVec', 'vi'], { predict: true }),
  },
  {
    id: 'reflection',
    where: 'Reflection',
    title: 'Your reflection: three answers of 150 words',
    todo: [
      'Write at least 150 words for each prompt; the count under each box turns green at 150.',
      'Your answers are saved in this browser as you type, and printed in the Report (in “Your code”).',
    ],
    why: 'Writing down what was hard, and how you got past it, is how you find what you really understood. The scene stays here so you can check a claim before you write it: drag the ball, shoot it, and watch the construction.',
    exercise: null,
    setup: pool(AT_REST, ['wallVec', 'normal', 'vi', 'vf']),
  },
];

export const GUIDE_STEP_IDS: readonly string[] = GUIDE_STEPS.map((s) => s.id);

export function stepById(id: string): GuideStep | undefined {
  return GUIDE_STEPS.find((s) => s.id === id);
}

/** The link that opens a step on its own page (relative to the site's root). */
export function stepHref(step: GuideStep): string {
  const s = step.setup;
  if (s.page === 'pong')
    return `pong.html?${s.physics === 'engine' ? 'physics=engine&' : ''}guide=${step.id}`;
  return `pool.html?guide=${step.id}`;
}
