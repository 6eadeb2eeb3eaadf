/**
 * Every page, in capture mode, against its reference PNG; every page of the course has at least
 * one capture, and every reference file of the renderer in use belongs to one (no orphans). A few
 * pages also in the light theme, as whole pages (captures.js lightCaptures), their canvas the
 * same as in the dark theme's capture. Any
 * console error, page error, WebGL error or shader failure fails the page's test. Each capture is
 * also checked for building only what it draws (support/minimal.js), with WebGL witnessed from
 * outside the site.
 */
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import {
  captureCanvas,
  diffImages,
  matchReference,
  REF_DIR,
  withinThresholds,
} from '../support/images.js';
import { captures, lightCaptures } from './captures.js';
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
    const names = [...captures, ...lightCaptures].map((c) => `${c.name}.png`);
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

  for (const c of lightCaptures) {
    it(c.name, async () => {
      const { page, errors } = await openPage(c.path, {
        colorScheme: 'light',
        waitReady: c.canvas !== null,
      });
      try {
        await page.waitForFunction(() => document.documentElement.dataset.theme === 'light');
        if (c.canvas) {
          expect(await page.evaluate(() => window.__lab.error)).toBeNull();
          // The picture is the lecture's in either theme: the same bytes drawn again in the dark
          // one, and within the thresholds of the dark capture's reference (read, never written).
          const light = await captureCanvas(page);
          await page.emulateMediaFeatures([{ name: 'prefers-color-scheme', value: 'dark' }]);
          await page.waitForFunction(() => document.documentElement.dataset.theme === 'dark');
          await page.evaluate(() => window.__lab.nextFrame());
          const dark = await captureCanvas(page);
          expect(Buffer.compare(light.data, dark.data), 'the canvas differs by theme').toBe(0);
          const ref = PNG.sync.read(readFileSync(join(REF_DIR, `${c.canvas}.png`)));
          expect(withinThresholds(diffImages(light, ref)), `${c.canvas} in the light theme`).toBe(
            true,
          );
          await page.emulateMediaFeatures([{ name: 'prefers-color-scheme', value: 'light' }]);
          await page.waitForFunction(() => document.documentElement.dataset.theme === 'light');
        }
        await page.evaluate(() => document.fonts.ready.then(() => null));
        // The switches back and forth start lil-gui's 300 ms border-colour transition on its
        // folders' titles: the picture is taken when every running transition has ended.
        await page.evaluate(() =>
          Promise.all(document.getAnimations().map((a) => a.finished)).then(() => null),
        );
        // The whole page down to 1500 px (header, picture, panel, the text's start; below it, more
        // of the same text at a megabyte a reference).
        const height = await page.evaluate(() => document.documentElement.scrollHeight);
        const shot = PNG.sync.read(
          Buffer.from(
            await page.screenshot({
              type: 'png',
              clip: { x: 0, y: 0, width: 1280, height: Math.min(height, 1500) },
              captureBeyondViewport: true,
            }),
          ),
        );
        expect(errors).toEqual([]);
        const r = matchReference(shot, c.name);
        expect(r.ok, r.message).toBe(true);
      } finally {
        await page.close();
      }
    });
  }
});
