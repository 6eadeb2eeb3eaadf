/**
 * The teapot's normals "at each fragment" (lit.frag's PATCH_NORMALS): each fragment evaluates its
 * Bézier patch's dP/du × dP/dv at its interpolated (u, v) from the control points in a texture.
 * - It is the same normal the vertices carry: on the same fine mesh the two pictures agree.
 * - It removes the interpolated normal's own error: on the same coarse mesh they do not, by the
 *   amount the interpolation costs (measured with the geometry held equal, so only the normal
 *   differs), and its picture is the closer to the fine mesh's.
 * - The mesh uploads (u, v, patch) only in that mode; no pixel is NaN at the collapsed corners
 *   (the lid's knob, the bottom's centre); the count line says what the mode changes.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import { interiorError } from '../../src/app/measure/defaults.js';
import { BACKGROUND } from '../../src/gl/renderer.js';

/**
 * The shading's difference 2 pixels or more from the outline (the outline is the geometry's, the
 * same in both pictures).
 * @param {import('pngjs').PNG} a @param {import('pngjs').PNG} b
 */
const interiorDiff = (a, b) => interiorError(a.data, b.data, a.width, a.height, { margin: 2 });

const BG = BACKGROUND.map((x) => Math.round(x * 255));

/**
 * How far the interpolated-normal picture `a` and the per-fragment one `b` (the same coarse mesh)
 * are from the reference `ref` (a fine mesh), on the interior the three share (2 pixels or more
 * from the background in each): the mean of a pixel's largest channel difference, in 8-bit levels,
 * over the whole interior (`all`) and over the pixels where `a` and `b` differ by more than one
 * level (`where`: the interpolation's own error, the rest being the coarse outline and positions,
 * the same in both).
 * @param {import('pngjs').PNG} ref @param {import('pngjs').PNG} a @param {import('pngjs').PNG} b
 */
function distancesTo(ref, a, b) {
  const { width, height } = ref;
  const isBg = (/** @type {import('pngjs').PNG} */ im, /** @type {number} */ p) =>
    BG.every((c, k) => im.data[p * 4 + k] === c);
  const bg = new Uint8Array(width * height);
  for (let p = 0; p < bg.length; p++) bg[p] = isBg(ref, p) || isBg(a, p) || isBg(b, p) ? 1 : 0;
  const off = (/** @type {Buffer} */ x, /** @type {Buffer} */ y, /** @type {number} */ i) =>
    Math.max(Math.abs(x[i] - y[i]), Math.abs(x[i + 1] - y[i + 1]), Math.abs(x[i + 2] - y[i + 2]));
  const all = { n: 0, a: 0, b: 0 };
  const where = { n: 0, a: 0, b: 0 };
  for (let y = 2; y < height - 2; y++)
    for (let x = 2; x < width - 2; x++) {
      let near = 0;
      for (let dy = -2; dy <= 2; dy++)
        for (let dx = -2; dx <= 2; dx++) near |= bg[(y + dy) * width + x + dx];
      if (near) continue;
      const i = (y * width + x) * 4;
      const da = off(a.data, ref.data, i);
      const db = off(b.data, ref.data, i);
      for (const s of off(a.data, b.data, i) > 1 ? [all, where] : [all]) {
        s.n++;
        s.a += da;
        s.b += db;
      }
    }
  const mean = (/** @type {{ n: number, a: number, b: number }} */ s) => ({
    n: s.n,
    a: s.a / s.n,
    b: s.b / s.n,
  });
  return { all: mean(all), where: mean(where) };
}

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
    // And it is that error the fragment's normal removes: against the fine mesh's picture, the
    // per-fragment one on the coarse mesh is the closer, over the whole interior and by a quarter
    // or more where the two coarse pictures differ (measured, mean levels: 0.33 against 0.38 and
    // 1.7 against 3.5 on SwiftShader; 0.36 against 0.38 and 1.7 against 2.7 on llvmpipe). A
    // normal with the interpolation's error, or its opposite, would be no closer.
    const to = distancesTo(fine.img, coarse.img, coarseFragment.img);
    expect(to.all.n, JSON.stringify(to)).toBeGreaterThan(20000);
    expect(to.where.n, JSON.stringify(to)).toBeGreaterThan(200);
    expect(to.all.b, JSON.stringify(to)).toBeLessThan(to.all.a);
    expect(to.where.b, JSON.stringify(to)).toBeLessThan(0.75 * to.where.a);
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
