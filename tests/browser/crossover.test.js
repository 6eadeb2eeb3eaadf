/**
 * "Phong costs more": when, measured on the compare page. What is checked is behaviour, never
 * a time: every point measured and finite, the stated crossover the one the data gives, the
 * current view marked, the plots drawn and relabelled on a language switch.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { crossover } from '../../src/app/measure/stats.js';

describe('the compare page measures when Phong costs more', () => {
  it('sweeps triangles and pixels, states the crossover its data gives, marks the current view', async () => {
    const { page, errors } = await openPage('page.html?p=compare&capture&level=3&lang=en');
    try {
      // Before the sweep, the section says how to run it.
      expect(await page.$eval('[data-testid=crossover-verdict]', (e) => e.textContent)).toMatch(
        /^Not measured yet: the button “measure when Phong costs more”/,
      );
      const out = await page.evaluate(() =>
        window.__lab.view.crossover.measure({ rounds: 3, levels: [1, 8, 64], sizes: [64, 512] }),
      );
      // The current level (3) is swept too.
      expect(out.byLevel.map((/** @type {any} */ p) => p.level)).toEqual([1, 3, 8, 64]);
      expect(out.bySize.map((/** @type {any} */ p) => p.size)).toEqual([64, 512]);
      for (const p of [...out.byLevel, ...out.bySize]) {
        expect(p.gouraud > 0 && Number.isFinite(p.gouraud)).toBe(true);
        expect(p.phong > 0 && Number.isFinite(p.phong)).toBe(true);
        expect(['a', 'b', 'tie']).toContain(p.verdict);
      }
      // Triangles grow with the level; vertices too.
      const tris = out.byLevel.map((/** @type {any} */ p) => p.triangles);
      expect(tris).toEqual([...tris].sort((a, b) => a - b));
      const text = await page.$eval('[data-testid=crossover-verdict]', (e) => e.textContent ?? '');
      const cross = crossover(
        tris,
        out.byLevel.map((/** @type {any} */ p) => p.verdict),
      );
      if (cross) {
        expect(text).toContain(`up to ${cross.lastA.toLocaleString('en-US')} triangles`);
        expect(text).toContain(`from ${cross.firstB.toLocaleString('en-US')}, Gouraud costs more`);
      } else expect(text).toMatch(/shows no crossover/);
      const here = out.byLevel.find((/** @type {any} */ p) => p.level === 3);
      const said = { a: 'phong costs more', b: 'gouraud costs more', tie: 'within the noise' };
      expect(text).toContain(
        `The current view (level 3, ${here.triangles.toLocaleString('en-US')} triangles): ${said[/** @type {'a'} */ (here.verdict)]}.`,
      );
      expect(text).toMatch(/\(Clock: (timer query|read-back)\.\)/);
      expect(
        await page.$$eval('[data-testid=crossover-table] tr[data-verdict]', (t) => t.length),
      ).toBe(6);
      expect(await page.$$eval('[data-testid=crossover-table] tr.current', (t) => t.length)).toBe(
        1,
      );
      // Two plots, labelled in the page's language, relabelled after a switch.
      await page.waitForFunction(() => document.querySelectorAll('.crossover .uplot').length === 2);
      const label = () => page.$eval('.crossover .uplot .u-label', (e) => e.textContent ?? '');
      expect(await label()).toMatch(/^triangles/);
      await page.click('button.lang');
      await page.waitForFunction(() =>
        document.querySelector('.crossover .uplot .u-label')?.textContent?.startsWith('triângulos'),
      );
      expect(await page.$eval('[data-testid=crossover-verdict]', (e) => e.textContent)).toMatch(
        /^A 256×256 px/,
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
