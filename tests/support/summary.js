/**
 * Plain closing lines for CI, one per renderer that ran: tests passed and failed, and what the
 * screenshot captures took (from vitest's JSON reports, test-results/vitest-<renderer>.json).
 * - "wall": the screenshot file's elapsed time over its number of captures, while the rest of the
 *   suite ran beside it on the same CPUs;
 * - "each": the median time of one capture test (they run concurrently, so it is longer).
 */
import { existsSync, readFileSync } from 'node:fs';
import { RENDERERS } from './chromium.js';

const median = (/** @type {number[]} */ v) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length ? (s[(s.length - 1) >> 1] + s[s.length >> 1]) / 2 : NaN;
};

for (const name of Object.keys(RENDERERS)) {
  const file = `test-results/vitest-${name}.json`;
  if (!existsSync(file)) continue;
  const r = JSON.parse(readFileSync(file, 'utf8'));
  const skipped = r.numPendingTests + r.numTodoTests;
  let line = `${name}: ${r.numPassedTests} passed, ${r.numFailedTests} failed`;
  if (skipped) line += `, ${skipped} skipped`;
  const screens = r.testResults.find((/** @type {any} */ f) =>
    f.name.endsWith('tests/screens/screens.test.js'),
  );
  const captures = (screens?.assertionResults ?? []).filter(
    (/** @type {any} */ a) => a.title.includes('--') && a.status === 'passed',
  );
  if (captures.length) {
    const wall = (screens.endTime - screens.startTime) / 1000 / captures.length;
    const each = median(captures.map((/** @type {any} */ a) => a.duration)) / 1000;
    line += `; ${captures.length} screenshots, ${wall.toFixed(2)} s a capture (wall), ${each.toFixed(2)} s each (median)`;
  }
  console.log(line);
  // The failures by name, with the first lines of their messages: CI keeps only the tail of its
  // output, and this is the part of it that says what to mend.
  for (const f of r.testResults) {
    const where = f.name.replace(/^.*?(tests\/)/, '$1');
    for (const a of f.assertionResults ?? []) {
      if (a.status !== 'failed') continue;
      console.log(`  FAILED ${where} > ${a.fullName ?? a.title}`);
      for (const m of a.failureMessages ?? []) {
        const lines = String(m)
          .split('\n')
          .filter((l) => l.trim() && !/^\s*at .*node_modules/.test(l))
          .slice(0, 6);
        for (const l of lines) console.log(`    ${l.slice(0, 300)}`);
      }
    }
    if (f.status === 'failed' && !(f.assertionResults ?? []).some((a) => a.status === 'failed')) {
      console.log(`  FAILED ${where}: ${String(f.message).slice(0, 300)}`);
    }
  }
}
