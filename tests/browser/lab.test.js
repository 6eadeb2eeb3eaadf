/**
 * The speed/accuracy lab page: every setting measured against one reference, the Pareto front
 * the one its own numbers give, the error falling as the sphere is tessellated finer, the site's
 * default marked. Behaviour only: no assertion on a time.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

describe('the speed/accuracy lab', () => {
  it('measures each setting against the supersampled reference and marks the Pareto front', async () => {
    const { page, errors } = await openPage('page.html?p=lab&capture&lang=en');
    try {
      const rows = await page.evaluate(() =>
        window.__lab.view.measure({
          levels: [4, 16, 32, 64],
          shadings: ['gouraud', 'phong'],
          rounds: 2,
        }),
      );
      expect(rows).toHaveLength(8);
      // The reference (262 144 triangles) is drawn exact: never the dense shortcut, whose
      // depth-recovered position costs up to 2 levels on llvmpipe.
      const programs = await page.evaluate(() =>
        JSON.stringify(window.__lab.sceneReport().programs),
      );
      expect(programs).toMatch(/NUM_LIGHTS/);
      expect(programs).not.toMatch(/"FRAGMENT_POSITION":true/);
      for (const r of rows) {
        for (const k of ['ms', 'rmse', 'max', 'psnr', 'over', 'buildMs'])
          expect(Number.isFinite(r[k]) && r[k] >= 0, `${r.shading} ${r.level} ${k}`).toBe(true);
        expect(r.bytes).toBeGreaterThan(0);
      }
      // Finer tessellation, smaller error, for each shading.
      for (const s of ['gouraud', 'phong']) {
        const e = rows
          .filter((/** @type {any} */ r) => r.shading === s)
          .map((/** @type {any} */ r) => r.rmse);
        expect(e, s).toEqual([...e].sort((a, b) => b - a));
      }
      // Per fragment beats per vertex at equal tessellation.
      for (const lv of [4, 16, 32, 64]) {
        const at = (/** @type {string} */ s) =>
          rows.find((/** @type {any} */ r) => r.shading === s && r.level === lv).rmse;
        expect(at('phong')).toBeLessThan(at('gouraud'));
      }
      // The front: no row on it is beaten on both time and error; every row off it is.
      const beats = (/** @type {any} */ a, /** @type {any} */ b) =>
        a.ms <= b.ms && a.rmse <= b.rmse && (a.ms < b.ms || a.rmse < b.rmse);
      for (const r of rows) {
        const beaten = rows.some((/** @type {any} */ q) => q !== r && beats(q, r));
        expect(!!r.front, `${r.shading} ${r.level}`).toBe(!beaten);
      }
      expect(
        rows
          .filter((/** @type {any} */ r) => r.isDefault)
          .map((/** @type {any} */ r) => [r.shading, r.level]),
      ).toEqual([['phong', 32]]);
      const table = await page.$$eval('[data-testid=lab-table] tr[data-setting]', (trs) =>
        trs.map((tr) => [
          tr.getAttribute('data-setting'),
          tr.hasAttribute('data-front'),
          tr.className,
        ]),
      );
      expect(table).toHaveLength(8);
      expect(table.filter((t) => t[1]).length).toBe(
        rows.filter((/** @type {any} */ r) => r.front).length,
      );
      expect(table.find((t) => t[0] === 'phong 32')?.[2]).toBe('current');
      expect(await page.$eval('[data-testid=lab-verdict]', (e) => e.textContent)).toMatch(
        /The site's default \(Phong 32\): \d+\.\d % of the interior over 1\/255, (on|off) the Pareto front/,
      );
      await page.waitForFunction(() => document.querySelectorAll('.plots .uplot').length === 1);
      // A phone's fp16 mediump (emulated) errs at least as much as highp, at the same level.
      const half = await page.evaluate(() =>
        window.__lab.view.measure({ levels: [96], shadings: ['phong', 'phong-fp16'], rounds: 1 }),
      );
      expect(half.map((/** @type {any} */ r) => r.shading)).toEqual(['phong', 'phong-fp16']);
      expect(half[1].rmse).toBeGreaterThan(half[0].rmse);
      expect(half[1].interiorOver).toBeGreaterThanOrEqual(half[0].interiorOver);
      // Normals by the slide's average (welded, unweighted) err more than n = p on a coarse
      // sphere, and take a build step n = p does not.
      const avg = await page.evaluate(() =>
        window.__lab.view.measure({
          levels: [8],
          shadings: ['phong', 'phong-averaged'],
          rounds: 1,
        }),
      );
      expect(avg[1].rmse).toBeGreaterThan(avg[0].rmse);
      expect(avg[1].triangles).toBe(avg[0].triangles);
      // The weightings, in the image: angle-weighted normals err least, area-weighted most (their
      // normals' own order against n = p, tests/unit/lab.test.js).
      const weighted = await page.evaluate(() =>
        window.__lab.view.measure({
          levels: [8],
          shadings: ['phong-angle', 'phong-averaged', 'phong-area'],
          rounds: 1,
        }),
      );
      const rmse = weighted.map((/** @type {any} */ r) => r.rmse);
      expect(rmse).toEqual([...rmse].sort((a, b) => a - b));
      // The other knobs: one row each, linked to the page that measures it (tests/browser/knobs).
      const knobs = await page.$$eval('[data-testid=lab-knobs] li[data-knob]', (lis) =>
        lis.map((li) => [
          li.getAttribute('data-knob'),
          li.querySelector('a')?.getAttribute('href'),
        ]),
      );
      expect(knobs).toEqual([
        ['texture-filter', 'page.html?p=texture-mapping'],
        ['bump-step', 'page.html?p=bump-mapping'],
        ['buffer-precision', 'page.html?p=float-buffers'],
        ['depth-format', 'page.html?p=buffers'],
      ]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
