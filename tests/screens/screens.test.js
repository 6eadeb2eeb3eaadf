/**
 * Every page, in capture mode, against its reference PNG. Any console error, page error, WebGL
 * error or shader failure fails the page's test. Each capture is also checked for building only
 * what it draws (support/minimal.js), with WebGL witnessed from outside the site.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas, matchReference } from '../support/images.js';
import { captures } from './captures.js';
import { expectMinimal } from '../support/minimal.js';

// Captures run concurrently (up to maxConcurrency, the CPU count): each page is independent.
describe.concurrent('screenshots of every page', () => {
  it('the page list yields captures', () => {
    expect(captures.length).toBeGreaterThanOrEqual(2);
  });

  for (const c of captures) {
    it(c.name, async () => {
      const { page, errors } = await openPage(c.path, { trace: true });
      try {
        const state = await page.evaluate(() => ({
          error: window.__lab.error,
          frames: window.__lab.frames,
        }));
        expect(state.error).toBeNull();
        expect(state.frames).toBeGreaterThan(0);
        // Only what the scene draws, and a redraw that repeats nothing (before the probe below).
        await expectMinimal(page, c.name);
        // No NaN or infinity anywhere in the frame (read back from a float target).
        expect(await page.evaluate(() => window.__lab.nonFinitePixels())).toBe(0);
        const img = await captureCanvas(page);
        expect(errors).toEqual([]);
        const r = matchReference(img, c.name);
        expect(r.ok, r.message).toBe(true);
      } finally {
        await page.close();
      }
    });
  }
});
