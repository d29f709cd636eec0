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
