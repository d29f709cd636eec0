/**
 * The cases each exercise is checked on: fixed cases from the worksheet's own set-up (the
 * SimpleCollision wall from bottom (3, −3) to top (5, 3), Pong's 16 × 9 field), edge cases (a
 * wall end, a ball exactly touching, a vertical wall, a zero-speed ball, the scoring edges), and
 * property checks on random walls from the scenes' seeded generator, so every run sees the same
 * "random" cases. Fixed numbers are chosen to be exact in binary (touching means d = r exactly).
 */
import type { Vec2 } from '../physics';
import { mulberry32 } from '../sim/random';
import type { Exercise, StudentBall, StudentBounds, StudentWall } from './exercises';

/** What a case is about, for the hint engine and the pictures. */
export type CaseTag =
  | 'touching'
  | 'wallEnd'
  | 'beyondEnd'
  | 'vertical'
  | 'zeroSpeed'
  | 'scoring'
  | 'grazing'
  | 'zeroLength'
  | 'random';

/** A property a case checks instead of the exact answer. */
export type Property = 'speedKept' | 'normalReversed' | 'unitLength' | 'perpendicular';

export type Case = Readonly<{
  exercise: Exercise;
  name: string;
  /** The arguments, plain JSON values (each call gets a fresh copy). */
  args: readonly unknown[];
  tags: readonly CaseTag[];
  property?: Property;
  /**
   * Beyond the worksheet: a case the worksheet's own answer is not asked to get right (the wall
   * as a segment, past its ends). Shown with its picture and counted apart.
   */
  challenge?: boolean;
}>;

/** The worksheet's SimpleCollision wall: bottom (3, −3), top (5, 3). */
export const WORKSHEET_WALL: StudentWall = { a: { x: 3, y: -3 }, b: { x: 5, y: 3 } };
const VERTICAL: StudentWall = { a: { x: 2, y: -2 }, b: { x: 2, y: 2 } };
const HORIZONTAL: StudentWall = { a: { x: -3, y: 1 }, b: { x: 4, y: 1 } };
const REVERSED: StudentWall = { a: { x: 5, y: 3 }, b: { x: 3, y: -3 } };
/** A wall whose top was dragged onto its bottom: wallVec = 0, so normalVec is 0 (Unity's .normalized). */
const POINT: StudentWall = { a: { x: 1, y: 1 }, b: { x: 1, y: 1 } };
/** Pong's field (16 × 9, centred on the origin), as the boundary function sees it. */
export const PONG_BOUNDS: StudentBounds = { min: { x: -8, y: -4.5 }, max: { x: 8, y: 4.5 } };

const ball = (x: number, y: number, vx: number, vy: number, radius = 0.25): StudentBall => ({
  position: { x, y },
  velocity: { x: vx, y: vy },
  radius,
});
const v = (x: number, y: number): Vec2 => ({ x, y });

function fixed(
  exercise: Exercise,
  name: string,
  args: readonly unknown[],
  tags: readonly CaseTag[] = [],
): Case {
  return { exercise, name, args, tags, ...(tags.includes('beyondEnd') ? { challenge: true } : {}) };
}

/** A seeded stream of numbers in [min, max). */
function uniform(seed: number): (min: number, max: number) => number {
  const next = mulberry32(seed);
  return (min, max) => min + (max - min) * next();
}

/** `count` random walls at least 1 unit long, inside ±6. */
export function randomWalls(seed: number, count: number): StudentWall[] {
  const u = uniform(seed);
  const out: StudentWall[] = [];
  while (out.length < count) {
    const a = v(u(-6, 6), u(-6, 6));
    const b = v(u(-6, 6), u(-6, 6));
    if (Math.hypot(b.x - a.x, b.y - a.y) >= 1) out.push({ a, b });
  }
  return out;
}

const SEED = 20261216;

