/**
 * An exercise's page as a student uses it: the index lists the exercises in the lecture's order,
 * the teaching page links its exercise and the exercise links back; "Check" shows a verdict and a
 * row a check with its heat map; the text and the last result survive a reload; "Start again" puts
 * the starter back; a text that does not compile is said, the picture and the text are kept.
 */
import { readFileSync } from 'node:fs';
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { exercises, exercisePageId } from '../../src/exercises/catalog.js';

const FILE = 'exercises/attenuation/student.frag';

/** The page ready, and its editor opened as a student does (the exercise's own button). */
async function withEditor(/** @type {import('puppeteer-core').Page} */ page) {
  await page.waitForFunction('window.__lab.ready');
  await page.click('button[data-testid="open-editor"]');
  await page.waitForFunction('window.__lab.editor');
}
const textOf = (/** @type {string} */ f) =>
  readFileSync(new URL(`../../shaders/${f}`, import.meta.url), 'utf8');

describe('the exercises in the course', () => {
  it('the index lists them in order; a teaching page links its exercise, which links back', async () => {
    const { page, errors } = await openPage('?lang=en', { waitReady: false });
    try {
      await page.waitForSelector('ol.exercises li');
      const items = await page.$$eval('ol.exercises li', (lis) =>
        lis.map((li) => [
          li.getAttribute('data-page'),
          li.querySelector('a')?.getAttribute('href'),
        ]),
      );
      expect(items).toEqual(
        exercises.map((e) => [exercisePageId(e.id), `page.html?p=${exercisePageId(e.id)}`]),
      );
      await page.goto(new URL('page.html?p=blinn-phong&capture&lang=en', page.url()).href);
      await page.waitForFunction('window.__lab.ready');
      const links = await page.$$eval('[data-testid="exercise-link"] a', (as) =>
        as.map((a) => a.getAttribute('href')),
      );
      expect(links).toContain('page.html?p=exercise-attenuation');
      await page.goto(new URL('page.html?p=exercise-attenuation&capture&lang=en', page.url()).href);
      await page.waitForFunction('window.__lab.ready');
      expect(await page.$eval('.exercise-slide a', (a) => a.getAttribute('href'))).toBe(
        'page.html?p=blinn-phong',
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('an exercise page', () => {
  it('checks, keeps the text and the result over a reload, and starts again', async () => {
    const { page, errors } = await openPage(`page.html?p=exercise-attenuation&lang=en`);
    try {
      await page.evaluate(() => localStorage.clear());
      await page.reload();
      await withEditor(page);
      expect(await page.$eval('[data-testid="verdict"]', (e) => e.textContent)).toMatch(
        /Not checked yet/,
      );
      // The student writes the solution (as if typed) and checks.
      const solution = textOf('exercises/attenuation/solution.frag');
      await page.evaluate(
        (f, t) => {
          window.__lab.editor.setText(f, t);
          window.__lab.editor.flush();
        },
        FILE,
        solution,
      );
      await page.click('button[data-testid="check"]');
      await page.waitForSelector('tr[data-check]');
      const after = await page.evaluate(() => ({
        verdict: document.querySelector('[data-testid="verdict"]')?.textContent,
        rows: document.querySelectorAll('tr[data-check][data-pass="true"]').length,
        heat: document.querySelectorAll('tr[data-check] canvas.heat').length,
      }));
      const n = /** @type {any} */ (exercises.find((e) => e.id === 'attenuation')).checks.length;
      expect(after).toEqual({
        verdict: expect.stringMatching(/^Correct: 6 of 6/),
        rows: n,
        heat: n,
      });
      // A reload: the text is the student's, the result the stored one (no heat maps kept).
      await page.reload();
      await withEditor(page);
      await page.evaluate((f) => window.__lab.editor.showFile(f), FILE);
      expect(await page.evaluate(() => window.__lab.editor.text)).toBe(solution);
      expect(await page.$eval('[data-testid="verdict"]', (e) => e.textContent)).toMatch(
        /^Correct: .*\(stored result\)/,
      );
      expect(await page.$$eval('tr[data-check][data-pass="true"]', (r) => r.length)).toBe(n);
      // Start again: the starter's text, nothing checked, and so after another reload.
      await page.click('button[data-testid="start-again"]');
      expect(await page.evaluate(() => window.__lab.editor.text)).toBe(textOf(FILE));
      expect(await page.$eval('[data-testid="verdict"]', (e) => e.textContent)).toMatch(
        /Not checked yet/,
      );
      await page.reload();
      await withEditor(page);
      await page.evaluate((f) => window.__lab.editor.showFile(f), FILE);
      expect(await page.evaluate(() => window.__lab.editor.text)).toBe(textOf(FILE));
      expect(await page.$eval('[data-testid="verdict"]', (e) => e.textContent)).toMatch(
        /Not checked yet/,
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('a text that does not compile is said where the student looks; the text stays', async () => {
    const { page, errors } = await openPage(`page.html?p=exercise-attenuation&lang=en`);
    try {
      await withEditor(page);
      const frames = await page.evaluate(() => window.__lab.frames);
      const broken = textOf(FILE).replace('return 1.0; // TODO', 'return 1.0 +; // TODO');
      await page.evaluate(
        (f, t) => {
          window.__lab.editor.setText(f, t);
          window.__lab.editor.flush();
        },
        FILE,
        broken,
      );
      await page.click('button[data-testid="check"]');
      const verdict = await page.$eval('[data-testid="verdict"]', (e) => e.textContent);
      expect(verdict).toMatch(
        /^Does not compile: exercises\/attenuation\/student\.frag:\d+: error/,
      );
      expect(await page.evaluate(() => window.__lab.editor.text)).toBe(broken);
      // The page still draws (the last program that compiled), with no error of its own.
      await page.evaluate(() => window.__lab.update(() => {}));
      expect(await page.evaluate(() => window.__lab.frames)).toBeGreaterThan(frames);
      expect(await page.evaluate(() => window.__lab.error)).toBeNull();
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
