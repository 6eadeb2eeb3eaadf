/**
 * The teapot's normals "at each fragment" (lit.frag's PATCH_NORMALS): each fragment evaluates its
 * Bézier patch's dP/du × dP/dv at its interpolated (u, v) from the control points in a texture.
 * - It is the same normal the vertices carry: on the same fine mesh the two pictures agree.
 * - It removes the interpolated normal's own error: on the same coarse mesh they do not, by the
 *   amount the interpolation costs (measured with the geometry held equal, so only the normal
 *   differs).
 * - The mesh uploads (u, v, patch) only in that mode; no pixel is NaN at the collapsed corners
 *   (the lid's knob, the bottom's centre); the count line says what the mode changes.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import { interiorError } from '../../src/app/defaults.js';

/**
 * The shading's difference 2 pixels or more from the outline (the outline is the geometry's, the
 * same in both pictures).
 * @param {import('pngjs').PNG} a @param {import('pngjs').PNG} b
 */
const interiorDiff = (a, b) => interiorError(a.data, b.data, a.width, a.height, { margin: 2 });

describe('the teapot with normals at each fragment', () => {
  it('gives the vertices’ own normal, removes the interpolation’s error, and builds only for it', async () => {
    const shot = async (/** @type {string} */ query) => {
      const { page, errors } = await openPage(`page.html?p=teapot&capture&lang=en&${query}`);
      try {
        const img = await captureCanvas(page);
        const report = await page.evaluate(() => window.__lab.sceneReport());
        const teapot = report.meshes.find((/** @type {any} */ m) => m.label === 'teapot');
        const lit = report.programs.filter((/** @type {any} */ p) => p.defines?.NUM_LIGHTS);
        return {
          img,
          attributes: teapot.attributes,
          patchNormals: lit.map((/** @type {any} */ p) => !!p.defines.PATCH_NORMALS),
          text: await page.$eval('[data-testid=triangles]', (e) => e.textContent ?? ''),
          nonFinite: await page.evaluate(() => window.__lab.nonFinitePixels()),
          said: [await page.evaluate(() => window.__lab.error), errors],
        };
      } finally {
        await page.close();
      }
    };
    const fine = await shot('level=64');
    const fineFragment = await shot('level=64&normals=fragment');
    const coarse = await shot('level=16');
    const coarseFragment = await shot('level=16&normals=fragment');
    for (const s of [fine, fineFragment, coarse, coarseFragment]) {
      expect(s.said).toEqual([null, []]);
      expect(s.nonFinite).toBe(0);
    }
    expect([fine.attributes, fine.patchNormals]).toEqual([['positions', 'normals'], [false]]);
    expect([fineFragment.attributes, fineFragment.patchNormals]).toEqual([
      ['positions', 'normals', 'patchCoords'],
      [true],
    ]);
    // The same normal: at level 64 the interpolated one is within a few levels of it (measured:
    // at most 1 on SwiftShader, 3 on llvmpipe, on under 0.3 % of the interior). A wrong sign,
    // patch or parameter order would be off by tens of levels.
    const same = interiorDiff(fine.img, fineFragment.img);
    expect(same.interior).toBeGreaterThan(20000);
    expect(same.max).toBeLessThanOrEqual(3);
    expect(same.share).toBeLessThan(0.005);
    // At level 16 the interpolated normal's own error shows (measured on SwiftShader: 1.2 % of
    // the interior over one level, at most 13 levels off); the fragment's normal has none of it.
    const interpolation = interiorDiff(coarse.img, coarseFragment.img);
    expect(interpolation.share).toBeGreaterThan(0.004);
    expect(interpolation.max).toBeGreaterThanOrEqual(6);
    // "By the view and the shading": with the normal per fragment, the half pixel's levels are all
    // the view needs; per vertex the page says the fragment's normal needs Phong.
    const adaptive = await shot('tessellation=adaptive&normals=fragment');
    const shaded = await shot('tessellation=adaptive-shading&normals=fragment');
    expect(shaded.text).toMatch(
      /by the view and the shading: levels \d+ to \d+; the normal is evaluated at each fragment, and the half pixel is enough\)\.$/,
    );
    expect(shaded.text.replace(/ .*/, '')).toBe(adaptive.text.replace(/ .*/, ''));
    const gouraud = await shot('level=8&normals=fragment&shading=gouraud');
    expect(gouraud.text).toMatch(/the per-fragment normal needs Phong/);
    expect(gouraud.patchNormals).toEqual([false]);
    for (const s of [adaptive, shaded, gouraud])
      expect([s.said, s.nonFinite]).toEqual([[null, []], 0]);
  });
});
