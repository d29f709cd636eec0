/**
 * The built site served on 127.0.0.1 for the scripts that look at it in Chromium
 * (scripts/lighthouse.ts, scripts/screenshots.ts): an existing build (`--dist`), or a fresh one in
 * a temporary folder that `close()` removes again.
 */
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, preview } from 'vite';

export type ServedBuild = Readonly<{
  /** The site's root address, ending in '/'. */
  base: string;
  /** Stops the server, and removes the build if this made it. */
  close(): Promise<void>;
}>;

export async function serveBuild(root: string, dist?: string): Promise<ServedBuild> {
  let made: string | null = null;
  if (!dist) {
    made = dist = await mkdtemp(join(tmpdir(), 'ricochet-build-'));
    await build({ root, logLevel: 'warn', build: { outDir: dist, emptyOutDir: true } });
  }
  const server = await preview({
    root,
    logLevel: 'warn',
    build: { outDir: dist },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
  });
  return {
    base: server.resolvedUrls?.local[0] ?? '',
    async close() {
      await new Promise<void>((done) => server.httpServer.close(() => done()));
      if (made) await rm(made, { recursive: true, force: true });
    },
  };
}
