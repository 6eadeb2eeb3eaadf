/**
 * 8-bit and float buffers, read back against the float64 reference: RGBA8 is off by at most half
 * a level and float formats by far less; the accumulation buffer rebuilt with targets stalls in
 * RGBA8 and keeps converging in float; the format table is what this context reports (and CI's
 * log prints it).
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl, animationFrames, viewLinkOf } from '../support/pages.js';
import { captureCanvas, diffImages } from '../support/images.js';
import { selectedRenderer } from '../support/chromium.js';

describe.concurrent('float buffers', () => {
  it('banding: RGBA8 within half a level, RGBA16F and RGBA32F far finer; accumulation converges in RGBA32F and stalls in RGBA8', async () => {
    const { page, errors } = await openPage('page.html?p=float-buffers&capture&scale=0.25');
    try {
      const m = await page.evaluate(async () => {
        await (window.__lab.view.measuring ?? null);
        return window.__lab.view.measurements;
      });
      const [b8, b16, b32] = m.banding;
      // Half a level, plus what float32 arithmetic adds before the rounding.
      expect(b8.max).toBeLessThanOrEqual(0.5 / 255 + 2e-5);
      expect(b8.max).toBeGreaterThan(0.3 / 255); // it does round
      expect(b16.max).toBeLessThan(b8.max / 20);
      expect(b32.max).toBeLessThan(b16.max / 20);
      const at = (/** @type {number} */ i, /** @type {number} */ n) =>
        m.curve[i].errors[[1, 2, 4, 8, 16, 32, 64, 128, 256].indexOf(n)];
      // The first frames agree (the same samples, before rounding matters).
      expect(Math.abs(at(0, 1) - at(2, 1))).toBeLessThan(at(2, 1) * 0.05);
      // Float keeps converging: 256 frames are the whole jitter grid, the reference itself.
      expect(at(2, 256)).toBeLessThan(1e-5);
      expect(at(2, 256)).toBeLessThan(at(2, 32) / 1000);
      // RGBA8 stops: from 32 to 256 frames it gains less than a factor of 2. (RGBA16F stalls
      // too, later and by how the renderer rounds to half floats: not asserted.)
      expect(at(0, 256)).toBeGreaterThan(at(0, 32) / 2);
      expect(at(0, 256)).toBeGreaterThan(at(2, 256) * 100);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the format table is what this context reports, tried with each extension enabled', async () => {
    const { page, errors } = await openPage('page.html?p=float-buffers&capture&scale=0.25');
    try {
      const { rows, present } = await page.evaluate(() => {
        const c = document.createElement('canvas').getContext('webgl2');
        const has = (/** @type {string} */ e) => !!c?.getSupportedExtensions()?.includes(e);
        return {
          rows: window.__lab.view.measurements.formats,
          present: {
            cbf: has('EXT_color_buffer_float'),
            linear: has('OES_texture_float_linear'),
            blend: has('EXT_float_blend'),
          },
        };
      });
      const [r8, r16, r32] = rows;
      expect([r8.renderable, r8.filterable, r8.blendable]).toEqual([true, true, true]);
      expect(r16.renderable).toBe(present.cbf);
      expect(r16.filterable).toBe(true);
      expect(r32.renderable).toBe(present.cbf);
      expect(r32.filterable).toBe(present.linear);
      expect(r32.blendable).toBe(present.cbf && present.blend);
      // The same table on the page, and in CI's log.
      const table = await page.$$eval('[data-testid=formats] tr', (trs) =>
        trs.map((tr) => [...tr.children].map((td) => td.textContent).join(' | ')),
      );
      expect(table.length).toBe(4);
      expect(table[3]).toContain(r32.filterable ? '✓ (OES_texture_float_linear)' : '✗');
      console.log(`colour formats on ${selectedRenderer().name}:\n  ${table.join('\n  ')}`);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('N changed on the panel draws the mean a fresh page at that N draws (the first step is no feedback loop)', async () => {
    // The views' mean of 256 ends with one of its two targets on the texture unit; a new N's
    // first step draws into that target. With the unit left as it was, WebGL skips the draw
    // (a feedback loop) and the view shows an older mean.
    const a = await openPage('page.html?p=float-buffers&capture&scale=0.25&lang=en');
    try {
      for (const n of [5, 8]) {
        await setControl(a.page, 'accumulated frames N', n);
        await animationFrames(a.page, 3);
      }
      expect(await a.page.evaluate(() => window.__lab.view.params.frames)).toBe(8);
      const changed = await captureCanvas(a.page);
      const link = await viewLinkOf(a.page);
      const b = await openPage(`${link.slice(link.indexOf('page.html'))}`);
      try {
        expect(await b.page.evaluate(() => window.__lab.view.params.frames)).toBe(8);
        expect(diffImages(changed, await captureCanvas(b.page)).diffPixels).toBe(0);
        expect(b.errors).toEqual([]);
      } finally {
        await b.page.close();
      }
      expect(a.errors).toEqual([]);
    } finally {
      await a.page.close();
    }
  });
});

describe('float buffers without the float extensions', () => {
  it('a browser without EXT_color_buffer_float: said on the page, the table says ✗, RGBA8 still drawn and measured', async () => {
    const { page, errors } = await openPage('page.html?p=float-buffers&capture&scale=0.25', {
      before: async (p) => {
        await p.evaluateOnNewDocument(() => {
          const get = WebGL2RenderingContext.prototype.getExtension;
          WebGL2RenderingContext.prototype.getExtension = function (name) {
            return name === 'EXT_color_buffer_float' ? null : get.call(this, name);
          };
        });
      },
    });
    try {
      const m = await page.evaluate(async () => {
        await (window.__lab.view.measuring ?? null);
        return window.__lab.view.measurements;
      });
      expect(m.formats.map((/** @type {any} */ r) => r.renderable)).toEqual([true, false, false]);
      expect(m.banding.map((/** @type {any} */ b) => b.format)).toEqual(['RGBA8']);
      expect(m.banding[0].max).toBeLessThanOrEqual(0.5 / 255 + 2e-5);
      expect(await page.$eval('.status', (e) => e.textContent)).toMatch(
        /EXT_color_buffer_float is not available/,
      );
      const table = await page.$$eval('[data-testid=formats] tr', (trs) =>
        trs.map((tr) => tr.children[1]?.textContent),
      );
      expect(table[2]).toBe('✗ (EXT_color_buffer_float: absent)');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
