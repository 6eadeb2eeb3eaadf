/**
 * The exercises grade themselves (src/exercises/): on each exercise's page, graded through the
 * page's own grading (the one the "Check" button and npm run grade call):
 * - the site's solution passes every check, and so does each correct solution written differently
 *   (the tolerance is measured by them: their largest error is printed);
 * - each known mistake fails and is named; the starter compiles and fails;
 * - some checks are hidden, and a mistake that passes every shown check still fails on one;
 * - a text that does not compile is said with its line; an endless loop finishes (loop guard).
 */
import { readFileSync } from 'node:fs';
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { openPage } from '../support/pages.js';
import { exercises, exercisePageId } from '../../src/exercises/catalog.js';
import { variantTexts } from '../support/exercises.js';

const textOf = (/** @type {string} */ f) =>
  readFileSync(new URL(`../../shaders/${f}`, import.meta.url), 'utf8');

describe.concurrent.each(exercises)('exercise $id', (ex) => {
  /** @type {import('puppeteer-core').Page} */
  let page;
  /** @type {string[]} */
  let errors;
  beforeAll(async () => {
    ({ page, errors } = await openPage(`page.html?p=${exercisePageId(ex.id)}&capture&lang=en`));
  });
  afterAll(() => page?.close());
  /** @param {Record<string, string>} texts */
  const grade = (texts) => page.evaluate((t) => window.__lab.view.grade(t), texts);
  const starter = () => Object.fromEntries(ex.files.map((f) => [f, textOf(f)]));

  it('the solution and the correct variants pass; their largest error is the tolerance’s measure', async () => {
    const solution = await grade(variantTexts(ex, {}, ex.solution, textOf));
    expect(solution.compiled, solution.diagnostics.join('\n')).toBe(true);
    expect(solution.checks.map((/** @type {any} */ c) => c.maxError)).toEqual(
      ex.checks.map(() => 0),
    );
    expect(solution.pass).toBe(true);
    expect(solution.score).toBe(100);
    for (const alt of ex.alternatives) {
      const r = await grade(variantTexts(ex, alt, ex.solution, textOf));
      const worst = Math.max(...r.checks.map((/** @type {any} */ c) => c.maxError));
      const share = Math.max(...r.checks.map((/** @type {any} */ c) => c.share));
      console.log(
        `${ex.id} ${alt.id}: largest error ${worst.toFixed(2)} levels, ${(100 * share).toFixed(3)} % of pixels off`,
      );
      expect(r.pass, `${alt.id} (${alt.note}) fails: ${JSON.stringify(r.checks)}`).toBe(true);
    }
    expect(errors).toEqual([]);
  });

  it('every known mistake fails and is named; the starter compiles and fails', async () => {
    const s = await grade(starter());
    expect(s.compiled, s.diagnostics.join('\n')).toBe(true);
    expect(s.pass).toBe(false);
    for (const m of ex.mistakes) {
      const r = await grade(variantTexts(ex, m, ex.student, textOf));
      expect(r.compiled, `${m.id}: ${r.diagnostics.join('\n')}`).toBe(true);
      expect(r.pass, `${m.id} passes`).toBe(false);
      expect(r.mistake?.id, `${m.id} not named (${r.where?.en})`).toBe(m.id);
      const failing = r.checks.filter((/** @type {any} */ c) => !c.pass);
      const least = Math.min(...failing.map((/** @type {any} */ c) => c.share));
      console.log(
        `${ex.id} mistake ${m.id}: fails ${failing.length} of ${r.checks.length} checks, the least with ${(100 * least).toFixed(2)} % of pixels off`,
      );
    }
    expect(errors).toEqual([]);
  });

  it('some checks are hidden; a broken text is said in its own lines; an endless loop ends', async () => {
    expect(ex.checks.some((c) => !c.shown)).toBe(true);
    expect(ex.checks.some((c) => c.shown)).toBe(true);
    const file = ex.files[ex.files.length - 1];
    const broken = {
      ...starter(),
      [file]: textOf(file).replace(/void main\s*\(\s*\)/, 'void main() { undefinedThing;'),
    };
    const b = await grade(broken);
    expect(b.compiled).toBe(false);
    expect(b.diagnostics.join('\n')).toMatch(
      new RegExp(`${file.replace(/[./]/g, '\\$&')}:\\d+: error`),
    );
    // A loop that never ends by itself: the guard caps it, the grading comes back, and fails.
    const endless = {
      ...starter(),
      [file]: textOf(file).replace(
        /void main\s*\(\s*\)\s*\{/,
        'void main() {\n  for (int i = 1; i > 0; i++) { }',
      ),
    };
    const e = await grade(endless);
    expect(e.compiled, e.diagnostics.join('\n')).toBe(true);
    expect(e.checks.length).toBe(ex.checks.length);
    // Stopped by the guard at every pixel the shader ran: each check fails and says so.
    expect(e.capped).toBeGreaterThan(0);
    expect(e.checks.every((/** @type {any} */ c) => !c.pass && c.capped > 0)).toBe(true);
    // The same loop in the solution: capped too, so even a right picture does not pass.
    const capped = await grade({
      ...variantTexts(ex, {}, ex.solution, textOf),
      [file]: textOf(
        file === ex.student.vertex ? ex.solution.vertex : ex.solution.fragment,
      ).replace(/void main\s*\(\s*\)\s*\{/, 'void main() {\n  for (int i = 1; i > 0; i++) { }'),
    });
    expect(capped.pass).toBe(false);
    expect(capped.capped).toBeGreaterThan(0);
    expect(errors).toEqual([]);
  });
});

describe('a shader tuned to the visible checks', () => {
  it('the unguarded attenuation passes every shown check and fails a hidden one, with NaN counted', async () => {
    const ex = /** @type {import('../../src/exercises/catalog.js').Exercise} */ (
      exercises.find((e) => e.id === 'attenuation')
    );
    const { page, errors } = await openPage(`page.html?p=${exercisePageId(ex.id)}&capture&lang=en`);
    try {
      const m = /** @type {any} */ (ex.mistakes.find((x) => x.id === 'unguarded'));
      const r = await page.evaluate(
        (t) => window.__lab.view.grade(t),
        variantTexts(ex, m, ex.student, textOf),
      );
      const shown = r.checks.filter((/** @type {any} */ c) => c.shown);
      const hidden = r.checks.filter((/** @type {any} */ c) => !c.shown);
      expect(shown.every((/** @type {any} */ c) => c.pass)).toBe(true);
      expect(hidden.some((/** @type {any} */ c) => !c.pass && c.nonFinite > 0)).toBe(true);
      expect(r.mistake?.id).toBe('unguarded');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
