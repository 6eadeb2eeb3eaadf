/**
 * Render to texture, read back: the blur and Sobel passes match their float64 references within
 * 1/255 (RGBA8) and 1e-3 (RGBA16F) on an image with contrast; the GPGPU Blinn-Phong grid matches
 * the JS model; the live filter choice compiles only the pass it draws; the second scene's plane
 * keeps the texture's aspect, and the GPGPU view carries its axes and each block's β.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';

describe.concurrent('render to texture', () => {
  it('blur and Sobel match the JS reference on the read-back; GPGPU matches the lecture model', async () => {
    const { page, errors } = await openPage('page.html?p=render-to-texture&capture&scale=0.25');
    try {
      const { filters, gpgpu } = await page.evaluate(() => window.__lab.view.checks);
      expect(filters.map((/** @type {any} */ c) => `${c.filter} ${c.format}`)).toEqual([
        'blur rgba8',
        'sobel rgba8',
        'blur rgba16f',
        'sobel rgba16f',
      ]);
      for (const c of filters) {
        expect(c.range, `${c.filter} ${c.format}: the input has contrast`).toBeGreaterThan(0.3);
        expect(c.max, `${c.filter} ${c.format}`).toBeLessThanOrEqual(c.bound);
      }
      expect(gpgpu.nonFinite).toBe(0);
      expect(gpgpu.max).toBeLessThan(2e-3);
      expect(await page.$eval('[data-testid=gpgpu]', (e) => e.textContent)).toContain('65536');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("the plane keeps the texture's aspect; the GPGPU view has its axes and each block's β; the table in Portuguese", async () => {
    for (const [width, height] of [
      [1280, 900],
      [390, 844],
    ]) {
      const { page, errors } = await openPage('page.html?p=render-to-texture&lang=pt', {
        width,
        height,
      });
      try {
        const plane = await page.evaluate(() => window.__lab.view.plane);
        expect(plane.aspect, `${width} × ${height}`).toBeCloseTo(plane.texture, 5);
        const chart = await page.evaluate(() => {
          const canvas = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
          const c = canvas.getBoundingClientRect();
          // The fourth view: the canvas's bottom-right quarter.
          const tile = {
            left: c.left + c.width / 2,
            top: c.top + c.height / 2,
            right: c.right,
            bottom: c.bottom,
          };
          const labels = [...document.querySelectorAll('.stage .vlabel')]
            .filter((e) => !(/** @type {HTMLElement} */ (e).hidden))
            .map((e) => {
              const r = e.getBoundingClientRect();
              return {
                text: e.textContent ?? '',
                x: r.left + r.width / 2,
                y: r.top + r.height / 2,
              };
            });
          const inTile = labels.filter(
            (l) => l.x > tile.left && l.x < tile.right && l.y > tile.top && l.y < tile.bottom,
          );
          return inTile.map((l) => l.text);
        });
        expect(chart, `${width} × ${height}`).toContain(width > 500 ? 'N·V: 1 → −1' : 'N·V →');
        expect(chart).toContain(width > 500 ? 'φ: 0° → 360°' : 'φ →');
        const betas = chart.filter((t) => t.startsWith('β '));
        // On a desktop every block says its β (in the page's language); a phone's blocks are too
        // small, and the text has the legend.
        expect(betas, `${width} × ${height}`).toEqual(
          width > 500
            ? [
                '1',
                '1,6',
                '2,5',
                '4',
                '6,3',
                '10',
                '16',
                '25',
                '40',
                '64',
                '102',
                '161',
                '256',
                '406',
                '645',
                '1024',
              ].map((b) => `β ${b}`)
            : [],
        );
        const filters = await page.$$eval('[data-testid=filter-checks] tr', (trs) =>
          trs.slice(1).map((tr) => tr.firstElementChild?.textContent),
        );
        expect(filters).toEqual(['desfoque', 'Sobel', 'desfoque', 'Sobel']);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    }
  });

  it('each filter draws its own pass, and "none" frees the pass targets', async () => {
    const { page, errors } = await openPage('page.html?p=render-to-texture&capture&scale=0.25');
    try {
      // After a frame of its own: the first one also ran the checks, with both passes.
      const keys = () =>
        page.evaluate(
          async () => (
            await window.__lab.nextFrame(),
            {
              programs: window.__lab.sceneReport().programs.map((/** @type {any} */ p) => p.key),
              targets: window.__lab
                .sceneReport()
                .resources.filter((/** @type {any} */ r) => r.kind === 'target')
                .map((/** @type {any} */ r) => r.label),
            }
          ),
        );
      let k = await keys();
      expect(k.programs.some((p) => p.includes('rtt/blur.frag'))).toBe(true);
      expect(k.programs.some((p) => p.includes('rtt/sobel.frag'))).toBe(false);
      await setControl(page, 'filter', 'edges (Sobel)');
      k = await keys();
      expect(k.programs.some((p) => p.includes('rtt/sobel.frag'))).toBe(true);
      expect(k.targets).not.toContain('view pass b');
      await setControl(page, 'filter', 'none');
      k = await keys();
      expect(k.targets).not.toContain('view pass a');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
