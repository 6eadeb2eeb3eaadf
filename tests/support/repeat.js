/**
 * `npm run test:repeat -- N`: run the browser suite N times (on LAB_RENDERER's renderer) and
 * report every test whose result was not the same in all runs (flaky), and every test that
 * failed in all of them. Exits non-zero when there is either.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { selectedRenderer } from './chromium.js';

const runs = Number(process.argv[2] ?? 20);
if (!Number.isInteger(runs) || runs < 2) {
  console.error('usage: npm run test:repeat -- N   (N >= 2 runs of the browser suite)');
  process.exit(2);
}
const renderer = selectedRenderer().name;
const dir = `test-results/repeat-${renderer}`;
mkdirSync(dir, { recursive: true });

/** @type {Map<string, string[]>} test -> status in each run */
const results = new Map();
for (let i = 0; i < runs; i++) {
  const out = `${dir}/run-${i + 1}.json`;
  rmSync(out, { force: true });
  const t0 = Date.now();
  spawnSync('npx', ['vitest', 'run', '--project', 'browser'], {
    stdio: ['ignore', 'ignore', 'inherit'],
    env: { ...process.env, LAB_REPORT: out },
  });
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
      if (a.status === 'failed') failed++;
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
  `[${renderer}] ${runs} runs, ${results.size} tests: ${flaky.length} flaky, ${broken.length} failing every time`,
);
for (const [name, s] of flaky) {
  const counts = Object.entries(
    s.reduce((/** @type {Record<string, number>} */ c, x) => ((c[x] = (c[x] ?? 0) + 1), c), {}),
  );
  console.log(`  flaky: ${name} (${counts.map(([k, n]) => `${n} ${k}`).join(', ')})`);
}
for (const [name] of broken) console.log(`  failing: ${name}`);
process.exit(flaky.length || broken.length ? 1 : 0);
