/**
 * Bump mapping measured by read-back against the analytic perturbed normal: the tangent-frame
 * way and the MikkTSpace normal map within 1° RMS away from and at the poles (reported apart); the screen-space way, with no
 * tangents, worse, its maximum on the silhouette (the page says where); a coarser difference step
 * costs accuracy; no NaN or infinity from a height of 0 to the extreme; both languages list the
 * same ways.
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
      // (2)'s maximum, tens of degrees, is on the silhouette (its view ray nearly tangent to the
      // sphere): measured 72.6° at 88° on SwiftShader; facing the camera it stays a few degrees
      // (2.4°). The page says where, in the line under the table.
      expect(screen.max).toBeGreaterThan(20);
      expect(screen.maxView).toBeGreaterThan(75);
      expect(screen.maxFacing).toBeLessThan(10);
      expect(tangent.maxFacing).toBeLessThan(1);
      expect(await page.$eval('[data-testid=bump-worst]', (e) => e.textContent)).toBe(
        `(2)'s largest error, ${screen.max.toFixed(2)}°, is at a pixel whose view ray is ${screen.maxView.toFixed(0)}° from the sphere's normal (90°: the silhouette); where the sphere faces the camera (view ray within 60° of the normal), its largest is ${screen.maxFacing.toFixed(2)}°.`,
      );
      // The table, once the step changes, says which settings it was measured at.
      const note = () =>
        page.$eval('[data-testid=stale]', (e) =>
          /** @type {HTMLElement} */ (e).hidden ? null : e.textContent,
        );
      expect(await note()).toBeNull();
      await page.evaluate(() => window.__lab.update((p) => (p.fdStep = 8)));
      expect(await note()).toMatch(/measured at height 0\.02, step 1 texel and 128 divisions/);
      expect(await page.$eval('[data-testid=bump-errors]', (e) => e.className)).toMatch(/stale/);
      const coarse = await page.evaluate(async () => (await window.__lab.view.measureErrors())[0]);
      expect(coarse.rms).toBeGreaterThan(tangent.rms * 2);
      expect(await note()).toBeNull();
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('both languages name the same ways: (1), (2), (3) the normal map, and displacement', async () => {
    const { page, errors } = await openPage('page.html?p=bump-mapping&capture&scale=0.25&lang=pt');
    try {
      const ways = () =>
        page.$eval('.text', (t) => {
          const s = t.textContent ?? '';
          return {
            numbered: ['(1)', '(2)', '(3)'].map((n) => s.includes(n)),
            normalMap: /MikkTSpace/.test(s),
            displacement: /deslocamento|displacement/.test(s),
          };
        });
      const all = { numbered: [true, true, true], normalMap: true, displacement: true };
      expect(await ways()).toEqual(all);
      await page.click('header button.lang');
      await page.waitForFunction(() => document.documentElement.lang === 'en');
      expect(await ways()).toEqual(all);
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
      const flat = await page.evaluate(async () => (await window.__lab.view.measureErrors())[0]);
      expect(flat.rms).toBeLessThan(0.1); // no height: the interpolated normal is the sphere's
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
