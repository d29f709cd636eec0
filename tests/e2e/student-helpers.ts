/** Small helpers shared by the "Your code" browser tests (tests/e2e/student*.test.ts). */
import { inject } from 'vitest';
import { type Page, pageUrl, waitForHook } from './harness';

/**
 * `window.ricochet.studentCode.set(exercise, source, options)`: sets (and saves) the student's
 * source for one exercise and resolves to that exercise's report, typed `R` by the caller.
 * `language` picks the tab's language ('csharp'); without it the tab keeps its own.
 */
export const setCode = <R = unknown>(
  page: Page,
  exercise: string,
  source: string,
  language?: string,
): Promise<R> =>
  page.evaluate(
    ([e, s, l]) =>
      (
        window.ricochet as unknown as {
          studentCode: { set(e: string, s: string, o: { language?: string }): Promise<unknown> };
        }
      ).studentCode.set(e!, s!, l ? { language: l } : {}),
    [exercise, source, language ?? ''] as const,
  ) as Promise<R>;

/** The worksheet's right IsCollidingWith, as a student writes it in JavaScript. */
export const IS_COLLIDING = `function isCollidingWith(ball, wall) {
  const ab = { x: wall.b.x - wall.a.x, y: wall.b.y - wall.a.y };
  let t = ((ball.position.x - wall.a.x) * ab.x + (ball.position.y - wall.a.y) * ab.y) / (ab.x * ab.x + ab.y * ab.y);
  t = Math.max(0, Math.min(1, t));
  return Math.hypot(ball.position.x - (wall.a.x + t * ab.x), ball.position.y - (wall.a.y + t * ab.y)) <= ball.radius;
}`;

/** The worksheet's right collision response (vf = vi − 2(vi·n)n, through Vector2). */
export const RESPONSE = `function collisionResponse(vi, wall) {
  const n = Vector2.Perpendicular(new Vector2(wall.b.x - wall.a.x, wall.b.y - wall.a.y)).normalized;
  return Vector2.Project(Vector2.from(vi).negated(), n).times(2).plus(vi);
}`;

/** Opens pool.html on `page` and saves `isColliding` and `response` there as the student's. */
export async function saveOnPool(page: Page, isColliding: string, response: string): Promise<void> {
  await page.goto(pageUrl(inject('baseUrl'), 'pool.html'));
  await waitForHook(page);
  await setCode(page, 'isColliding', isColliding);
  await setCode(page, 'response', response);
}

/**
 * Waits until the running page's `state().steps` has gone `more` steps on, and prints the rate
 * against the `wanted` one (printed, not asserted: a loaded machine is slower, not wrong).
 */
export async function printStepsPerSecond(
  page: Page,
  what: string,
  more: number,
  wanted: number,
  timeout: number,
): Promise<void> {
  const at = () =>
    page.evaluate(() => ({
      steps: (window.ricochet!.state() as { steps: number }).steps,
      t: performance.now(),
    }));
  const s0 = await at();
  await page.waitForFunction(
    ([s, n]) => (window.ricochet!.state() as { steps: number }).steps > s! + n!,
    [s0.steps, more] as const,
    { timeout },
  );
  const s1 = await at();
  const rate = ((s1.steps - s0.steps) / (s1.t - s0.t)) * 1000;
  console.log(`${what}: ${rate.toFixed(1)} steps per second (${wanted} wanted)`);
}
