/**
 * `--against PATH` for the side-by-side benches (benchPoolBreak.ts, benchWorld.ts): loads another
 * checkout's module and checks it exports the functions the bench calls, so a wrong path says so
 * at once instead of failing mid-run.
 */
import { pathToFileURL } from 'node:url';

export async function loadAgainst<T>(
  path: string,
  names: readonly (keyof T & string)[],
): Promise<T> {
  const mod = (await import(pathToFileURL(path).href)) as Record<string, unknown>;
  const missing = names.filter((n) => typeof mod[n] !== 'function');
  if (missing.length > 0) {
    const list =
      names.length === 1 ? names[0] : `${names.slice(0, -1).join(', ')} and ${names.at(-1)}`;
    throw new Error(`--against ${path} does not export ${list}`);
  }
  return mod as T;
}
