/**
 * The lecturer's grader (src/tools/gradeRun.js, the code behind `npm run grade`):
 * - a folder of fixture submissions (right, wrong, broken, oversized, endless loop, foreign
 *   exercise, tampered result, not JSON) gives exactly the rows the fixtures expect
 *   (tests/fixtures/submissions/expected.csv: each check's pass or fail, the verdict, the score,
 *   the mistake named, the reason's first words);
 * - a submission that never answers is a row that says so, and the run goes on;
 * - the page's "Check" and the grader agree on the same submission, exported by the page.
 */
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { gradeFiles, submissionFiles } from '../../src/tools/gradeRun.js';
import { toCsv, parseCsv, HEADER } from '../../src/exercises/report.js';

const FIXTURES = new URL('../fixtures/submissions/', import.meta.url).pathname;

/** A tab on an exercise's page, as the grader opens one. @param {string} pageId */
async function open(pageId) {
  const { page, errors } = await openPage(`page.html?p=${pageId}&capture&lang=en`);
  if (errors.length) throw new Error(errors.join('\n'));
  return page;
}

/** A CSV's rows with each check's cell cut to pass/fail (the shares differ by renderer). @param {string} csv */
function essential(csv) {
  const { header, records } = parseCsv(csv);
  return records.map((r) =>
    Object.fromEntries(
      header
        .map((h, i) => [h, r[i]])
        .filter(([h]) => h !== 'site')
        .map(([h, v]) => [
          h,
          /^check\d$/.test(h)
            ? v.split(' ')[0]
            : h === 'reason'
              ? v.split(' ').slice(0, 3).join(' ')
              : v,
        ]),
    ),
  );
}

describe('npm run grade', () => {
  it('grades the fixture folder into exactly the rows expected', async () => {
    const files = submissionFiles([FIXTURES]);
    const rows = await gradeFiles({ files, root: FIXTURES, open, timeoutMs: 120_000 });
    const csv = toCsv(rows);
    expect(parseCsv(csv).header).toEqual(HEADER);
    const expected = readFileSync(join(FIXTURES, 'expected.csv'), 'utf8');
    expect(essential(csv)).toEqual(essential(expected));
    // Every row names its file, and the tampered one says the claim was not believed.
    expect(rows.map((r) => r.file)).toEqual(
      readdirSync(FIXTURES)
        .filter((f) => f.endsWith('.json'))
        .sort(),
    );
    const tampered = rows.find((r) => r.file === 'fabio-tampered.json');
    expect(tampered?.claimed).toBe(100);
    expect(tampered?.reason).toMatch(/claimed 100; graded again: \d+/);
  });

  it('a submission that never answers is a row that says so, and the run goes on', async () => {
    // The tab of the first exercise never answers (a GPU stuck in a shader); the other exercise's
    // submission is graded all the same.
    const files = submissionFiles([
      join(FIXTURES, 'ana-right.json'),
      join(FIXTURES, 'igor-right.json'),
    ]);
    let stuck = 0;
    const rows = await gradeFiles({
      files,
      root: FIXTURES,
      // Long enough for a real grading on a loaded machine; the stuck tab waits it out.
      timeoutMs: 20_000,
      open: async (pageId) => {
        const page = await open(pageId);
        if (pageId !== 'exercise-blinn-phong') return page;
        stuck++;
        return {
          evaluate: () => new Promise(() => {}),
          close: () => page.close(),
        };
      },
    });
    expect(stuck).toBe(1);
    expect(rows.map((r) => [r.file, r.verdict])).toEqual([
      ['ana-right.json', 'timed out'],
      ['igor-right.json', 'pass'],
    ]);
    expect(rows[0].reason).toBe('no result within 20 s');
    expect(rows[0].student).toBe('Ana Souza');
  });

  it("the page's Check and the grader agree on the submission the page exports", async () => {
    const downloads = mkdtempSync(join(tmpdir(), 'shading-lab-submission-'));
    const { page, errors } = await openPage('page.html?p=exercise-attenuation&lang=en');
    try {
      const session = await page.createCDPSession();
      await session.send('Browser.setDownloadBehavior', {
        behavior: 'allow',
        downloadPath: downloads,
        browserContextId: page.browserContext().id,
      });
      // The student writes a text (a known mistake's, as if typed), names themself and checks.
      await page.waitForFunction('window.__lab.ready');
      await page.click('button[data-testid="open-editor"]');
      await page.waitForFunction('window.__lab.editor');
      const text = readFileSync(
        new URL('../../shaders/exercises/attenuation/mistake-linear.frag', import.meta.url),
        'utf8',
      );
      await page.evaluate((t) => {
        window.__lab.editor.setText('exercises/attenuation/student.frag', t);
        window.__lab.editor.flush();
      }, text);
      await page.type('input[data-testid="student"]', 'Júlia Castro');
      await page.click('button[data-testid="check"]');
      await page.waitForSelector('table[data-testid="results"] tr[data-check]');
      const shown = await page.evaluate(() => ({
        verdict: document.querySelector('[data-testid="verdict"]')?.textContent,
        mistake: document.querySelector('[data-testid="mistake"]')?.getAttribute('data-mistake'),
        checks: [...document.querySelectorAll('tr[data-check]')].map(
          (tr) => tr.getAttribute('data-pass') === 'true',
        ),
      }));
      expect(shown.mistake).toBe('linear-quadratic');
      await page.click('button[data-testid="export"]');
      const deadline = Date.now() + 30_000;
      let file = '';
      while (!file && Date.now() < deadline) {
        file = readdirSync(downloads).find((f) => f.endsWith('.json')) ?? '';
        if (!file) await new Promise((r) => setTimeout(r, 100));
      }
      expect(file).toMatch(/^attenuation--Julia-Castro--\d{4}-\d\d-\d\d\.json$/);
      const exported = JSON.parse(readFileSync(join(downloads, file), 'utf8'));
      expect(exported.texts['exercises/attenuation/student.frag']).toBe(text);
      // The grader, on its own tab, grades the file again: the same verdict check for check.
      const [row] = await gradeFiles({
        files: [join(downloads, file)],
        root: downloads,
        open,
        timeoutMs: 120_000,
      });
      expect(row.student).toBe('Júlia Castro');
      expect(row.mistake).toBe('linear-quadratic');
      expect(row.checks.map((c) => c.pass)).toEqual(shown.checks);
      expect(row.score).toBe(exported.result.score);
      expect(row.checks).toEqual(
        exported.result.checks.map((/** @type {any} */ c) => ({
          id: c.id,
          pass: c.pass,
          share: c.share,
          nonFinite: c.nonFinite,
          maxError: c.maxError,
          capped: c.capped,
        })),
      );
      expect(row.reason).toBe('');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
      rmSync(downloads, { recursive: true, force: true });
    }
  });
});
