import { readdirSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { defineConfig } from 'vitest/config';

// Projects (docs/testing.md):
// - `unit`: the pure layers (physics, sim, lab, student, render) and the checks over the tree
//   (architecture, harness, scripts). No isolation: the files share one module graph per
//   worker, so the physics is imported once, not once per file; these tests keep no global state.
// - `unit-isolated`: the app shell and audio, which stub browser globals (window, document,
//   AudioContext) and mock modules (howler): each file gets a fresh module graph. Any other
//   folder under tests/ lands here too until it is listed in PURE.
// - `browser`: the built site served locally and driven in Debian's Chromium through
//   playwright-core; one Chromium for the run, a fresh context per page (tests/e2e/harness.ts).
// `npm test` runs these three; `soak` (a million Pong steps, 100,000 pool steps) is
// `npm run test:soak`, run by .ci/run.
const PURE = ['physics', 'sim', 'lab', 'student', 'render', 'architecture', 'harness', 'scripts'];
/**
 * Files in those folders that set state other files would see, so they run isolated:
 * enginesLoad swaps the loaders that src/lab/engineLoad.ts keeps for the whole program (the
 * wasm engines are loaded once per worker, by design) for failing ones; allocation counts the
 * bytes a physics call allocates, which depends on how V8 compiled it, so it runs where no
 * other file's calls have made the physics polymorphic (in the shared worker: 33 B a call, not 2).
 */
const ISOLATED_FILES = ['tests/lab/enginesLoad.test.ts', 'tests/physics/allocation.test.ts'];
/** The pure folders' test files as they are now, bar ISOLATED_FILES (the isolated project skips them). */
const PURE_FILES = PURE.flatMap((dir) =>
  readdirSync(join(import.meta.dirname, 'tests', dir), { recursive: true, encoding: 'utf8' })
    .filter((f) => f.endsWith('.test.ts'))
    .map((f) => `tests/${dir}/${f.split('\\').join('/')}`),
).filter((f) => !ISOLATED_FILES.includes(f));

// Property and fuzz suites run for seconds; on a loaded 2-core machine the 5 s default was hit
// by a test that takes 3 s when quiet. Behaviour, not speed, is asserted here.
const UNIT_TIMEOUT = 30_000;

export default defineConfig({
  test: {
    // A worker per core, and at least two: vitest's own default is one fewer than the cores (one
    // on a 2-core machine), and a browser file mostly waits on Chromium, another process. On the
    // 2-core machine a third worker gave no time back (634 s against 635 s, at load 14).
    maxWorkers: Math.max(2, availableParallelism()),
    projects: [
      {
        test: {
          name: 'unit',
          include: PURE.map((dir) => `tests/${dir}/**/*.test.ts`),
          exclude: ISOLATED_FILES,
          environment: 'node',
          isolate: false,
          testTimeout: UNIT_TIMEOUT,
        },
      },
      {
        test: {
          name: 'unit-isolated',
          include: ['tests/**/*.test.ts'],
          exclude: [...PURE_FILES, 'tests/e2e/**', 'tests/soak/**'],
          environment: 'node',
          testTimeout: UNIT_TIMEOUT,
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/globalSetup.ts'],
          // The browser files keep their state in their own scope (a browser per file, a context
          // per page) and stub nothing, so they share a worker's module graph: playwright-core
          // and the harness load once per worker, not once per file (0.4 s a file).
          isolate: false,
          // Files run side by side as the unit files do (one Chromium server and a fresh context
          // per page, so they share nothing). calm.test.ts watches pages for
          // seconds each: three of its cases at a time.
          maxConcurrency: 3,
          // A page under test is a second process on a 2-core machine: what a test waits for
          // (a lazy chunk, a worker's answer) can take seconds when two files run at once.
          expect: { poll: { timeout: 10_000 } },
          testTimeout: 60_000,
          hookTimeout: 180_000,
        },
      },
      {
        test: {
          name: 'soak',
          include: ['tests/soak/**/*.test.ts'],
          environment: 'node',
          testTimeout: 900_000,
        },
      },
    ],
  },
});