function boundaryCases(): Case[] {
  const e: Exercise = 'boundary';
  const B = PONG_BOUNDS;
  const cases = [
    fixed(e, 'in the middle of the field: nothing to do', [ball(0, 0, 5, 3), B]),
    fixed(e, 'past the top wall, heading up', [ball(1, 4.375, 4, 6), B]),
    fixed(e, 'past the bottom wall, heading down', [ball(-2, -4.375, 3, -5), B]),
    fixed(e, 'exactly touching the top wall, heading up', [ball(0, 4.25, 2, 3), B], ['touching']),
    fixed(
      e,
      'a zero-speed ball sunk into the bottom wall',
      [ball(3, -4.375, 0, 0), B],
      ['zeroSpeed'],
    ),
    fixed(
      e,
      'past the left scoring edge: a point, not a bounce',
      [ball(-8.5, 1, -6, 2), B],
      ['scoring'],
    ),
    fixed(e, 'past the right scoring edge', [ball(8.5, -1, 6, -2), B], ['scoring']),
    fixed(e, 'in a corner: past the top wall and the right edge', [ball(8.125, 4.375, 5, 5), B]),
    fixed(e, 'deep past the top wall after a fast step', [ball(0, 5.5, 3, 40), B]),
  ];
  const u = uniform(SEED + 1);
  for (let i = 1; i <= 6; i++) {
    const top = i % 2 === 0;
    const y = top ? u(4.2, 4.6) : u(-4.6, -4.2);
    const vy = top ? u(1, 20) : -u(1, 20);
    cases.push(
      fixed(
        e,
        `random ball ${i} near the ${top ? 'top' : 'bottom'} wall`,
        [ball(u(-7, 7), y, u(-20, 20), vy, 0.18), B],
        ['random'],
      ),
    );
  }
  return cases;
}

function updateOrderCases(): Case[] {
  const e: Exercise = 'updateOrder';
  const B = PONG_BOUNDS;
  const dt = 1 / 60;
  return [
    fixed(e, 'a ball one step from the top wall', [ball(0, 4.125, 3, 12), B, dt]),
    fixed(e, 'a ball one step from the bottom wall', [ball(-3, -4.125, -4, -12), B, dt]),
    fixed(e, 'a fast ball one step from the top wall', [ball(2, 3.75, 5, 60), B, dt]),
    fixed(e, 'a ball in the middle of the field', [ball(0, 0, 7, 2), B, dt]),
  ];
}

function wallVectorCases(): Case[] {
  const e: Exercise = 'wallVector';
  const cases = [
    fixed(e, "the worksheet's wall", [WORKSHEET_WALL]),
    fixed(e, 'a vertical wall', [VERTICAL], ['vertical']),
    fixed(e, 'a horizontal wall', [HORIZONTAL]),
    fixed(e, 'a wall whose bottom is above its top', [{ a: v(1, 4), b: v(-2, -1) }]),
    fixed(e, 'a wall starting at the origin', [{ a: v(0, 0), b: v(3, -4) }]),
  ];
  randomWalls(SEED + 2, 4).forEach((w, i) =>
    cases.push(fixed(e, `random wall ${i + 1}`, [w], ['random'])),
  );
  return cases;
}

function normalVectorCases(): Case[] {
  const e: Exercise = 'normalVector';
  const cases = [
    fixed(e, "the worksheet's wall", [WORKSHEET_WALL]),
    fixed(e, 'a vertical wall', [VERTICAL], ['vertical']),
    fixed(e, 'a horizontal wall', [HORIZONTAL]),
    fixed(e, 'a long wall (wallVec = (12, 5))', [{ a: v(-6, 0), b: v(6, 5) }]),
    fixed(e, 'a short wall (|wallVec| = 0.5)', [{ a: v(0, 0), b: v(0.3, 0.4) }]),
    fixed(e, 'a wall of zero length (top dragged onto bottom)', [POINT], ['zeroLength']),
  ];
  randomWalls(SEED + 3, 3).forEach((w, i) => {
    cases.push({
      exercise: e,
      name: `random wall ${i + 1}: |n| = 1`,
      args: [w],
      tags: ['random'],
      property: 'unitLength',
    });
    cases.push({
      exercise: e,
      name: `random wall ${i + 1}: n · wallVec = 0`,
      args: [w],
      tags: ['random'],
      property: 'perpendicular',
    });
  });
  return cases;
}

