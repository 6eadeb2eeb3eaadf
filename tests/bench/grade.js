/**
 * How fast `npm run grade` marks a class: a folder of 60 submissions (every exercise's solution,
 * starter, known mistakes and correct variants, repeated), graded by the grader's own loop
 * (src/tools/gradeRun.js) in the bench's browser, three rounds. Round 1 opens each exercise's tab
 * (cold); rounds 2 and 3 reuse them, as the rest of a class does. Reported: submissions a minute
 * for each round, their median and spread, against the goal of 60 a minute on this machine.
 */
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer from 'puppeteer-core';
import { ensureChromium, chromiumArgs, removeProfile } from '../support/chromium.js';
import { startSite } from '../support/server.js';
import { exercises } from '../../src/exercises/catalog.js';
import { makeSubmission } from '../../src/exercises/submission.js';
import { gradeFiles, submissionFiles } from '../../src/tools/gradeRun.js';
import { variantTexts } from '../support/exercises.js';

const textOf = (/** @type {string} */ f) =>
  readFileSync(new URL(`../../shaders/${f}`, import.meta.url), 'utf8');

/** A class of `n` submissions, written into a new folder. @param {number} n */
function writeClass(n) {
  const dir = mkdtempSync(join(tmpdir(), 'shading-lab-class-'));
  /** @type {Record<string, string>[]} */
  const kinds = [];
  /** @type {string[]} */
  const ids = [];
  for (const ex of exercises) {
    const add = (/** @type {Record<string, string>} */ t) => {
      kinds.push(t);
      ids.push(ex.id);
    };
    add(variantTexts(ex, {}, ex.solution, textOf));
    add(variantTexts(ex, {}, ex.student, textOf));
    for (const m of ex.mistakes) add(variantTexts(ex, m, ex.student, textOf));
    for (const a of ex.alternatives) add(variantTexts(ex, a, ex.solution, textOf));
  }
  for (let i = 0; i < n; i++) {
    const k = i % kinds.length;
    const s = makeSubmission({
      exercise: ids[k],
      student: `Student ${String(i + 1).padStart(3, '0')}`,
      site: 'bench',
      texts: kinds[k],
      result: null,
    });
    writeFileSync(join(dir, `s${String(i).padStart(3, '0')}.json`), JSON.stringify(s));
  }
  return dir;
}

/** @param {(title: string, r: Record<string, any>, targets: [string, boolean][]) => void} report */
export async function runGradeBench(report, { n = 60, rounds = 3 } = {}) {
  const site = await startSite();
  const args = chromiumArgs();
  const browser = await puppeteer.launch({ executablePath: ensureChromium(), args });
  const dir = writeClass(n);
  try {
    const files = submissionFiles([dir]);
    /** Tabs kept between rounds, as one run keeps them for a whole class. */
    /** @type {Map<string, import('puppeteer-core').Page>} */
    const tabs = new Map();
    const open = async (/** @type {string} */ pageId) => {
      let page = tabs.get(pageId);
      if (page && !page.isClosed())
        return { evaluate: page.evaluate.bind(page), close: async () => {} };
      page = await browser.newPage();
      await page.goto(new URL(`page.html?p=${pageId}&capture&lang=en`, site.url).href);
      await page.waitForFunction('window.__lab.ready === true', { timeout: 120_000 });
      tabs.set(pageId, page);
      return { evaluate: page.evaluate.bind(page), close: async () => {} };
    };
    const perMinute = [];
    let graded = 0;
    for (let r = 0; r < rounds; r++) {
      const t0 = performance.now();
      const rows = await gradeFiles({ files, root: dir, open, timeoutMs: 120_000 });
      const s = (performance.now() - t0) / 1000;
      graded = rows.filter((x) => x.verdict === 'pass' || x.verdict === 'fail').length;
      perMinute.push((60 * files.length) / s);
    }
    const warm = perMinute.slice(1).sort((a, b) => a - b);
    const median = warm[warm.length >> 1];
    report(
      `npm run grade: ${n} submissions of ${exercises.length} exercises, ${rounds} rounds`,
      {
        'graded (pass or fail)': `${graded} of ${files.length}`,
        'round 1 (tabs opened), a minute': perMinute[0],
        'rounds 2+, a minute': warm.map((x) => x.toFixed(0)).join(', '),
        'warm median, a minute': median,
        'warm spread (max - min)': warm[warm.length - 1] - warm[0],
      },
      [
        ['>= 60 submissions a minute, cold (round 1)', perMinute[0] >= 60],
        ['>= 60 submissions a minute, warm median', median >= 60],
      ],
    );
  } finally {
    rmSync(dir, { recursive: true, force: true });
    await browser.close();
    removeProfile(args);
    await site.close();
  }
}
