/** The tree's files for the checks over it (size, comments), walked without any tool. */
import { readdirSync } from 'node:fs';
import { join } from 'node:path';

/** The repository's root. */
export const ROOT = join(import.meta.dirname, '..', '..');

/** Every file under `dir` whose name ends in one of `extensions` (".ts"), as absolute paths. */
export function filesUnder(dir: string, extensions: readonly string[]): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) =>
    e.isDirectory()
      ? filesUnder(join(dir, e.name), extensions)
      : extensions.some((x) => e.name.endsWith(x))
        ? [join(dir, e.name)]
        : [],
  );
}
