/**
 * The teapot tessellated by the view (geometry/adaptiveTeapot.js, the teapot page's "by the
 * view"): its triangles follow the camera's distance, and its silhouette keeps to the half pixel
 * it promises: every pixel it covers differently from level 64 lies on level 64's own silhouette,
 * where level 10 strays off it. "By the view and the shading" adds the level the interpolated
 * normals need, and says for how many patches no level of the mesh is enough.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';

/** @typedef {import('pngjs').PNG} PNG */
const isBg = (/** @type {PNG} */ img, /** @type {number} */ i) =>
  img.data[i] === img.data[0] && img.data[i + 1] === img.data[1] && img.data[i + 2] === img.data[2];

/** Pixels covered differently from `ref`, and how many of them are off `ref`'s silhouette. */
function strays(/** @type {PNG} */ img, /** @type {PNG} */ ref) {
  const W = ref.width;
  let differ = 0;
  let off = 0;
  for (let y = 1; y < ref.height - 1; y++)
    for (let x = 1; x < W - 1; x++) {
      const i = (y * W + x) * 4;
      if (isBg(img, i) === isBg(ref, i)) continue;
      differ++;
      let bg = false;
      let fg = false;
      for (let dy = -1; dy <= 1; dy++)
        for (let dx = -1; dx <= 1; dx++) {
          if (isBg(ref, ((y + dy) * W + x + dx) * 4)) bg = true;
          else fg = true;
        }
      if (!(bg && fg)) off++;
    }
  return { differ, off };
}

describe('the teapot by the view', () => {
  it('is finer near, coarser far, and its silhouette stays within half a pixel of level 64', async () => {
    /** The teapot page with `query`, the camera zoomed by `zoom`: its picture and its count. */
    const shot = async (/** @type {string} */ query, /** @type {number} */ zoom) => {
      const { page, errors } = await openPage(`page.html?p=teapot&capture&lang=en&${query}`);
      try {
        await page.evaluate((z) => {
          window.__lab.orbit.zoom(z);
          return window.__lab.nextFrame();
        }, zoom);
        await page.evaluate(() => window.__lab.nextFrame());
        const text = await page.$eval('[data-testid=triangles]', (e) => e.textContent ?? '');
        expect(await page.evaluate(() => window.__lab.nonFinitePixels())).toBe(0);
        // The level slider is unused by the view: its field is disabled (lil-gui's disable()).
        const levelOff = await page.evaluate(() => {
          const name = [...document.querySelectorAll('.lil-gui [id]')].find(
            (e) => e.textContent === 'tessellation level',
          );
          const input = document.querySelector(`input[aria-labelledby="${name?.id}"]`);
          if (!input) throw new Error('no tessellation level field');
          return /** @type {HTMLInputElement} */ (input).disabled;
        });
        const img = await captureCanvas(page);
        expect([await page.evaluate(() => window.__lab.error), errors]).toEqual([null, []]);
        return {
          img,
          triangles: Number(text.replace(/[^\d].*$/, '').replace(/,/g, '') || NaN),
          text,
          levelOff,
        };
      } finally {
        await page.close();
      }
    };
    const near = await shot('tessellation=adaptive', 0.5);
    const far = await shot('tessellation=adaptive', 3);
    const uniform = await shot('level=10', 1);
    expect(near.text).toMatch(/by the view: levels (\d+) to (\d+)\)\./);
    const [, lo, hi] = /** @type {RegExpMatchArray} */ (near.text.match(/levels (\d+) to (\d+)/));
    expect(Number(lo)).toBeLessThan(Number(hi));
    expect(near.triangles).toBeGreaterThan(far.triangles);
    expect([near.levelOff, far.levelOff, uniform.levelOff]).toEqual([true, true, false]);
    // Far away, fewer triangles than the page's uniform default.
    expect(far.triangles).toBeLessThan(uniform.triangles);
    // Gouraud's averaged normals need one welded uniform mesh: the page says it stays uniform.
    const averaged = await shot('tessellation=adaptive&normals=averaged&level=12', 1);
    expect(averaged.text).toMatch(
      /^[\d,]+ triangles \(level 12: tessellation by the view takes the patch normals/,
    );
    expect(averaged.levelOff).toBe(false);
    // "By the view and the shading": the levels the interpolated normals need for 1/255 under
    // the page's lights and material too, view-independent, so far away it keeps more triangles;
    // most patches would need more than 64 at this shininess, and the page says how many.
    const shaded = await shot('tessellation=adaptive-shading', 3);
    expect(shaded.text).toMatch(
      /by the view and the shading: levels \d+ to 64; (\d+) of the 32 patches would need more than 64 to stay within 1\/255 with interpolated normals/,
    );
    const over = Number(shaded.text.match(/; (\d+) of the 32/)?.[1]);
    expect(over).toBeGreaterThan(0);
    expect(over).toBeLessThan(32);
    expect(shaded.triangles).toBeGreaterThan(far.triangles);
    const ref = await shot('level=64', 0.5);
    const coarse = await shot('level=10', 0.5);
    const a = strays(near.img, ref.img);
    const c = strays(coarse.img, ref.img);
    expect(a.off).toBe(0);
    // The measure can fail: level 10 strays off the silhouette at this distance.
    expect(c.off).toBeGreaterThan(0);
    expect(a.differ).toBeLessThan(c.differ);
  });
});
