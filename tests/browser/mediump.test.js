/**
 * Emulated mediump (issue 13): this renderer computes mediump in fp32, so the Blinn-Phong page can
 * round the per-fragment model's steps to half (EMULATE_MEDIUMP) to show a phone's fp16. The
 * highlight changes where n·h's half steps show; the per-vertex view and everything away from the
 * highlight do not; no pixel is NaN, even at the panel's largest shininess.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';

/**
 * Per half of the canvas (left: per vertex, right: per fragment), the pixels differing by more
 * than 2 levels, and the largest difference.
 * @param {import('pngjs').PNG} a @param {import('pngjs').PNG} b
 */
function halves(a, b) {
  const out = [
    { off: 0, max: 0 },
    { off: 0, max: 0 },
  ];
  const half = a.width >> 1;
  for (let y = 0; y < a.height; y++)
    for (let x = 0; x < a.width; x++) {
      const i = (y * a.width + x) * 4;
      let d = 0;
      for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(a.data[i + k] - b.data[i + k]));
      const h = out[x < half ? 0 : 1];
      if (d > 2) h.off++;
      h.max = Math.max(h.max, d);
    }
  return out;
}

describe("a phone's mediump, emulated", () => {
  it('rings the per-fragment highlight at high shininess, leaves the per-vertex view alone, no NaN', async () => {
    const { page, errors } = await openPage('page.html?p=blinn-phong&capture&scale=0.5');
    try {
      await page.evaluate(() =>
        window.__lab.update((/** @type {any} */ p) => (p.material.shininess = 400)),
      );
      const highp = await captureCanvas(page);
      await page.evaluate(() => window.__lab.update((/** @type {any} */ p) => (p.mediump = true)));
      const half = await captureCanvas(page);
      const [vertex, fragment] = halves(highp, half);
      expect(vertex.off).toBe(0);
      expect(fragment.off).toBeGreaterThan(20);
      expect(fragment.max).toBeGreaterThan(5);
      // Away from the highlight fp16 changes almost nothing: most of the sphere is the same.
      expect(fragment.off).toBeLessThan((highp.width * highp.height) / 20);
      await page.evaluate(() =>
        window.__lab.update((/** @type {any} */ p) => (p.material.shininess = 2000)),
      );
      expect(await page.evaluate(() => window.__lab.nonFinitePixels())).toBe(0);
      const report = await page.evaluate(() => window.__lab.sceneReport());
      expect(report.programs.map((/** @type {any} */ p) => p.key)).toContain(
        'phong.vert|#define EMULATE_MEDIUMP||phong.frag|#define EMULATE_MEDIUMP',
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
