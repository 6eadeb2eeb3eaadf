/**
 * Texture mapping: the filters measured on the oblique plane against the 16 × 16 supersampled
 * reference come out in the order filtering theory gives, by the margins measured here on both
 * renderers (trilinear over bilinear by more than 5 dB; anisotropic over trilinear by more than
 * 1.5 dB: llvmpipe stops at 2×, SwiftShader goes on to 16×); a textured draw compiles USE_MAP and
 * uploads uvs, an untextured one neither.
 */
import { describe, it, expect } from 'vitest';
import { PNG } from 'pngjs';
import { openPage } from '../support/pages.js';

describe.concurrent('texture mapping', () => {
  it('filters in the measured order: nearest ≤ bilinear < trilinear < anisotropic', async () => {
    const { page, errors } = await openPage(
      'page.html?p=texture-mapping&capture&scale=0.25&lang=pt',
    );
    try {
      expect(await page.evaluate(() => window.__lab.view.filters.length)).toBe(0); // a capture waits to be asked
      // Two presses at once: the second waits for the first (one target, one set of rows).
      const [rows, again] = await page.evaluate(() =>
        Promise.all([window.__lab.view.measureFilters(), window.__lab.view.measureFilters()]),
      );
      expect(again).toEqual(rows);
      const by = Object.fromEntries(rows.map((/** @type {any} */ r) => [r.filter, r]));
      expect(by.trilinear.psnr - by.bilinear.psnr).toBeGreaterThan(5);
      expect(by.bilinear.psnr).toBeGreaterThanOrEqual(by.nearest.psnr - 0.5);
      expect(by.aniso16.psnr - by.trilinear.psnr).toBeGreaterThan(1.5);
      expect(by.aniso16.ssim).toBeGreaterThan(by.trilinear.ssim);
      expect(by.trilinear.ssim).toBeGreaterThan(by.bilinear.ssim);
      // The one harness's median and spread (gl/frameTimer.js): never negative, never missing.
      for (const r of rows) {
        expect(r.ms, r.filter).toBeGreaterThan(0);
        expect(r.iqr, r.filter).toBeGreaterThanOrEqual(0);
      }
      const cells = await page.$$eval('[data-testid=filters] tr', (trs) => trs.length);
      expect(cells).toBe(rows.length + 1);
      // Numbers in the page's language: a decimal comma in Portuguese, a point in English, and
      // the table follows a switch.
      const psnr = () =>
        page.$eval('[data-testid=filters] tr:nth-child(2) td:nth-child(2)', (e) => e.textContent);
      expect(await psnr()).toMatch(/^\d+,\d dB$/);
      await page.click('header button.lang');
      await page.waitForFunction(() => document.documentElement.lang === 'en');
      expect(await psnr()).toMatch(/^\d+\.\d dB$/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the textured object builds USE_MAP with uvs; the plane reads uvs and no normals', async () => {
    const { page, errors } = await openPage('page.html?p=texture-mapping&capture&scale=0.25');
    try {
      const r = await page.evaluate(() => window.__lab.sceneReport());
      const lit = r.programs.find((/** @type {any} */ p) => p.key.startsWith('lit.vert'));
      expect(lit.key).toMatch(/USE_MAP/);
      const sphere = r.meshes.find((/** @type {any} */ m) => m.label === 'sphere');
      expect(sphere.attributes).toEqual(['positions', 'normals', 'uvs']);
      const plane = r.meshes.find((/** @type {any} */ m) => m.label === 'plane');
      expect(plane.attributes).toEqual(['positions', 'uvs']);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('a file that is not an image: a message where the user looks, the grid made by code stays', async () => {
    const { page, errors } = await openPage(
      'page.html?p=texture-mapping&capture&scale=0.25&texture=file',
      {
        before: async (p) => {
          await p.setRequestInterception(true);
          p.on('request', (r) =>
            r.url().endsWith('textures/uv-grid.png')
              ? r.respond({ status: 200, contentType: 'image/png', body: 'not a png' })
              : r.continue(),
          );
        },
      },
    );
    try {
      await page.waitForFunction(() =>
        /Could not load/.test(document.querySelector('.status')?.textContent ?? ''),
      );
      expect(await page.evaluate(() => window.__lab.error)).toBeNull();
      const frames = await page.evaluate(() => window.__lab.frames);
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await page.evaluate(() => window.__lab.frames)).toBeGreaterThan(frames);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('a non-power-of-two image file takes mipmaps (WebGL 2) and draws, with no message', async () => {
    const png = new PNG({ width: 300, height: 200 });
    for (let i = 0; i < png.data.length; i += 4) png.data.set([200, (i / 4) % 255, 60, 255], i);
    const body = PNG.sync.write(png);
    const { page, errors } = await openPage(
      'page.html?p=texture-mapping&capture&scale=0.25&texture=file',
      {
        before: async (p) => {
          await p.setRequestInterception(true);
          p.on('request', (r) =>
            r.url().endsWith('textures/uv-grid.png')
              ? r.respond({ status: 200, contentType: 'image/png', body })
              : r.continue(),
          );
        },
      },
    );
    try {
      // The texture takes the file's size (its bytes in the scene report: 300 × 200 × 4 × 4/3).
      await page.waitForFunction(() =>
        window.__lab
          .sceneReport()
          .resources.some((/** @type {any} */ r) => r.label === 'file' && r.bytes === 320000),
      );
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await page.$eval('.status', (e) => e.textContent)).toBe('');
      expect(await page.evaluate(() => window.__lab.error)).toBeNull();
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
