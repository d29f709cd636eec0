/** Small helpers shared by the pool page's browser tests. */
import { inject } from 'vitest';
import { type Page, pageUrl } from './harness';

export type V = { x: number; y: number };
/** A table ball as the pool snapshot gives it. */
export type PoolBall = { id: number; position: V; velocity: V; pocketed: boolean };

/** pool.html with `search` (e.g. '?scene=pool&paused=1') on the test server. */
export const poolUrl = (search = ''): string => pageUrl(inject('baseUrl'), `pool.html${search}`);

export function snap<T>(page: Page): Promise<T> {
  return page.evaluate(() => window.ricochet!.state()) as Promise<T>;
}

export function toScreen(page: Page, p: V): Promise<V> {
  return page.evaluate((q) => window.ricochet!.worldToScreen(q), p);
}

/** Presses at world point `from`, drags to `to` and releases, with the real mouse. */
export async function dragWorld(page: Page, from: V, to: V, steps = 8): Promise<void> {
  const a = await toScreen(page, from);
  const b = await toScreen(page, to);
  await page.mouse.move(a.x, a.y);
  await page.mouse.down();
  await page.mouse.move(b.x, b.y, { steps });
  await page.mouse.up();
}
