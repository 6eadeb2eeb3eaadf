/**
 * Grading a list of submission files in a browser (Node; the CLI is grade.js): each file read and
 * checked (src/exercises/submission.js), then graded by the exercise's own page, the same code as
 * the student's "Check" (window.__lab.view.grade), one tab an exercise, kept for the next
 * submission of that exercise. A submission that does not answer within the time is a row that
 * says so, its tab is dropped and the run goes on; so is one that is refused.
 */
import { readFileSync, statSync, readdirSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { parseSubmission, MAX_SUBMISSION_BYTES } from '../exercises/submission.js';
import { exerciseOf, exercisePageId } from '../exercises/catalog.js';
import { gradedRow, ungradedRow } from '../exercises/report.js';

/**
 * The submission files under `paths` (files as they are, folders searched for *.json), absolute.
 * @param {string[]} paths
 */
export function submissionFiles(paths) {
  /** @type {string[]} */
  const out = [];
  const walk = (/** @type {string} */ dir) => {
    for (const e of readdirSync(dir, { withFileTypes: true }).sort((a, b) =>
      a.name < b.name ? -1 : 1,
    )) {
      const p = join(dir, e.name);
      if (e.isDirectory()) walk(p);
      else if (e.isFile() && e.name.endsWith('.json')) out.push(p);
    }
  };
  for (const p of paths) {
    const abs = resolve(p);
    if (statSync(abs).isDirectory()) walk(abs);
    else out.push(abs);
  }
  return [...new Set(out)];
}

/**
 * @typedef {{ evaluate: (fn: any, ...args: any[]) => Promise<any>, close: () => Promise<void> }} GradingPage
 * @param {{ files: string[], root: string, open: (pageId: string) => Promise<GradingPage>,
 *   timeoutMs: number, progress?: (row: import('../exercises/report.js').Row) => void }} opts
 *   open: a tab on the exercise's page, ready (window.__lab.ready)
 * @returns {Promise<import('../exercises/report.js').Row[]>} one row a file, in the order given
 */
export async function gradeFiles({ files, root, open, timeoutMs, progress }) {
  /** Tabs by exercise, open while they answer. @type {Map<string, Promise<GradingPage>>} */
  const tabs = new Map();
  const rows = [];
  for (const file of files) {
    const rel = relative(root, file) || file;
    const row = await gradeOne(file, rel);
    progress?.(row);
    rows.push(row);
  }
  for (const t of tabs.values()) await closeSoon(t);
  return rows;

  /** @param {string} file @param {string} rel */
  async function gradeOne(file, rel) {
    let text;
    try {
      // Too large is known from the size: such a file is not read whole.
      const size = statSync(file).size;
      if (size > MAX_SUBMISSION_BYTES)
        return ungradedRow(
          rel,
          'refused',
          `too large: ${size} bytes, a submission has at most ${MAX_SUBMISSION_BYTES}`,
        );
      text = readFileSync(file, 'utf8');
    } catch (e) {
      return ungradedRow(rel, 'refused', `unreadable: ${/** @type {Error} */ (e).message}`);
    }
    const parsed = parseSubmission(text, exerciseOf);
    if (parsed.ok === false)
      return ungradedRow(rel, 'refused', `${parsed.reason}: ${parsed.message.en}`);
    const s = parsed.submission;
    const known = {
      student: s.student,
      exercise: s.exercise,
      site: s.site,
      claimed: typeof s.result?.score === 'number' ? s.result.score : null,
    };
    let tab = tabs.get(s.exercise);
    if (!tab) {
      tab = open(exercisePageId(s.exercise));
      tabs.set(s.exercise, tab);
    }
    /** @type {ReturnType<typeof setTimeout>|undefined} */
    let timer;
    try {
      const page = await tab;
      const result = await Promise.race([
        page.evaluate(
          (/** @type {Record<string, string>} */ t) =>
            /** @type {any} */ (window).__lab.view.grade(t),
          s.texts,
        ),
        new Promise((_, reject) => {
          timer = setTimeout(() => reject(new Timeout()), timeoutMs);
        }),
      ]);
      return gradedRow(rel, s, result);
    } catch (e) {
      // The tab may be stuck in that shader: the next submission of this exercise gets a new one.
      tabs.delete(s.exercise);
      void closeSoon(tab);
      if (e instanceof Timeout)
        return ungradedRow(rel, 'timed out', `no result within ${timeoutMs / 1000} s`, known);
      return ungradedRow(
        rel,
        'refused',
        `the page failed: ${/** @type {Error} */ (e).message}`,
        known,
      );
    } finally {
      clearTimeout(timer);
    }
  }
}

class Timeout extends Error {}

/** Close a tab without waiting long for one that is stuck. @param {Promise<GradingPage>} tab */
async function closeSoon(tab) {
  try {
    const page = await Promise.race([tab, new Promise((r) => setTimeout(() => r(null), 2000))]);
    if (page)
      await Promise.race([
        /** @type {GradingPage} */ (page).close().catch(() => {}),
        new Promise((r) => setTimeout(r, 2000)),
      ]);
  } catch {
    /* a tab that never opened: nothing to close */
  }
}
