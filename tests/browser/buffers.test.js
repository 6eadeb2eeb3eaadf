/**
 * The buffers pages, read back: the z-fighting probe lands within 2× of the textbook formula for
 * a 24-bit buffer (and of 2^8 times it for 16 bits), reversed Z beats it far away, the canvas
 * table is this context's own, and the stencil limits where the teapot is drawn.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { ulp32 } from '../../src/shading/depth.js';

describe.concurrent('buffers', () => {
  it('depth precision: the probe lands within 2× of Δz ≈ z²(f − n)/(f n 2²⁴); 16 bits 2⁸ times coarser; reversed Z finer far away', async () => {
    const { page, errors } = await openPage('page.html?p=buffers&capture&scale=0.25');
    try {
      // A capture runs the probe only when asked (as the panel's button does).
      expect(await page.evaluate(() => window.__lab.view.depthProbe.length)).toBe(0);
      const rows = await page.evaluate(() => window.__lab.view.measureDepth());
      expect(rows.length).toBe(12);
      for (const r of rows) {
        const [d16, d24, , reversed] = r.measured;
        const where = `near ${r.near}, z ${r.z}`;
        // Every answer inside the search's range (not pinned to an end of it).
        for (const m of r.measured) if (m) expect(m.bracketed, where).toBe(true);
        // Within 2× of the formula, give or take the float32 spacing of the planes' own
        // distances (one ulp each): below it no probe drawn with float32 vertices can go.
        const positions = 2 * ulp32(r.z);
        expect(d24.step / r.formula, where).toBeGreaterThan(0.5);
        expect(d24.step, where).toBeLessThan(2 * r.formula + positions);
        if (r.formula > 4 * positions) expect(d24.step / r.formula, where).toBeLessThan(2);
        // Every pixel needs at least what half of them need.
        expect(d24.everywhere, where).toBeGreaterThanOrEqual(d24.step / 2);
        expect(d16.step / (r.formula * 256), where).toBeGreaterThan(0.5);
        expect(d16.step / (r.formula * 256), where).toBeLessThan(2);
        if (r.z / r.near >= 50) expect(reversed.step, where).toBeLessThan(d24.step / 4);
      }
      // The table shows the same numbers.
      const cells = await page.$$eval('[data-testid=depth-probe] tr', (trs) =>
        trs.slice(1).map((tr) => tr.lastElementChild?.textContent),
      );
      expect(cells).toEqual(rows.map((r) => (r.measured[1].step / r.formula).toFixed(2)));
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the canvas table is read from this context; a second read of the back buffer with and without preserveDrawingBuffer; the stencil mask limits the teapot', async () => {
    const { page, errors } = await openPage('page.html?p=buffers&capture');
    try {
      const facts = await page.$$eval('[data-testid=canvas-buffers] tr', (trs) =>
        trs.map((tr) => tr.lastElementChild?.textContent ?? ''),
      );
      const size = await page.evaluate(() => {
        const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
        return `${c.width} × ${c.height}`;
      });
      expect(facts[1].startsWith(size)).toBe(true);
      expect(facts[2]).toBe('8 8 8 0');
      // Stencil contents: white inside the disc only (its centre is the view's; a corner is out).
      const px = await page.evaluate(() => {
        const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
        const g = document.createElement('canvas');
        g.width = c.width;
        g.height = c.height;
        const x = /** @type {CanvasRenderingContext2D} */ (g.getContext('2d'));
        x.drawImage(c, 0, 0);
        const at = (/** @type {number} */ u, /** @type {number} */ v) =>
          Array.from(x.getImageData(Math.round(u * c.width), Math.round(v * c.height), 1, 1).data);
        return { centre: at(0.75, 0.75), corner: at(0.52, 0.52) };
      });
      expect(px.centre.slice(0, 3)).toEqual([255, 255, 255]);
      expect(px.corner.slice(0, 3)).toEqual([0, 0, 0]);
      // Front and back: without preserveDrawingBuffer a second read, after a frame was shown,
      // finds the new back buffer cleared; with it, the colour kept.
      const before = await page.evaluate(() => window.__lab.view.preserve);
      expect(before.preserve).toBe(false);
      expect(before.first.slice(0, 3)).toEqual([230, 128, 26]);
      expect(before.kept).toBe(false);
      await setControl(page, 'preserveDrawingBuffer (small canvas)', 'click');
      await page.waitForFunction(() => window.__lab.view.preserve?.preserve === true);
      const after = await page.evaluate(() => window.__lab.view.preserve);
      expect(after.second).toEqual(after.first);
      expect(after.kept).toBe(true);
      expect(await page.$eval('[data-testid=preserve]', (e) => e.textContent)).toMatch(/kept/);
      await setControl(page, 'stencil', 'outline');
      const outline = await page.evaluate(() => window.__lab.sceneReport().frame.draws);
      expect(outline).toBeGreaterThan(0);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
