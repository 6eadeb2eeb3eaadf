/**
 * Modelling an orange: coarse displacement loses the dimples (its error against the bump-mapped
 * orange falls as the triangles grow), and mapping happens per fragment: the texture lookups
 * counted by additive blending are the covered pixels (back faces culled), more of them up close,
 * whatever the vertex count.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

describe.concurrent('orange', () => {
  it('while it measures its tables say so, in the page language; the words go when the numbers come', async () => {
    const { page, errors } = await openPage('page.html?p=orange&lang=pt&scale=0.25');
    try {
      const box = '[data-testid=triangles]';
      await page.waitForFunction(
        (b) => document.querySelector(b)?.hasAttribute('data-waiting'),
        {
          polling: 'raf',
          timeout: 60_000,
        },
        box,
      );
      expect(
        await page.$eval(box, (e) => getComputedStyle(e, '::before').content),
        'shown in the empty table',
      ).toMatch(/^"Medindo…/);
      await page.waitForFunction(
        (b) => !document.querySelector(b)?.hasAttribute('data-waiting'),
        {
          timeout: 60_000,
        },
        box,
      );
      expect(await page.$$eval(`${box} td`, (tds) => tds.length)).toBeGreaterThan(4);
      expect(await page.$eval(box, (e) => getComputedStyle(e, '::before').content)).toBe('none');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('displacement converges with triangles; one texture lookup per covered pixel', async () => {
    const { page, errors } = await openPage('page.html?p=orange&capture&scale=0.25');
    try {
      expect(await page.evaluate(() => window.__lab.view.measurements.curve.length)).toBe(0);
      const { curve, pipeline } = await page.evaluate(() => window.__lab.view.measureNow());
      for (const r of curve) {
        expect(r.ms, `${r.divisions}`).toBeGreaterThan(0);
        expect(r.iqr, `${r.divisions}`).toBeGreaterThanOrEqual(0);
      }
      const rms = curve.map((/** @type {any} */ r) => r.rms);
      expect(rms[0]).toBeGreaterThan(2 * rms[3]); // 256 triangles against 16 384
      for (let i = 1; i < 4; i++) expect(rms[i]).toBeLessThan(rms[i - 1]);
      // Measured at one height: a new height marks the curve stale, a measurement clears it.
      const note = () =>
        page.$eval('[data-testid=stale]', (e) =>
          /** @type {HTMLElement} */ (e).hidden ? null : e.textContent,
        );
      expect(await note()).toBeNull();
      await page.evaluate(() => window.__lab.update((p) => (p.amplitude = 0.01)));
      expect(await note()).toMatch(
        /^The curve was measured at height 0\.\d+; the height has changed/,
      );
      const [whole, close] = pipeline;
      expect(whole.fragments).toBeGreaterThanOrEqual(whole.covered);
      expect(whole.fragments).toBeLessThan(whole.covered * 1.05);
      expect(close.covered).toBeGreaterThan(whole.covered);
      expect(close.vertices).toBe(whole.vertices);
      expect(whole.covered).toBeGreaterThan(whole.vertices * 4);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
