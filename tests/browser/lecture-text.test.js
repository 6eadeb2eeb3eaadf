/**
 * The lecture text in the page (src/tools/lectureText.js, src/app/ui/lecture.js), on every page
 * and exercise whose text is Markdown: in both languages its formulas are MathML, every
 * placeholder holds the page's own element (none left unfilled), and a language switch
 * there and back keeps everything the page and the host put in the text column (the measured
 * tables and figures, the default's note, the exercise links).
 */
import { describe, it, expect } from 'vitest';
import { readdirSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { openPage } from '../support/pages.js';

const SRC = join(import.meta.dirname, '../../src');
const withText = (/** @type {string} */ dir) =>
  readdirSync(join(SRC, dir)).filter((d) => existsSync(join(SRC, dir, d, 'text.pt.md')));
const PAGES = [...withText('pages'), ...withText('exercises/list').map((id) => `exercise-${id}`)];

/** What the text column holds: its elements' tags and classes, in order, and its formulas. */
const column = () => {
  const text = /** @type {HTMLElement} */ (document.querySelector('.text'));
  return {
    shape: [...text.querySelectorAll('*')]
      .filter((e) => !e.closest('math'))
      .map(
        (e) =>
          `${e.tagName}${e.className && typeof e.className === 'string' ? `.${e.className}` : ''}`,
      )
      .filter((s) => /^(TABLE|CANVAS|P\.|DIV\.|A|H3|SPAN\.)/.test(s)),
    links: [...text.querySelectorAll('a')].map((a) => a.getAttribute('href')),
    maths: text.querySelectorAll('math').length,
    left: text.querySelectorAll('[data-slot]').length,
    dollars: /\$[^$\s][^$]*\$/.test(text.textContent ?? ''),
  };
};

/**
 * The column once it stops changing (plots load lazily, measurements arrive after the first
 * frame): its plots drawn, and two looks 250 ms apart that agree. @param {import('puppeteer-core').Page} page
 */
async function settledColumn(page) {
  // A plot's chart is drawn when its measurement has come in.
  await page.waitForFunction(
    () => [...document.querySelectorAll('.text .plot')].every((p) => p.querySelector('.uplot')),
    { timeout: 60_000 },
  );
  let last = JSON.stringify(await page.evaluate(column));
  for (let i = 0; i < 60; i++) {
    await new Promise((r) => setTimeout(r, 250));
    const now = JSON.stringify(await page.evaluate(column));
    if (now === last) return JSON.parse(now);
    last = now;
  }
  throw new Error('the text column kept changing for 15 s');
}

describe('the lecture text', () => {
  it('is Markdown on these pages', () => {
    expect(PAGES.length).toBeGreaterThanOrEqual(10);
  });

  for (const id of PAGES)
    it(`${id}: formulas typeset, placeholders filled, kept across a language switch`, async () => {
      const { page, errors } = await openPage(`page.html?p=${id}&lang=en`);
      try {
        const en = await settledColumn(page);
        expect(en.left, 'placeholders left in the text').toBe(0);
        expect(en.dollars, 'TeX left between dollars').toBe(false);
        await page.click('button[data-testid="lang"]');
        expect(await page.$eval('html', (h) => h.lang)).toBe('pt-BR');
        const pt = await page.evaluate(column);
        await page.click('button[data-testid="lang"]');
        const back = await settledColumn(page);
        expect(pt.maths, 'the same formulas in Portuguese').toBe(en.maths);
        expect(pt.left).toBe(0);
        expect(pt.links, 'the links in Portuguese').toEqual(en.links);
        expect(back, 'the column after a switch there and back').toEqual(en);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });

  it('on a phone a displayed formula scrolls inside its box: the page never scrolls sideways', async () => {
    for (const id of [
      'blinn-phong',
      'exercise-blinn-phong',
      'exercise-texture-seam',
      'parametric',
    ]) {
      const { page, errors } = await openPage(`page.html?p=${id}&lang=en`, {
        width: 390,
        height: 844,
      });
      try {
        // With the editor open too (the column under the code, the picture sticky above).
        await page.click('[data-testid=edit]');
        await page.waitForSelector('[data-testid=editor] .cm-content');
        const seen = await page.evaluate(() => ({
          blocks: document.querySelectorAll('.text .math-block').length,
          width: document.documentElement.scrollWidth,
        }));
        expect(seen.blocks, id).toBeGreaterThan(0);
        expect(seen.width, id).toBe(390);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    }
  });
});
