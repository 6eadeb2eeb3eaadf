import { availableParallelism } from 'node:os';
import { defineConfig } from 'vitest/config';
import { lectureText } from './src/tools/lectureText.js';

// Test files run in parallel up to the CPU count; the browser files share one browser (one context
// each, tests/support/pages.js). Timeouts are sized for a machine whose CPUs are all busy: a
// heavy unit test takes about 3 s quiet and up to 4x that under load, never near these limits.
const cpus = availableParallelism();
// One JSON report per renderer, so that CI's two runs (tests/support/summary.js) both show.
const renderer = process.env.LAB_RENDERER || 'swiftshader';

export default defineConfig({
  test: {
    // The JSON report lets .ci/run print plain closing lines ("N passed, N failed", capture times).
    // LAB_REPORT puts it elsewhere (npm run test:repeat keeps one a run).
    reporters: [
      'default',
      ['json', { outputFile: process.env.LAB_REPORT || `test-results/vitest-${renderer}.json` }],
    ],
    maxWorkers: cpus,
    projects: [
      {
        // Pages import their Markdown text (src/tools/lectureText.js), in Node tests too.
        plugins: [lectureText()],
        test: {
          name: 'unit',
          include: ['tests/unit/**/*.test.js'],
          environment: 'node',
          testTimeout: 60_000,
        },
      },
      {
        // The browser tests import some pages' modules too (environment-mapping's CUBE_SIZE).
        plugins: [lectureText()],
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.js', 'tests/screens/**/*.test.js'],
          environment: 'node',
          globalSetup: ['tests/support/global-browser.js'],
          setupFiles: ['tests/support/renderer-check.js'],
          // Screenshot captures run concurrently inside their file (describe.concurrent).
          maxConcurrency: cpus,
          testTimeout: 120_000,
          hookTimeout: 300_000,
        },
      },
    ],
  },
});