function isCollidingCases(): Case[] {
  const e: Exercise = 'isColliding';
  const W = WORKSHEET_WALL;
  const cases: Case[] = [
    fixed(e, "the worksheet's set-up: the ball far from the wall", [ball(-4, -1, 0, 0, 0.5), W]),
    fixed(e, 'dragged onto the middle of the wall', [ball(4, 0, 0, 0, 0.5), W]),
    fixed(
      e,
      'exactly touching a vertical wall (distance = radius)',
      [ball(2.5, 0, 0, 0, 0.5), VERTICAL],
      ['touching', 'vertical'],
    ),
    fixed(e, 'just clear of a vertical wall', [ball(2.75, 1, 0, 0, 0.5), VERTICAL], ['vertical']),
    fixed(
      e,
      'past the top end, in line with the wall',
      [ball(2, 2.375, 0, 0, 0.5), VERTICAL],
      ['wallEnd'],
    ),
    fixed(
      e,
      'exactly touching the top end',
      [ball(2, 2.5, 0, 0, 0.5), VERTICAL],
      ['wallEnd', 'touching'],
    ),
    fixed(
      e,
      'past the top end, beside the line but far from the wall',
      [ball(2.25, 3, 0, 0, 0.5), VERTICAL],
      ['beyondEnd'],
    ),
    // The worksheet's wall, the ball on its line 1.58 past the top end b (5, 3): n·(p − centre)
    // = 0 exactly ((0.5, 1.5)·(−6, 2) = 0), so a test on the infinite line says colliding.
    fixed(
      e,
      "past the worksheet wall's top end, on its line but clear of it",
      [ball(5.5, 4.5, 0, 0, 0.5), W],
      ['beyondEnd'],
    ),
    fixed(
      e,
      'a zero-speed ball resting on a horizontal wall',
      [ball(0, 1.5, 0, 0, 0.5), HORIZONTAL],
      ['touching', 'zeroSpeed'],
    ),
    // Cases that tell typical wrong tests apart (hints.ts names each): the radius left out,
    // the distance measured to the wall's centre or ends, along the wall, without the absolute
    // value, squared against r, with an un-normalised normal.
    fixed(e, 'overlapping the middle of a vertical wall (0.25 from it)', [
      ball(2.25, 0, 0, 0, 0.5),
      VERTICAL,
    ]),
    fixed(e, 'overlapping a vertical wall near its top end, far from its centre', [
      ball(2.25, 1.5, 0, 0, 0.5),
      VERTICAL,
    ]),
    fixed(e, 'level with the middle of a vertical wall, 1.5 to its left', [
      ball(0.5, 0, 0, 0, 0.5),
      VERTICAL,
    ]),
    fixed(e, '1.5 to the right of a vertical wall', [ball(3.5, 1.25, 0, 0, 0.5), VERTICAL]),
    fixed(e, 'a big ball (r = 2) overlapping a vertical wall by 0.4', [
      ball(3.6, 0, 0, 0, 2),
      VERTICAL,
    ]),
    fixed(e, 'clear of a short wall (|wallVec| = 0.5), 0.75 above it', [
      ball(0.25, 0.75, 0, 0, 0.5),
      { a: v(0, 0), b: v(0.5, 0) },
    ]),
    {
      exercise: e,
      name: 'a wall of zero length, the ball far from it',
      args: [ball(3, 3, 0, 0, 0.5), POINT],
      tags: ['zeroLength'],
      challenge: true,
    },
    {
      exercise: e,
      name: 'a wall of zero length, the ball on it',
      args: [ball(1.25, 1, 0, 0, 0.5), POINT],
      tags: ['zeroLength'],
      challenge: true,
    },
  ];
  const u = uniform(SEED + 4);
  const walls = randomWalls(SEED + 5, 8);
  walls.forEach((w, i) => {
    // A centre near the wall (within 2 units of its midpoint), never within 1e-6 of touching.
    let c: Vec2;
    const r = u(0.2, 1);
    for (;;) {
      c = v((w.a.x + w.b.x) / 2 + u(-2, 2), (w.a.y + w.b.y) / 2 + u(-2, 2));
      const t = Math.max(
        0,
        Math.min(
          1,
          ((c.x - w.a.x) * (w.b.x - w.a.x) + (c.y - w.a.y) * (w.b.y - w.a.y)) /
            ((w.b.x - w.a.x) ** 2 + (w.b.y - w.a.y) ** 2),
        ),
      );
      const d = Math.hypot(
        c.x - (w.a.x + t * (w.b.x - w.a.x)),
        c.y - (w.a.y + t * (w.b.y - w.a.y)),
      );
      // Beside the wall (its projection strictly between the ends), where the worksheet's line
      // test and the wall agree; past an end is a challenge, not a worksheet case.
      if (Math.abs(d - r) > 1e-6 && t > 0 && t < 1) break;
    }
    cases.push(fixed(e, `random wall ${i + 1}`, [ball(c.x, c.y, 0, 0, r), w], ['random']));
  });
  return cases;
}

