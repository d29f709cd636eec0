/**
 * Global setup for the `browser` Vitest project: builds the site ONCE, then serves it twice, and
 * starts the run's Chromium —
 *
 *   inject('baseUrl')     `vite preview` at the server root, e.g. http://127.0.0.1:41234/
 *   inject('subpathUrl')  a tiny node static server under a deep sub-path,
 *                         e.g. http://127.0.0.1:41235/some/class/ricochet/ (what a class host does)
 *   inject('distDir')     the built folder on disk
 *   inject('chromiumEndpoints')  two Chromium servers (default flags, and AUDIO_ARGS) that every
 *                         test file's launchBrowser() connects to (harness.ts): one browser start
 *                         for the run instead of one or two per file
 *
 * Both URLs end with '/', so `new URL('pong.html', baseUrl)` works. The build goes to a fresh
 * folder under the OS temp dir (several people share this work tree; a shared dist/ would be
 * clobbered mid-run). Set RICOCHET_E2E_PREBUILT=<dir> to serve an existing build instead.
 */
import { createReadStream } from 'node:fs';
import { mkdtemp, rm, stat } from 'node:fs/promises';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { build, preview } from 'vite';
import type { TestProject } from 'vitest/node';
import { findChromium, launchBrowserServer } from './harness';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The built site served by `vite preview` at the root, ending in '/'. */
    baseUrl: string;
    /** The same build under /some/class/ricochet/, ending in '/'. */
    subpathUrl: string;
    /** The folder holding the build. */
    distDir: string;
  }
}

export const SUBPATH = '/some/class/ricochet/';

const root = resolve(import.meta.dirname, '..', '..');

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.ico': 'image/x-icon',
  '.webp': 'image/webp',
  '.wav': 'audio/wav',
  '.mp3': 'audio/mpeg',
  '.ogg': 'audio/ogg',
  '.webm': 'audio/webm',
  '.woff2': 'font/woff2',
  '.txt': 'text/plain; charset=utf-8',
  '.webmanifest': 'application/manifest+json',
};

/** A static file server for `dir`, mounted at `prefix` only (everything else is 404). */
function serveUnderPrefix(dir: string, prefix: string): Server {
  return createServer((req, res) => {
    void (async () => {
      const url = new URL(req.url ?? '/', 'http://localhost');
      let path = decodeURIComponent(url.pathname);
      if (path === prefix.slice(0, -1)) {
        res.writeHead(301, { Location: prefix });
        res.end();
        return;
      }
      if (!path.startsWith(prefix)) {
        res.writeHead(404, { 'Content-Type': 'text/plain' });
        res.end('not under the sub-path');
        return;
      }
      path = path.slice(prefix.length);
      if (path === '' || path.endsWith('/')) path += 'index.html';
      const file = normalize(join(dir, path));
      if (file !== dir && !file.startsWith(dir + sep)) {
        res.writeHead(403);
        res.end();
        return;
      }
      try {
        const s = await stat(file);
        if (!s.isFile()) throw new Error('not a file');
        res.writeHead(200, {
          'Content-Type': TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream',
          'Content-Length': s.size,
          'Cache-Control': 'no-store',
        });
        if (req.method === 'HEAD') {
          res.end();
          return;
        }
        createReadStream(file).pipe(res);
      } catch {
        res.writeHead(404, { 'Content-Type': 'text/plain' });
        res.end('not found');
      }
    })();
  });
}

function listen(server: Server): Promise<number> {
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => ok((server.address() as AddressInfo).port));
  });
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  // Fail at once, before the build, if there is no browser to drive (the message names the
  // paths tried and CHROMIUM_PATH).
  const browserPath = findChromium();
  console.log(`browser tests drive ${browserPath}`);
  // The browsers start while the site builds.
  const browsers = Promise.all([launchBrowserServer(), launchBrowserServer({ audio: true })]);
  browsers.catch(() => undefined); // a failed start is thrown where it is awaited, below
  const closeBrowsers = async (): Promise<void> => {
    const started = await browsers.catch(() => []);
    await Promise.all(started.map((b) => b.close()));
  };
  const prebuilt = process.env.RICOCHET_E2E_PREBUILT;
  let outDir: string;
  let madeDir: string | null = null;
  if (prebuilt) {
    outDir = resolve(root, prebuilt);
    const built = await stat(join(outDir, 'index.html')).catch(() => null);
    if (!built?.isFile()) {
      await closeBrowsers();
      throw new Error(
        `RICOCHET_E2E_PREBUILT=${prebuilt}: there is no built site there (no index.html in ` +
          `${outDir}). Build it first: npx vite build --outDir ${prebuilt}`,
      );
    }
  } else {
    madeDir = await mkdtemp(join(tmpdir(), 'ricochet-e2e-'));
    outDir = join(madeDir, 'dist');
    try {
      await build({
        root,
        configFile: join(root, 'vite.config.ts'),
        logLevel: 'warn',
        build: { outDir, emptyOutDir: true },
      });
    } catch (err) {
      await rm(madeDir, { recursive: true, force: true });
      await closeBrowsers();
      throw err;
    }
  }
  const [plain, audio] = await browsers;

  const previewServer = await preview({
    root,
    configFile: join(root, 'vite.config.ts'),
    logLevel: 'warn',
    appType: 'mpa', // a missing page is a 404, not a silent fallback to index.html
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
  const address = previewServer.httpServer.address() as AddressInfo | null;
  if (!address) throw new Error('vite preview did not start listening');
  const baseUrl = `http://127.0.0.1:${address.port}/`;

  const staticServer = serveUnderPrefix(outDir, SUBPATH);
  const staticPort = await listen(staticServer);
  const subpathUrl = `http://127.0.0.1:${staticPort}${SUBPATH}`;

  project.provide('baseUrl', baseUrl);
  project.provide('subpathUrl', subpathUrl);
  project.provide('distDir', outDir);
  project.provide('chromiumEndpoints', { plain: plain.wsEndpoint(), audio: audio.wsEndpoint() });

  return async () => {
    await new Promise<void>((ok) => {
      staticServer.closeAllConnections();
      staticServer.close(() => ok());
    });
    await previewServer.close();
    await closeBrowsers();
    if (madeDir) await rm(madeDir, { recursive: true, force: true });
  };
}
