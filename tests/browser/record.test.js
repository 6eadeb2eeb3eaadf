/**
 * The renderer's record (gl/renderer.js) stays true: a student's uniform value written outside
 * the renderer leaves the bound program as the record says, so each view is drawn by its own
 * program whatever the order of the draws; and an item's features are found by value, so a record
 * changed in place after its first draw draws its new variant (app/scene.js, featureCode); a
 * texture unit left holding the target a draw writes is emptied (no feedback loop).
 * Probe page: tests/probe/record.js.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { openPage } from '../support/pages.js';

/** @type {import('puppeteer-core').Page} */
let page;
beforeAll(async () => {
  ({ page } = await openPage('tests/probe/record.html', { waitReady: false }));
  await page.waitForFunction('window.probeReady === true');
});
afterAll(() => page?.close());

describe("the renderer's record", () => {
  it("a student's value for the program not drawn last: each view still drawn by its own program", async () => {
    const r = await page.evaluate(() => window.runUserUniform());
    expect(r.error).toBe(0);
    // Frame 1: left blue (the student's value), right green (the page's).
    expect(r.first).toEqual([
      [0, 0, 255, 255],
      [0, 255, 0, 255],
    ]);
    // Frame 2, drawn right first: the right view is green (its own program), the left red.
    expect(r.second[1], 'the right view was drawn by the left view’s program').toEqual([
      0, 255, 0, 255,
    ]);
    expect(r.second[0]).toEqual([255, 0, 0, 255]);
  });

  it('a features record changed in place draws the variant it now asks for', async () => {
    const r = await page.evaluate(() => window.runMutatedFeatures());
    expect(r.error).toBe(0);
    const [off, on, offAgain] = r.frames;
    expect(on.programs.some((/** @type {string} */ k) => k.includes('TWO_TONE'))).toBe(true);
    expect(off.programs.some((/** @type {string} */ k) => k.includes('TWO_TONE'))).toBe(false);
    // Off: the back face with the front's colours and its stored normal, towards the light
    // (ambient + diffuse = 1, 0.5, 0.15). On: its own blue, the normal turned away from the
    // light (the back ambient alone, 0.3).
    const near = (/** @type {number[]} */ px, /** @type {number[]} */ want) =>
      px.slice(0, 3).every((v, i) => Math.abs(v - want[i] * 255) <= 1.5);
    expect(near(off.pixel, [1, 0.5, 0.15]), `off: ${off.pixel}`).toBe(true);
    expect(near(on.pixel, [0, 0, 0.3]), `TWO_TONE set in place was not drawn: ${on.pixel}`).toBe(
      true,
    );
    expect(offAgain.pixel).toEqual(off.pixel);
    expect(offAgain.programs).toEqual(off.programs);
  });

  it('a unit still holding the target drawn into is emptied: the draw happens (no feedback loop)', async () => {
    const r = await page.evaluate(() => window.runFeedback());
    expect(r.error, 'GL error (INVALID_OPERATION: the feedback loop)').toBe(0);
    expect(r.pixel, 'the draw into the target was skipped').toEqual([255, 255, 255, 255]);
  });
});
