/**
 * The suite is only as good as its determinism and its thresholds:
 * - three captures of the same page in a row are identical;
 * - a 10% change of one lighting term (ambient, diffuse, specular) fails the comparison.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas, diffImages, withinThresholds } from '../support/images.js';

const PATH = 'page.html?p=blinn-phong&capture&preset=studio';

describe('screenshot stability', () => {
  it('three runs in a row give the same pixels', async () => {
    const shots = [];
    for (let i = 0; i < 3; i++) {
      const { page, errors } = await openPage(PATH);
      shots.push(await captureCanvas(page));
      expect(errors).toEqual([]);
      await page.close();
    }
    expect(Buffer.compare(shots[0].data, shots[1].data)).toBe(0);
    expect(Buffer.compare(shots[1].data, shots[2].data)).toBe(0);
  });

  for (const term of ['ambient', 'diffuse', 'specular']) {
    it(`a 10% change of the ${term} term fails the comparison`, async () => {
      const { page } = await openPage(PATH);
      try {
        const base = await captureCanvas(page);
        await page.evaluate(
          (k) =>
            window.__lab.update((/** @type {any} */ p) => {
              for (let i = 0; i < 3; i++) p.light[k][i] *= 0.9;
            }),
          term,
        );
        const changed = await captureCanvas(page);
        const d = diffImages(changed, base);
        expect(d.diffPixels).toBeGreaterThan(0);
        expect(withinThresholds(d), `${d.diffPixels} pixels differ`).toBe(false);
      } finally {
        await page.close();
      }
    });
  }
});
