/**
 * Render to texture, read back: the blur and Sobel passes match their float64 references within
 * 1/255 (RGBA8) and 1e-3 (RGBA16F) on an image with contrast; the GPGPU Blinn-Phong grid matches
 * the JS model; the live filter choice compiles only the pass it draws.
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
