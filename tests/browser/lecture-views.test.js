/**
 * Views that must agree, read from the canvas: the shading-process page's CPU vertex colours
 * against the vertex shader's, and the lecture-shaders page's slide-like correction against the
 * site's robust shaders (and unlike the printed one). The render scale makes the canvas split
 * into views of equal width, so the views' projections are the same.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';

/**
 * The view at column c, row r of a cols x rows grid, as rows of RGB bytes.
 * @param {import('pngjs').PNG} png @param {number} cols @param {number} rows
 */
function views(png, cols, rows) {
  const w = Math.floor(png.width / cols);
  const h = Math.floor(png.height / rows);
  return {
    w,
    h,
    /** @param {number} c @param {number} r @param {number} x @param {number} y @param {number} k */
    at: (c, r, x, y, k) => png.data[((r * h + y) * png.width + c * w + x) * 4 + k],
  };
}

/**
 * How two views differ: the largest channel difference, the share of pixels off by more than
 * `tol` levels, and the mean difference.
 * @param {ReturnType<typeof views>} v @param {[number, number]} a @param {[number, number]} b
 */
function compare(v, a, b, tol = 1) {
  let max = 0;
  let off = 0;
  let sum = 0;
  for (let y = 0; y < v.h; y++)
    for (let x = 0; x < v.w; x++) {
      let d = 0;
      for (let k = 0; k < 3; k++)
        d = Math.max(d, Math.abs(v.at(a[0], a[1], x, y, k) - v.at(b[0], b[1], x, y, k)));
      max = Math.max(max, d);
      sum += d;
      if (d > tol) off++;
    }
  return { max, off: off / (v.w * v.h), mean: sum / (v.w * v.h) };
}

describe("slide 'Processo de tonalização'", () => {
  for (const query of ['', '&viewer=local&normals=vertex&segments=20']) {
    it(`colours sent as attributes equal the vertex shader's (${query || 'default'})`, async () => {
      const { page, errors } = await openPage(
        `page.html?p=shading-process&capture&scale=0.75${query}`,
      );
      try {
        const png = await captureCanvas(page);
        expect(png.width % 3).toBe(0);
        const v = views(png, 3, 1);
        const cpuGpu = compare(v, [0, 0], [1, 0]);
        expect(cpuGpu.max, JSON.stringify(cpuGpu)).toBeLessThanOrEqual(1);
        // The sphere is there (not two empty views agreeing).
        const banded = compare(v, [1, 0], [2, 0]);
        expect(banded.mean).toBeGreaterThan(1);
        // The banded view holds only the band levels: (bands + 1) a channel.
        const levels = new Set();
        for (let y = 0; y < v.h; y++) for (let x = 0; x < v.w; x++) levels.add(v.at(2, 0, x, y, 0));
        expect(levels.size).toBeLessThanOrEqual(11 + 1); // + the background
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }

  it('the normal-vector table: one colour per triangle only for a distant light and viewer', async () => {
    const { page, errors } = await openPage('page.html?p=shading-process&capture&lang=en');
    try {
      const cells = await page.$$eval('[data-testid="spread"] td[data-max]', (tds) =>
        tds.map((td) => ({
          w: td.getAttribute('data-w'),
          local: td.getAttribute('data-local'),
          specular: td.getAttribute('data-specular'),
          max: Number(td.getAttribute('data-max')),
          text: td.textContent,
        })),
      );
      expect(cells).toHaveLength(8);
      for (const c of cells) {
        const identical = c.w === '0' && (c.local === 'false' || c.specular === 'false');
        if (identical) expect(c.text).toBe('0: identical');
        else expect(c.max, JSON.stringify(c)).toBeGreaterThan(0.5);
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe("the lecture's shaders, side by side", () => {
  it('prints each listing beside its correction, line against line, changed lines marked', async () => {
    const { page, errors } = await openPage('page.html?p=lecture-shaders&capture&lang=en');
    try {
      const tables = await page.$$eval('table.diff', (ts) =>
        ts.map((t) => ({
          id: t.getAttribute('data-testid'),
          rows: t.querySelectorAll('tbody tr').length,
          changed: [...t.querySelectorAll('tbody tr.changed')].map(
            (r) => r.querySelector('td.old')?.textContent?.trim() ?? '',
          ),
          marks: t.querySelectorAll('tbody tr.changed td.mark').length,
        })),
      );
      expect(tables.map((t) => t.id)).toEqual([
        'diff-lecture/printed-gouraud.vert',
        'diff-lecture/printed-gouraud.frag',
        'diff-lecture/printed-phong.vert',
        'diff-lecture/printed-phong.frag',
      ]);
      const [gv, gf, pv] = tables;
      expect(gv.changed).toContain('Vec4 diffuse = Kd * DiffuseProduct;');
      expect(gv.changed).toContain('vec3 L = normalize( pos - light );');
      expect(gf.changed).toEqual(['precision mediump float;']);
      expect(pv.changed).toContain('};');
      for (const t of tables) expect(t.marks).toBe(t.changed.length);
      // Nothing scrolls the page sideways: the tables scroll inside their boxes.
      const overflow = await page.evaluate(
        () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
      );
      expect(overflow).toBeLessThanOrEqual(0);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('draws the slide-like correction as the robust shaders do, and unlike the printed one', async () => {
    const { page, errors } = await openPage('page.html?p=lecture-shaders&capture&scale=0.75');
    try {
      const png = await captureCanvas(page);
      const v = views(png, 3, 2);
      for (const r of [0, 1]) {
        const same = compare(v, [1, r], [2, r]);
        expect(same.max, `row ${r}: ${JSON.stringify(same)}`).toBeLessThanOrEqual(2);
        const slips = compare(v, [0, r], [1, r]);
        expect(slips.mean, `row ${r}`).toBeGreaterThan(10);
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
