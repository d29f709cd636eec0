/**
 * Unity answers to the six exercises as a student writes them in the worksheet's scripts, and
 * the usual mistakes, for the compiler's end-to-end tests (each must pass, or fail with the same
 * hint as its JavaScript twin).
 */
import type { Exercise } from '../../../src/student/exercises';
import { CSHARP_STARTERS } from '../../../src/student/csharp/starters';

const fill = (exercise: Exercise, marker: RegExp, code: string): string => {
  const s = CSHARP_STARTERS[exercise];
  if (!marker.test(s)) throw new Error(`marker ${marker} not in the ${exercise} starter`);
  return s.replace(marker, code);
};

export const boundary = (body: string): string =>
  fill('boundary', /\/\/ TODO Question 3a[\s\S]*?\/\/ The left/, `${body}\n        // The left`);

export const CORRECT: Readonly<Record<Exercise, string>> = {
  boundary: boundary(`if (position.y + Radius >= TopBoundary)
        {
            position.y = TopBoundary - Radius;
            Velocity.y = -Mathf.Abs(Velocity.y);
        }
        else if (position.y - Radius <= BottomBoundary)
        {
            position.y = BottomBoundary + Radius;
            Velocity.y = Mathf.Abs(Velocity.y);
        }`),
  updateOrder: CSHARP_STARTERS.updateOrder,
  wallVector: fill(
    'wallVector',
    /\/\/ wallVec = \.\.\./,
    'wallVec = top.position - bottom.position;',
  ),
  normalVector: fill(
    'normalVector',
    /\/\/ normalVec = \.\.\./,
    'normalVec = Vector2.Perpendicular(wallVec).normalized;',
  ),
  isColliding: fill(
    'isColliding',
    /return false;/,
    `Vector2 b = other.bottom.position;
        Vector2 wallVec = other.top.position - other.bottom.position;
        float t = Vector2.Dot(position - b, wallVec) / wallVec.sqrMagnitude;
        t = Mathf.Clamp01(t);
        Vector2 closest = b + t * wallVec;
        float d = Vector2.Distance(position, closest);
        return d <= Radius;`,
  ),
  response: fill(
    'response',
    /Vector2 vf = vi;/,
    `Vector2 perp = Vector2.Perpendicular(wall.wallVec);
            Vector2 n = perp.normalized;
            Vector2 P = Vector2.Dot(-vi, n) * n;
            Vector2 vf = 2 * P + vi;`,
  ),
};

export const response = (code: string): string => fill('response', /Vector2 vf = vi;/, code);
export const normal = (code: string): string =>
  fill('normalVector', /\/\/ normalVec = \.\.\./, code);

/** The worksheet's own IsCollidingWith: the wall as a line, |n·(p − center)| <= Radius. */
export const LINE_TEST = fill(
  'isColliding',
  /return false;/,
  `float d = Mathf.Abs(Vector2.Dot(other.normalVec, position - other.center));
        return d <= Radius;`,
);

/** C# written as tests/student/solutions.ts SOLUTIONS are in JavaScript (so mutants pair up). */
const TWIN_BASE: Readonly<Partial<Record<Exercise, string>>> = {
  boundary: boundary(`if (position.y + Radius >= TopBoundary)
        {
            position.y = TopBoundary - Radius;
            Velocity.y = -Velocity.y;
        }
        else if (position.y - Radius <= BottomBoundary)
        {
            position.y = BottomBoundary + Radius;
            Velocity.y = -Velocity.y;
        }`),
};

export type Twin = Readonly<{ exercise: Exercise; name: string; source: string }>;

/** A C# mistake named as its JavaScript twin in tests/student/solutions.ts MUTANTS. */
function twin(exercise: Exercise, name: string, from: string, to: string): Twin {
  const s = TWIN_BASE[exercise] ?? CORRECT[exercise];
  if (!s.includes(from))
    throw new Error(`twin ${name}: '${from}' is not in the ${exercise} answer`);
  return { exercise, name, source: s.replace(from, to) };
}

const TOP_FLIP = `TopBoundary - Radius;
            Velocity.y = -Velocity.y;`;
const NORMAL = 'normalVec = Vector2.Perpendicular(wallVec).normalized;';

export const TWINS: readonly Twin[] = [
  twin('boundary', 'velocity not flipped (vf = vi)', TOP_FLIP, 'TopBoundary - Radius;'),
  twin('boundary', '`>` for `>=`', 'Radius >= TopBoundary', 'Radius > TopBoundary'),
  twin(
    'boundary',
    'x and y swapped (wrong axis)',
    TOP_FLIP,
    'TopBoundary - Radius;\n            Velocity.x = -Velocity.x;',
  ),
  twin('boundary', 'no position correction', 'position.y = TopBoundary - Radius;', ''),
  twin(
    'boundary',
    'sign flipped in the correction',
    'position.y = TopBoundary - Radius;',
    'position.y = TopBoundary + Radius;',
  ),
  twin(
    'updateOrder',
    'check, then move (Q3c)',
    `MoveBall();

        // Handle collisions with the boundary  <-- the highlighted code
        HandleBoundaryCollision();`,
    `HandleBoundaryCollision();
        MoveBall();`,
  ),
  twin(
    'wallVector',
    'sign flipped (a − b)',
    'wallVec = top.position - bottom.position;',
    'wallVec = bottom.position - top.position;',
  ),
  twin(
    'wallVector',
    'x and y swapped',
    'wallVec = top.position - bottom.position;',
    'Vector2 d = top.position - bottom.position;\n        wallVec = new Vector2(d.y, d.x);',
  ),
  twin('normalVector', 'not normalised', NORMAL, 'normalVec = Vector2.Perpendicular(wallVec);'),
  twin(
    'normalVector',
    'sign flipped (clockwise)',
    NORMAL,
    'normalVec = -Vector2.Perpendicular(wallVec).normalized;',
  ),
  twin(
    'normalVector',
    'wrong axis (the wall vector itself)',
    NORMAL,
    'normalVec = wallVec.normalized;',
  ),
  twin(
    'normalVector',
    'x and y swapped',
    NORMAL,
    'Vector2 n = Vector2.Perpendicular(wallVec).normalized;\n        normalVec = new Vector2(n.y, n.x);',
  ),
  twin('isColliding', '`<` for `<=`', 'd <= Radius', 'd < Radius'),
  twin(
    'isColliding',
    'x and y swapped',
    'Vector2.Distance(position, closest)',
    'new Vector2(position.y - closest.x, position.x - closest.y).magnitude',
  ),
  twin('response', 'vf = vi', 'Vector2 vf = 2 * P + vi;', 'Vector2 vf = vi;'),
  twin(
    'response',
    'sign flipped (vi − 2P)',
    'Vector2 vf = 2 * P + vi;',
    'Vector2 vf = vi - 2 * P;',
  ),
  twin('response', 'P added once', 'Vector2 vf = 2 * P + vi;', 'Vector2 vf = P + vi;'),
  twin(
    'response',
    'x and y swapped',
    'Vector2 vf = 2 * P + vi;',
    'Vector2 v = 2 * P + vi;\n            Vector2 vf = new Vector2(v.y, v.x);',
  ),
  twin(
    'response',
    'normal not normalised (hand-written projection)',
    'Vector2 P = Vector2.Dot(-vi, n) * n;',
    'Vector2 P = -Vector2.Dot(vi, perp) * perp;',
  ),
];
