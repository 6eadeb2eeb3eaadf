/**
 * The images page: raw bytes encoded by the browser, decoded back and measured (PNG lossless,
 * JPEG and WebP smaller and lossy, smaller still at a lower quality); decoded images land the
 * right way up as textures; a missing image file is said on the page and the rest still works.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';

/** Mean |a − b| of the top-left and bottom-left quarters of the canvas (views 1 and 3). */
const quarterDifference = (/** @type {import('puppeteer-core').Page} */ page) =>
  page.evaluate(() => {
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
    const g = document.createElement('canvas');
    g.width = c.width;
    g.height = c.height;
    const x = /** @type {CanvasRenderingContext2D} */ (g.getContext('2d'));
    x.drawImage(c, 0, 0);
    const w = c.width >> 1;
    const h = c.height >> 1;
    const a = x.getImageData(0, 0, w, h).data;
    const b = x.getImageData(0, c.height - h, w, h).data;
    let sum = 0;
    for (let i = 0; i < a.length; i += 4)
      for (let k = 0; k < 3; k++) sum += Math.abs(a[i + k] - b[i + k]);
    return sum / ((a.length / 4) * 3);
  });

describe.concurrent('images', () => {
  it('PNG is lossless, JPEG and WebP smaller and lossy, smaller at a lower quality; decoded the right way up', async () => {
    const { page, errors } = await openPage('page.html?p=images&capture&quality=0.9');
    try {
      const high = await page.evaluate(() => window.__lab.view.codecs);
      const [png, jpeg, webp] = high;
      expect(png.rmse).toBe(0);
      expect(png.max).toBe(0);
      expect(png.bytes).toBeLessThan(320 * 240 * 4);
      for (const r of [jpeg, webp]) {
        expect(r.bytes, r.name).toBeLessThan(png.bytes);
        expect(r.rmse, r.name).toBeGreaterThan(0);
        expect(r.psnr, r.name).toBeGreaterThan(30);
      }
      // The WebP view (bottom left) shows the raw frame (top left), not its mirror image.
      expect(await quarterDifference(page)).toBeLessThan(4);
      await setControl(page, 'quality (JPEG, WebP)', 0.1);
      await page.waitForFunction(
        (/** @type {number} */ before) => window.__lab.view.codecs[1]?.bytes < before,
        {},
        jpeg.bytes,
      );
      const low = await page.evaluate(() => window.__lab.view.codecs);
      expect(low[1].psnr).toBeLessThan(jpeg.psnr);
      expect(low[2].bytes).toBeLessThan(webp.bytes);
      expect(await page.$eval('[data-testid=raw-bytes]', (e) => e.textContent)).toContain(
        '320 × 240 × 4 = 307,200 bytes',
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('numbers and words in the page\'s language: 307.200 bytes and "sem perdas" in Portuguese', async () => {
    const { page, errors } = await openPage('page.html?p=images&capture&scale=0.25&lang=pt');
    try {
      await page.waitForFunction(() => window.__lab.view.codecs.length === 3);
      const seen = () =>
        page.evaluate(() => ({
          line: document.querySelector('[data-testid=raw-bytes]')?.textContent,
          rows: [...document.querySelectorAll('[data-testid=codecs] tr')].map((tr) =>
            [...tr.children].map((c) => c.textContent),
          ),
        }));
      const pt = await seen();
      expect(pt.line).toContain('320 × 240 × 4 = 307.200 bytes');
      expect(pt.rows[1].slice(0, 3)).toEqual(['RGBA', '307.200', '100 %']);
      expect(pt.rows[2][0]).toBe('PNG');
      expect(pt.rows[2][5]).toBe('∞ (sem perdas)');
      expect(JSON.stringify(pt.rows)).not.toMatch(/lossless|\d,\d{3}(?!\d)/);
      await page.click('header button.lang');
      await page.waitForFunction(() => document.documentElement.lang === 'en');
      const en = await seen();
      expect(en.line).toContain('320 × 240 × 4 = 307,200 bytes');
      expect(en.rows[1][1]).toBe('307,200');
      expect(en.rows[2][5]).toBe('∞ (lossless)');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('a missing image file: a message where the user looks, the code-made texture instead, the rest works', async () => {
    const { page, errors } = await openPage('page.html?p=images&capture&scale=0.25', {
      before: async (p) => {
        await p.setRequestInterception(true);
        p.on('request', (r) =>
          r.url().endsWith('textures/uv-grid.png')
            ? r.respond({ status: 404, body: '' })
            : r.continue(),
        );
      },
    });
    try {
      expect(await page.$eval('.status', (e) => e.textContent)).toMatch(
        /Could not load textures\/uv-grid\.png \(HTTP 404\)/,
      );
      expect(await page.evaluate(() => window.__lab.view.codecs.length)).toBe(3);
      // The browser reports the missing file itself (a 404, a failed request): nothing else.
      expect(errors.filter((e) => !/404|uv-grid\.png/.test(e))).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
