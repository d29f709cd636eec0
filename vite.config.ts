import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { findingsPlugin } from './scripts/vite-findings';

const root = import.meta.dirname;

// Multi-page static site. base './' makes every URL in dist/ relative, so the build works from
// any sub-path of a static host (for example https://school.example/some/class/ricochet/).
export default defineConfig({
  base: './',
  plugins: [
    // findings.html: docs/lab.md rendered into the build (scripts/vite-findings.ts).
    findingsPlugin(root),
    // Works offline in class: a service worker (Workbox, generated at build time) caches the
    // whole site on the first visit; src/app/offline.ts registers it, says "available offline"
    // and offers the update when a new build is deployed. Service workers need a secure
    // origin (https, or localhost); on plain http from another address the site simply runs
    // online. See docs/architecture.md ("Offline").
    VitePWA({
      registerType: 'prompt',
      injectRegister: false, // src/app/offline.ts registers it (no inline script: the CSP)
      manifest: {
        name: 'Ricochet — collision maths you can play with',
        short_name: 'Ricochet',
        description: 'Pong, a pool table and a lab for 2D collision maths.',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#0f172a',
        theme_color: '#0f172a',
        icons: [{ src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' }],
      },
      workbox: {
        // Every page, script, style, icon and sound (the music too: 108 KB), and the C# parser's
        // wasm (src/app/student/csharpCompiler.worker.ts), so C# works offline in class too.
        globPatterns: ['**/*.{html,js,css,svg,mp3,webmanifest,wasm}'],
        // Box2D's Emscripten glue names its .wasm with new URL(…, import.meta.url), so Vite emits
        // the file, but the lab's worker never fetches it (it may not): it gets the bytes inlined
        // in a chunk of their own (src/sim/engines/box2dWasm.ts). Not worth caching.
        globIgnores: ['**/Box2D*.wasm'],
        // A page opened with parameters (pool.html?scene=pool&…) is the same cached page.
        ignoreURLParametersMatching: [/.*/],
        // No single-page fallback: a missing page is a 404 (tests/e2e/pages.test.ts).
        navigateFallback: null,
        cleanupOutdatedCaches: true,
        // The C# grammar's wasm is 5.3 MB (about 320 KB gzipped).
        maximumFileSizeToCacheInBytes: 6 * 1024 * 1024,
      },
    }),
  ],
  build: {
    target: 'es2022',
    rollupOptions: {
      input: {
        index: resolve(root, 'index.html'),
        pong: resolve(root, 'pong.html'),
        pool: resolve(root, 'pool.html'),
        lab: resolve(root, 'lab.html'),
        findings: resolve(root, 'findings.html'),
        teacher: resolve(root, 'teacher.html'),
      },
    },
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
});
