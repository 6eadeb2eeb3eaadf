/**
 * Bump mapping measured by read-back against the analytic perturbed normal: the tangent-frame
 * way and the MikkTSpace normal map within 1° RMS away from and at the poles (reported apart); the screen-space way, with no
 * tangents, worse; a coarser difference step costs accuracy; no NaN or infinity from a height of
 * 0 to the extreme.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

describe.concurrent('bump mapping', () => {
  it('tangent frame under 1° RMS (poles apart); screen-space derivatives worse; a coarse step costs', async () => {
    const { page, errors } = await openPage('page.html?p=bump-mapping&capture&scale=0.25');
    try {
      expect(await page.evaluate(() => window.__lab.view.errors.length)).toBe(0);
      const [tangent, screen, normalMap] = await page.evaluate(() =>
        window.__lab.view.measureErrors(),
      );
      // (3) a normal map decoded with MikkTSpace tangents: under 1° too, poles included.
      expect(normalMap.way).toBe('normalmap');
      expect(normalMap.rms).toBeLessThan(1);
      expect(normalMap.polesRms).toBeLessThan(1);
      expect(tangent.pixels).toBeGreaterThan(10000);
      expect(tangent.polePixels).toBeGreaterThan(100);
      expect(tangent.rms).toBeLessThan(1);
      expect(tangent.polesRms).toBeLessThan(1);
      expect(screen.rms).toBeGreaterThan(tangent.rms * 4);
      // The table, once the step changes, says which settings it was measured at.
      const note = () =>
        page.$eval('[data-testid=stale]', (e) =>
          /** @type {HTMLElement} */ (e).hidden ? null : e.textContent,
        );
      expect(await note()).toBeNull();
      await page.evaluate(() => window.__lab.update((p) => (p.fdStep = 8)));
      expect(await note()).toMatch(/measured at height 0\.02, step 1 texel and 128 divisions/);
      expect(await page.$eval('[data-testid=bump-errors]', (e) => e.className)).toMatch(/stale/);
      const coarse = await page.evaluate(() => window.__lab.view.measureErrors()[0]);
      expect(coarse.rms).toBeGreaterThan(tangent.rms * 2);
      expect(await note()).toBeNull();
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('heights from 0 to the extreme: finite everywhere', async () => {
    const { page, errors } = await openPage('page.html?p=bump-mapping&capture&scale=0.25');
    try {
      for (const a of [0.2, 0]) {
        const bad = await page.evaluate(async (h) => {
          await window.__lab.update((p) => (p.amplitude = h));
          return window.__lab.nonFinitePixels();
        }, a);
        expect(bad, `height ${a}`).toBe(0);
      }
      const flat = await page.evaluate(() => window.__lab.view.measureErrors()[0]);
      expect(flat.rms).toBeLessThan(0.1); // no height: the interpolated normal is the sphere's
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