function responseCases(): Case[] {
  const e: Exercise = 'response';
  const cases = [
    fixed(e, "the worksheet's wall, shot from the left", [v(6, 1), WORKSHEET_WALL]),
    fixed(e, 'head-on into a vertical wall', [v(5, 0), VERTICAL], ['vertical']),
    fixed(e, 'at an angle into a vertical wall', [v(3, -4), VERTICAL], ['vertical']),
    fixed(e, 'falling onto a horizontal wall', [v(2, -3), HORIZONTAL]),
    fixed(e, 'a zero-speed ball', [v(0, 0), WORKSHEET_WALL], ['zeroSpeed']),
    fixed(e, 'sliding along the wall (grazing)', [v(1, 3), WORKSHEET_WALL], ['grazing']),
    fixed(e, 'the wall drawn top to bottom (its normal flips)', [v(6, 1), REVERSED]),
    fixed(e, 'a wall of zero length: nothing to bounce off', [v(3, -2), POINT], ['zeroLength']),
  ];
  const u = uniform(SEED + 6);
  randomWalls(SEED + 7, 4).forEach((w, i) => {
    const vi = v(u(-10, 10), u(-10, 10));
    const args = [vi, w];
    cases.push({
      exercise: e,
      name: `random wall ${i + 1}: |vf| = |vi|`,
      args,
      tags: ['random'],
      property: 'speedKept',
    });
    cases.push({
      exercise: e,
      name: `random wall ${i + 1}: vf · n = −vi · n`,
      args,
      tags: ['random'],
      property: 'normalReversed',
    });
  });
  return cases;
}

const BUILDERS: Readonly<Record<Exercise, () => Case[]>> = {
  boundary: boundaryCases,
  updateOrder: updateOrderCases,
  wallVector: wallVectorCases,
  normalVector: normalVectorCases,
  isColliding: isCollidingCases,
  response: responseCases,
};

const cache = new Map<Exercise, readonly Case[]>();

/** The cases for one exercise (always the same ones, in the same order). */
export function casesFor(exercise: Exercise): readonly Case[] {
  let c = cache.get(exercise);
  if (!c) {
    c = Object.freeze(BUILDERS[exercise]());
    cache.set(exercise, c);
  }
  return c;
}

/** A deep copy of a case's arguments, so a student's function may change what it is given. */
export function freshArgs(c: Case): unknown[] {
  return JSON.parse(JSON.stringify(c.args)) as unknown[];
}
