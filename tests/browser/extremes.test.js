/**
 * Extremes within the panels' own ranges, on the GPU (issue 13's extremes suite, the family
 * "closed surfaces"): a closed surface never shows the background through it, at the panel's
 * extreme exponents 0.01 and 20 (where the normals are measured to hold), also when they arrive
 * through a view link, where a value outside the control's range is clamped with a message; and
 * shininess 10⁶, the panel's top, draws with no NaN or infinite pixel.
 */
import { describe, it, expect } from 'vitest';
import { viewLinkOf, openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import { decodeView, encodeView } from '../../src/app/host/viewLink.js';

/**
 * Background pixels in small islands (8-connected components under 0.1 % of the canvas): seen
 * through a crack in the surface. The background around the surface and through the torus's hole
 * is one large component each, whatever the shape of its edge.
 * @param {import('pngjs').PNG} png
 */
function crackPixels(png) {
  const { width: w, height: h, data } = png;
  const isBg = (/** @type {number} */ p) =>
    data[p * 4] === data[0] && data[p * 4 + 1] === data[1] && data[p * 4 + 2] === data[2];
  const seen = new Uint8Array(w * h);
  const stack = [];
  let cracks = 0;
  for (let start = 0; start < w * h; start++) {
    if (seen[start] || !isBg(start)) continue;
    seen[start] = 1;
    stack.push(start);
    let size = 0;
    while (stack.length) {
      const p = /** @type {number} */ (stack.pop());
      size++;
      const x = p % w;
      const y = (p - x) / w;
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) {
          const nx = x + dx;
          const ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const q = ny * w + nx;
          if (!seen[q] && isBg(q)) {
            seen[q] = 1;
            stack.push(q);
          }
        }
    }
    if (size < 0.001 * w * h) cracks += size;
  }
  return cracks;
}

const TOROID = 'page.html?p=parametric&capture&lang=en&surface=supertoroid&resolution=128';

describe('closed surfaces never show the background through them', () => {
  for (const e of ['0.01', '20']) {
    it(`supertoroid e1 = e2 = ${e}, resolution 128`, async () => {
      const { page, errors } = await openPage(`${TOROID}&e1=${e}&e2=${e}`);
      try {
        const png = await captureCanvas(page);
        // The surface is there: a good share of the canvas is not background.
        let covered = 0;
        for (let i = 0; i < png.data.length; i += 4)
          if (png.data[i] !== png.data[0] || png.data[i + 1] !== png.data[1]) covered++;
        expect(covered / (png.width * png.height)).toBeGreaterThan(0.05);
        expect(crackPixels(png)).toBe(0);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }

  it('exponents 0.005 in a view link: clamped to the range with a message, and no crack', async () => {
    const a = await openPage(`${TOROID}&e1=0.01&e2=0.01`);
    const url = await viewLinkOf(a.page);
    await a.page.close();
    const decoded = decodeView(new URL(url).hash);
    if (!decoded.present || !decoded.ok) throw new Error('the page gave no view link');
    const view = decoded.view;
    let edited = 0;
    for (const s of view.panel)
      if (s.value === 0.01) {
        s.value = 0.005;
        edited++;
      }
    expect(edited).toBe(2);
    const link = `${url.slice(url.indexOf('page.html'), url.indexOf('#'))}#${encodeView(view)}`;
    const b = await openPage(link);
    try {
      const status = await b.page.$eval('.stage .status', (e) => e.textContent ?? '');
      expect(status).toMatch(/exponent ε1 = 0.005 is outside \[0.01, 20\]; using 0.01\./);
      expect(status).toMatch(/exponent ε2 = 0.005 is outside \[0.01, 20\]; using 0.01\./);
      expect(await b.page.evaluate(() => window.__lab.view.params.e1)).toBe(0.01);
      expect(crackPixels(await captureCanvas(b.page))).toBe(0);
      expect(b.errors).toEqual([]);
    } finally {
      await b.page.close();
    }
  });

  it('shininess 10⁶ in a view link opens as asked, with no NaN or infinite pixel', async () => {
    const a = await openPage('page.html?p=blinn-phong&capture&lang=en');
    const url = await viewLinkOf(a.page);
    await a.page.close();
    const decoded = decodeView(new URL(url).hash);
    if (!decoded.present || !decoded.ok) throw new Error('the page gave no view link');
    const view = decoded.view;
    const setting = view.panel.find((/** @type {any} */ s) => s.property === 'shininess');
    if (!setting) throw new Error(`no shininess in the view link: ${JSON.stringify(view.panel)}`);
    setting.value = 1e6;
    const link = `${url.slice(url.indexOf('page.html'), url.indexOf('#'))}#${encodeView(view)}`;
    const b = await openPage(link);
    try {
      expect(await b.page.evaluate(() => window.__lab.view.params.material.shininess)).toBe(1e6);
      expect(await b.page.$eval('.stage .status', (e) => e.textContent ?? '')).toBe('');
      expect(await b.page.evaluate(() => window.__lab.nonFinitePixels())).toBe(0);
      expect(b.errors).toEqual([]);
    } finally {
      await b.page.close();
    }
  });
});
