/**
 * `npm run test:repeat -- N`: run the browser suite N times (on LAB_RENDERER's renderer) and
 * report every test whose result was not the same in all runs (flaky), and every test that
 * failed in all of them, each with the runs it failed in and the first line of its failure.
 * Exits non-zero when there is either. Each run's report and output stay in
 * test-results/repeat-<renderer>/ (run-N.json, run-N.log: the whole failure, diff included).
 * Ctrl-C (SIGINT) stops it: the run under way is dropped and the finished ones are reported
 * (exit code 130 when nothing was flaky, so a stopped repeat never reads as a passed one). Each
 * run has a temporary folder of its own, removed after it, stopped or not.
 */
import { spawn } from 'node:child_process';
import { closeSync, mkdirSync, mkdtempSync, openSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { selectedRenderer } from './chromium.js';

const runs = Number(process.argv[2] ?? 20);
/** Files or filters after N (`npm run test:repeat -- 20 tests/browser/every-page.test.js`). */
const only = process.argv.slice(3);
if (!Number.isInteger(runs) || runs < 2) {
  console.error(
    'usage: npm run test:repeat -- N [file ...]   (N >= 2 runs of the browser suite, or of those files)',
  );
  process.exit(2);
}
const renderer = selectedRenderer().name;
const dir = `test-results/repeat-${renderer}`;
mkdirSync(dir, { recursive: true });

/** @type {Map<string, string[]>} test -> status in each run */
const results = new Map();
/** @type {Map<string, string[]>} test -> "run N: first line of the failure", a failed run each */
const failures = new Map();
let stopped = false;
/** @type {import('node:child_process').ChildProcess|null} */
let child = null;
// The run is a process group of its own (npx, vitest, its workers, Chromium): npx does not pass
// a signal on, so the stop goes to the whole group (a terminal's Ctrl-C reaches this process).
process.on('SIGINT', () => {
  stopped = true;
  if (child?.pid) process.kill(-child.pid, 'SIGINT');
});
let done = 0;
for (let i = 0; i < runs && !stopped; i++) {
  const out = `${dir}/run-${i + 1}.json`;
  rmSync(out, { force: true });
  const t0 = Date.now();
  const log = openSync(`${dir}/run-${i + 1}.log`, 'w');
  // Each run's temporary folder (TMPDIR: the site's build, the browser's profile and its own
  // files), removed after the run: a stopped run skips the suite's teardown, which would have
  // left them in the system's temporary folder, and a suite running beside the repeat keeps its own.
  const tmp = mkdtempSync(join(tmpdir(), 'shading-lab-repeat-'));
  await new Promise((resolve) => {
    child = spawn('npx', ['vitest', 'run', '--project', 'browser', ...only], {
      stdio: ['ignore', log, log],
      env: { ...process.env, LAB_REPORT: out, TMPDIR: tmp },
      detached: true,
    });
    child.on('exit', resolve);
    child.on('error', resolve);
  });
  child = null;
  closeSync(log);
  // (The browser may still be closing its profile for a moment after the run's exit.)
  rmSync(tmp, { recursive: true, force: true, maxRetries: 5, retryDelay: 200 });
  if (stopped) break;
  done = i + 1;
  /** @type {any} */
  let report;
  try {
    report = JSON.parse(readFileSync(out, 'utf8'));
  } catch {
    // A run that wrote no report (it crashed): counted as a failure of its own line.
    report = { testResults: [] };
    const key = '(a run that wrote no report)';
    results.set(key, [...(results.get(key) ?? Array(i).fill('passed')), 'failed']);
  }
  let failed = 0;
  for (const file of report.testResults) {
    for (const a of file.assertionResults) {
      const key = `${file.name.replace(`${process.cwd()}/`, '')} > ${a.fullName}`;
      const list = results.get(key) ?? Array(i).fill('absent');
      list.push(a.status);
      results.set(key, list);
      if (a.status === 'failed') {
        failed++;
        const first = String(a.failureMessages?.[0] ?? '')
          .split('\n')[0]
          .slice(0, 300);
        failures.set(key, [...(failures.get(key) ?? []), `run ${i + 1}: ${first}`]);
      }
    }
  }
  for (const list of results.values()) if (list.length < i + 1) list.push('absent');
  console.log(
    `[${renderer}] run ${i + 1}/${runs}: ${failed} failed, ${((Date.now() - t0) / 1000).toFixed(0)} s`,
  );
}

const flaky = [...results].filter(([, s]) => new Set(s).size > 1);
const broken = [...results].filter(([, s]) => new Set(s).size === 1 && s[0] === 'failed');
console.log(
  `[${renderer}] ${done} runs${stopped ? ` (stopped: ${done} of ${runs} finished)` : ''}, ${results.size} tests: ${flaky.length} flaky, ${broken.length} failing every time`,
);
for (const [name, s] of flaky) {
  const counts = Object.entries(
    s.reduce((/** @type {Record<string, number>} */ c, x) => ((c[x] = (c[x] ?? 0) + 1), c), {}),
  );
  console.log(`  flaky: ${name} (${counts.map(([k, n]) => `${n} ${k}`).join(', ')})`);
  for (const f of failures.get(name) ?? []) console.log(`    ${f}`);
}
for (const [name] of broken) {
  console.log(`  failing: ${name}`);
  for (const f of (failures.get(name) ?? []).slice(0, 3)) console.log(`    ${f}`);
}
if (flaky.length || broken.length) console.log(`  (whole failures: ${dir}/run-N.log)`);
process.exit(flaky.length || broken.length ? 1 : stopped ? 130 : 0);
