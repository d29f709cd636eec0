import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { findingsPlugin } from './scripts/vite-findings';

const root = import.meta.dirname;

// Multi-page static site. base './' makes every URL in dist/ relative, so the build works from
// any sub-path of a static host (for example https://school.example/some/class/ricochet/).
export default defineConfig({
  base: './',
  plugins: [findingsPlugin(root)],
  build: {
    target: 'es2022',
    rollupOptions: {
      input: {
        index: resolve(root, 'index.html'),
        pong: resolve(root, 'pong.html'),
        pool: resolve(root, 'pool.html'),
        lab: resolve(root, 'lab.html'),
        findings: resolve(root, 'findings.html'),
      },
    },
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1' },
  preview: { host: '127.0.0.1' },
});
