import { defineConfig } from 'vitest/config';

// Projects: `unit` (pure maths, rules, lab; node) and `browser` (the built site served locally
// and driven in Debian's Chromium through playwright-core) make `npm test`; `soak` (long runs:
// a million Pong steps, 100,000 pool steps) is `npm run test:soak`, run by .ci/run.
export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/e2e/**', 'tests/soak/**', 'node_modules/**'],
          environment: 'node',
          // Property and fuzz suites run for seconds; on a loaded 2-core machine the 5 s default
          // was hit by a test that takes 3 s when quiet. Behaviour, not speed, is asserted here.
          testTimeout: 30_000,
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/globalSetup.ts'],
          fileParallelism: false,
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
