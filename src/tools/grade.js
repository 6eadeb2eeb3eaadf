#!/usr/bin/env node
/**
 * npm run grade -- <files or folders> [--out=DIR] [--shard=i/n] [--timeout=SECONDS]
 * npm run grade -- --merge <grades.csv ...> [--out=DIR]
 *
 * Grades exported submissions (src/exercises/submission.js) headless, with the exercises' own
 * pages (the code the student's "Check" runs), on LAB_RENDERER's renderer (SwiftShader by
 * default; llvmpipe), and writes DIR/grades.csv (student, exercise, score, verdict, the known
 * mistake named, the reason a file was not graded, each check) and DIR/grades.json (every row with
 * the whole result). It never trusts the result inside a submission: each is graded again, and a
 * claimed score that differs is said in the row. A file that does not parse, is too large, names
 * no exercise of this site, does not compile or does not answer in time is a row with the reason;
 * the run goes on. --shard=i/n grades the i-th of n deterministic parts of the files (n machines
 * grade a class together); --merge joins their CSVs into one, sorted as one run would be.
 */
import { mkdirSync, readFileSync, writeFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import puppeteer from 'puppeteer-core';
import {
  ensureChromium,
  chromiumArgs,
  checkRenderer,
  removeProfile,
  selectedRenderer,
} from '../../tests/support/chromium.js';
import { startSite } from '../../tests/support/server.js';
import { submissionFiles, gradeFiles } from './gradeRun.js';
import { toCsv, mergeCsv, shardOf, parseShard } from '../exercises/report.js';

const argv = process.argv.slice(2);
/** @type {{ out: string, shard: number[]|null, timeout: number }} */
const opts = { out: 'grades', shard: null, timeout: 60 };
const paths = [];
let merge = false;
for (const a of argv) {
  if (a === '--merge') merge = true;
  else if (a.startsWith('--out=')) opts.out = a.slice(6);
  else if (a.startsWith('--shard=')) opts.shard = parseShard(a.slice(8));
  else if (a.startsWith('--timeout=')) opts.timeout = Number(a.slice(10));
  else if (a === '--help' || a === '-h') {
    console.log(
      readFileSync(new URL(import.meta.url), 'utf8')
        .split('\n')
        .slice(2, 16)
        .join('\n'),
    );
    process.exit(0);
  } else if (a.startsWith('--')) {
    console.error(`grade: unknown option ${a} (see --help)`);
    process.exit(2);
  } else paths.push(a);
}
if (!paths.length) {
  console.error('grade: name the submission files or folders (or CSVs with --merge); see --help');
  process.exit(2);
}
if (!(opts.timeout > 0)) {
  console.error('grade: --timeout takes a number of seconds above 0');
  process.exit(2);
}
const outDir = resolve(opts.out);
mkdirSync(outDir, { recursive: true });

if (merge) {
  const csv = mergeCsv(paths.map((p) => readFileSync(p, 'utf8')));
  writeFileSync(join(outDir, 'grades.csv'), csv);
  console.log(
    `grade: ${csv.trim().split('\n').length - 1} rows from ${paths.length} reports -> ${join(outDir, 'grades.csv')}`,
  );
  process.exit(0);
}

let files = submissionFiles(paths);
// Rows name files relative to the one folder given, else to the working folder.
const root =
  paths.length === 1 && statSync(paths[0]).isDirectory() ? resolve(paths[0]) : process.cwd();
const rel = (/** @type {string} */ f) => relative(root, f) || f;
if (opts.shard) {
  const chosen = new Set(shardOf(files.map(rel), opts.shard[0], opts.shard[1]));
  files = files.filter((f) => chosen.has(rel(f)));
}
const renderer = selectedRenderer();
const executablePath = ensureChromium(renderer);
const started = performance.now();
const site = await startSite();
const args = chromiumArgs(renderer);
const browser = await puppeteer.launch({ executablePath, args, headless: true });
let code = 0;
try {
  const rendererString = await checkRenderer(browser, renderer);
  console.log(
    `grade: ${files.length} submissions on ${renderer.name} (${rendererString})${opts.shard ? `, shard ${opts.shard.join('/')}` : ''}`,
  );
  const t0 = performance.now();
  const rows = await gradeFiles({
    files,
    root,
    timeoutMs: opts.timeout * 1000,
    open: async (pageId) => {
      const page = await browser.newPage();
      await page.goto(new URL(`page.html?p=${pageId}&capture&lang=en`, site.url).href);
      await page.waitForFunction('window.__lab.ready === true || window.__lab.error', {
        timeout: 120_000,
      });
      const error = await page.evaluate(() => window.__lab.error);
      if (error) throw new Error(error);
      return page;
    },
    progress: (r) =>
      console.log(
        `  ${r.file}: ${r.student || '?'} ${r.exercise || '?'} ${r.verdict}${r.score === null ? '' : ` ${r.score}`}${r.mistake ? ` (${r.mistake})` : ''}${r.reason ? ` - ${r.reason}` : ''}`,
      ),
  });
  const seconds = (performance.now() - t0) / 1000;
  writeFileSync(join(outDir, 'grades.csv'), toCsv(rows));
  writeFileSync(
    join(outDir, 'grades.json'),
    `${JSON.stringify({ renderer: rendererString, rows }, null, 2)}\n`,
  );
  const count = (/** @type {string} */ v) => rows.filter((r) => r.verdict === v).length;
  console.log(
    `grade: ${rows.length} rows (${count('pass')} pass, ${count('fail')} fail, ${count('does not compile')} do not compile, ${count('refused')} refused, ${count('timed out')} timed out) in ${seconds.toFixed(1)} s (${files.length ? ((60 * files.length) / seconds).toFixed(0) : 0} a minute; with the build and the browser ${((performance.now() - started) / 1000).toFixed(1)} s) -> ${join(outDir, 'grades.csv')}`,
  );
} catch (e) {
  console.error(`grade: ${/** @type {Error} */ (e).stack || e}`);
  code = 1;
} finally {
  await browser.close();
  removeProfile(args);
  await site.close();
}
process.exit(code);
