/**
 * FRAGMENT_POSITION (dense meshes) recovers the eye-space position from the window position and
 * depth instead of interpolating it: the two must render the same teapot.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

describe('lit shader, dense-mesh variant', () => {
  it('recovering the position per fragment matches interpolating it', async () => {
    const { page, errors } = await openPage('tests/probe/bench.html', { waitReady: false });
    try {
      await page.waitForFunction('window.benchReady === true');
      // Fresh pages: the probe's canvas keeps the context attributes of its first use.
      const a = await page.evaluate(() => window.renderTeapot({ level: 12, dense: false }));
      await page.reload();
      await page.waitForFunction('window.benchReady === true');
      const b = await page.evaluate(() => window.renderTeapot({ level: 12, dense: true }));
      let lit = 0;
      let off = 0;
      for (let i = 0; i < a.length; i += 4) {
        if (a[i] + a[i + 1] + a[i + 2] > 60) lit++;
        const d = Math.max(
          Math.abs(a[i] - b[i]),
          Math.abs(a[i + 1] - b[i + 1]),
          Math.abs(a[i + 2] - b[i + 2]),
        );
        if (d > 2) off++;
      }
      expect(lit).toBeGreaterThan(10000);
      expect(off / lit).toBeLessThan(0.001);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
