/**
 * The compare page as a person sees it (issue 35): flat drawn as flat is (the model per vertex on
 * the mesh of face normals, in the compare page and in the lab), the table's numbers one line
 * each beside the picture and nothing cut on a phone, and the heat map's colour scale over its
 * view in both languages and themes. Behaviour only: no assertion on a time.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';

const NBSP = '\u00a0';

/** The report's meshes with unshared vertices (three a triangle: face normals). */
async function faceNormalMeshes(/** @type {import('puppeteer-core').Page} */ page) {
  const report = await page.evaluate(() => window.__lab.sceneReport());
  return report.meshes.filter(
    (/** @type {any} */ m) => !m.lines && m.vertices === 3 * m.primitives,
  );
}

describe('flat shading is drawn as flat is', () => {
  it('compare: the mesh of face normals, by the per-vertex program only', async () => {
    const { page, errors } = await openPage('page.html?p=compare&capture&level=3&lang=en');
    try {
      await page.evaluate(() => window.__lab.view.measure());
      const flat = await faceNormalMeshes(page);
      expect(flat.map((/** @type {any} */ m) => m.label)).toEqual(['teapot (face normals)']);
      expect(flat[0].programs.length).toBeGreaterThan(0);
      for (const key of flat[0].programs) expect(key).toMatch(/\bPER_VERTEX\b/);
      // And the note says what flat lights: three vertices a triangle, none shared.
      const note = await page.$eval(
        '[data-testid=measurements] tr:last-child',
        (e) => e.textContent ?? '',
      );
      expect(note).toContain(
        `shares none of them: ${flat[0].vertices.toLocaleString('en-US')} vertices lit`,
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('lab: flat at a level is the per-vertex program on the mesh of face normals', async () => {
    const { page, errors } = await openPage('page.html?p=lab&capture&lang=en&shading=flat&level=8');
    try {
      const flat = await faceNormalMeshes(page);
      expect(flat).toHaveLength(1);
      expect(flat[0].primitives).toBe(8 * 4 * 2 - 2 * 8);
      for (const key of flat[0].programs) expect(key).toMatch(/\bPER_VERTEX\b/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

/** The table and the legend as laid out now. */
const LAYOUT = () => {
  const lines = (/** @type {Element} */ e) => {
    const r = document.createRange();
    r.selectNodeContents(e);
    return new Set([...r.getClientRects()].map((q) => Math.round(q.bottom))).size;
  };
  const table = /** @type {HTMLElement} */ (document.querySelector('[data-testid=measurements]'));
  const note = /** @type {HTMLElement} */ (table.querySelector('tr:last-child td'));
  const box = /** @type {HTMLElement} */ (document.querySelector('[data-testid=difference-scale]'));
  const canvas = /** @type {HTMLElement} */ (document.querySelector('canvas[data-testid=canvas]'));
  const b = box.getBoundingClientRect();
  const c = canvas.getBoundingClientRect();
  return {
    // Nothing cut: the table is not wider than its box (nothing to scroll to), its note within it.
    tableFits: table.scrollWidth <= table.clientWidth,
    noteInside: note.getBoundingClientRect().right <= table.getBoundingClientRect().right + 0.5,
    pageFits: document.documentElement.scrollWidth <= innerWidth,
    split: [...table.querySelectorAll('tr[data-mode] td')]
      .filter((td) => lines(td) > 1)
      .map((td) => td.textContent),
    // The legend: over the bottom half of the difference view (the canvas's bottom right).
    legendInView:
      b.left >= c.left + c.width / 2 - 1 &&
      b.right <= c.right + 1 &&
      b.top >= c.top + c.height / 2 - 1 &&
      b.bottom <= c.bottom + 1,
    legend: [...box.querySelectorAll('span')]
      .filter((s) => !s.hidden && s.textContent)
      .map((s) => s.textContent),
    legendColour: getComputedStyle(box).color,
  };
};

describe("the compare page's table and colour scale, beside the picture and on a phone", () => {
  it('each number on one line at 1280 × 800, nothing cut at 390 × 844, the scale with its values', async () => {
    const { page, errors } = await openPage('page.html?p=compare&lang=en&scale=0.25', {
      width: 1280,
      height: 800,
      colorScheme: 'light',
    });
    try {
      await page.evaluate(() => window.__lab.view.measure());
      await page.evaluate(() => window.__lab.nextFrame());
      const wide = await page.evaluate(LAYOUT);
      expect(wide).toMatchObject({
        tableFits: true,
        noteInside: true,
        pageFits: true,
        split: [],
        legendInView: true,
        legend: ['levels', '0', '21', '42', `≥${NBSP}64`],
      });
      // The views' own label colours, light on the picture whatever the theme.
      expect(wide.legendColour).toBe('rgb(232, 230, 227)');
      // The scale follows the difference scale, and the language.
      await setControl(page, 'difference scale', 20);
      await page.evaluate(() => window.__lab.nextFrame());
      expect((await page.evaluate(LAYOUT)).legend).toEqual([
        'levels',
        '0',
        '4.2',
        '8.4',
        `≥${NBSP}13`,
      ]);
      await page.click('[data-testid=lang]');
      await page.evaluate(() => window.__lab.nextFrame());
      const pt = await page.evaluate(LAYOUT);
      expect(pt).toMatchObject({ tableFits: true, noteInside: true, pageFits: true, split: [] });
      expect(pt.legend).toEqual(['níveis', '0', '4,2', '8,4', `≥${NBSP}13`]);
      // A phone: the table within the screen (its cells may wrap), the scale within its view.
      await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 1 });
      await page.evaluate(() => window.__lab.nextFrame());
      await page.evaluate(() => window.__lab.nextFrame());
      const phone = await page.evaluate(LAYOUT);
      expect(phone).toMatchObject({
        tableFits: true,
        noteInside: true,
        pageFits: true,
        legendInView: true,
      });
      expect(phone.legend[phone.legend.length - 1]).toBe(`≥${NBSP}13`);
      await page.click('[data-testid=lang]');
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await page.evaluate(LAYOUT)).toMatchObject({
        tableFits: true,
        noteInside: true,
        pageFits: true,
        legendInView: true,
      });
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
