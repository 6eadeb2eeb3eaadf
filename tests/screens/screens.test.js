/**
 * Every page, in capture mode, against its reference PNG; every page of the course has at least
 * one capture, and every reference file of the renderer in use belongs to one (no orphans). Any
 * console error, page error, WebGL error or shader failure fails the page's test. Each capture is
 * also checked for building only what it draws (support/minimal.js), with WebGL witnessed from
 * outside the site.
 */
import { existsSync, readdirSync } from 'node:fs';
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas, matchReference, REF_DIR } from '../support/images.js';
import { captures } from './captures.js';
import { expectMinimal } from '../support/minimal.js';
import { pages, readyPages } from '../../src/course.js';

// Captures run concurrently (up to maxConcurrency, the CPU count): each page is independent.
describe.concurrent('screenshots of every page', () => {
  it("every page of the course has a capture, and every reference of this renderer is a capture's", () => {
    // Every page with a module is captured at least once; a page without one (the reading, a
    // section still "coming") has nothing to draw. Nothing else is captured. The course's pages:
    // the lecture's list and whatever else readyPages() serves.
    const course = new Map([...pages, ...readyPages()].map((p) => [p.id, p]));
    const captured = new Set(captures.map((c) => c.page));
    const drawn = [...course.values()].filter((p) => p.load).map((p) => p.id);
    expect(drawn.length).toBeGreaterThanOrEqual(2);
    const none = drawn.filter((id) => !captured.has(id));
    expect(none.length, `pages with no capture: ${none.join(', ')}`).toBe(0);
    const stray = [...captured].filter((id) => !drawn.includes(id));
    expect(stray.length, `captures of no page: ${stray.join(', ')}`).toBe(0);
    const names = captures.map((c) => `${c.name}.png`);
    expect(new Set(names).size, 'two captures of one name').toBe(names.length);
    // tests/screens/ref/<renderer>/ holds one PNG a capture and nothing else: a reference no
    // capture compares with (a capture renamed or dropped) is an orphan, and fails here.
    const refs = existsSync(REF_DIR) ? readdirSync(REF_DIR).sort() : [];
    const orphans = refs.filter((f) => !names.includes(f));
    expect(orphans.length, `in ${REF_DIR}, no capture's: ${orphans.join(', ')}`).toBe(0);
    // (A capture with no reference fails its own test below.)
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
