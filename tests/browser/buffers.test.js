/**
 * The buffers pages, read back: the z-fighting probe lands within 2× of the textbook formula for
 * a 24-bit buffer (and of 2^8 times it for 16 bits), reversed Z beats it far away, the canvas
 * table is this context's own, and the stencil limits where the teapot is drawn. Raw depth opens
 * stretched between the teapot's w (readable, still nonlinear); the phone's panel holds its
 * checkbox.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { ulp32 } from '../../src/shading/depth.js';

/**
 * The depth view's teapot (the canvas's top-right quarter, where it is not white, the background):
 * its darkest and lightest grey, and the share of the quarter that is near white.
 */
const depthGreys = (/** @type {import('puppeteer-core').Page} */ page) =>
  page.evaluate(async () => {
    await window.__lab.nextFrame();
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
    const g = document.createElement('canvas');
    g.width = c.width;
    g.height = c.height;
    const x = /** @type {CanvasRenderingContext2D} */ (g.getContext('2d'));
    x.drawImage(c, 0, 0);
    const w = c.width >> 1;
    const h = c.height >> 1;
    const d = x.getImageData(c.width - w, 0, w, h).data;
    let lo = 255;
    let hi = 0;
    let light = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] > 230) light++;
      if (d[i] === 255) continue;
      lo = Math.min(lo, d[i]);
      hi = Math.max(hi, d[i]);
    }
    return { lo, hi, light: light / (d.length / 4) };
  });

describe.concurrent('buffers', () => {
  it('raw depth opens stretched, readable on a projector and still nonlinear; as stored it is almost white', async () => {
    const { page, errors } = await openPage('page.html?p=buffers&capture&scale=0.5');
    try {
      // Stretched: the teapot from black (its nearest vertex) to light grey (its farthest); the
      // line says between which w. Measured: 0 to 204 levels.
      const stretched = await depthGreys(page);
      expect(stretched.lo).toBeLessThan(40);
      expect(stretched.hi).toBeGreaterThan(150);
      expect(stretched.hi).toBeLessThan(230);
      const line = await page.$eval('[data-testid=depth-shown]', (e) => e.textContent ?? '');
      const [w0, w1] = [...line.matchAll(/w = (0\.\d{4})/g)].map((m) => Number(m[1]));
      expect(line).toMatch(
        /^Raw depth shown stretched: black at w = 0\.\d{4} \(the nearest vertex/,
      );
      // Nonlinear in distance: w at the nearest and farthest distances is the page's formula.
      const [d0, d1] = [...line.matchAll(/distance (\d+\.\d\d)/g)].map((m) => Number(m[1]));
      const w = (/** @type {number} */ d) => (20 * (1 - 0.5 / d)) / (20 - 0.5);
      expect(w0).toBeCloseTo(w(d0), 3);
      expect(w1).toBeCloseTo(w(d1), 3);
      // As stored: every pixel of the teapot in the top fifth of the greys.
      await setControl(page, 'depth shown', 'raw, 0 to 1');
      const stored = await depthGreys(page);
      expect(stored.lo).toBeGreaterThan(200);
      expect(await page.$eval('[data-testid=depth-shown]', (e) => e.textContent)).toMatch(
        /^Raw depth shown as stored/,
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('on a phone the preserveDrawingBuffer checkbox is inside the panel', async () => {
    const { page, errors } = await openPage('page.html?p=buffers&lang=pt', {
      width: 390,
      height: 844,
    });
    try {
      const boxes = await page.evaluate(() => {
        const panel = /** @type {HTMLElement} */ (document.querySelector('.lil-gui.lil-root'));
        const row = [...document.querySelectorAll('.lil-controller')].find((c) =>
          c.querySelector('.lil-name')?.textContent?.startsWith('preserveDrawingBuffer'),
        );
        const box = /** @type {HTMLElement} */ (row?.querySelector('input'));
        const r = (/** @type {Element} */ e) => {
          const b = e.getBoundingClientRect();
          return [b.left, b.right];
        };
        return { panel: r(panel), box: r(box) };
      });
      expect(boxes.box[0]).toBeGreaterThanOrEqual(boxes.panel[0]);
      expect(boxes.box[1]).toBeLessThanOrEqual(boxes.panel[1]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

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
      await setControl(page, 'preserveDrawingBuffer\n(small canvas)', 'click');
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
