/**
 * Defaults on the front (app/defaults.js), measured again here on the renderer the suite runs on:
 * each page opens on its claimed default and says so; a default on the front is within 1/255 of
 * the page at its finest setting and the ladder's step below is not; a default coarser on purpose
 * is indeed over, and the cheapest setting its note names is within (and the step below it not).
 * The test fails when a page's default, its note or its picture moves away from its claim.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import {
  DEFAULT_CLAIMS,
  WITHIN_SHARE,
  defaultNote,
  interiorError,
  stepBelow,
} from '../../src/app/measure/defaults.js';

// One load a claim: the page opens on its default (what it says is checked there), and the other
// settings are chosen in its panel as a student does, each drawn and read once (a load a setting
// cost three loads more a claim). Chosen in the panel, each of these settings drew the very bytes
// its URL parameter opens on, on both renderers (probed on 2026-12-21); site.test.js checks that
// property for the panel's "lecture" values.
describe.concurrent("each page's default against the reference", () => {
  for (const c of DEFAULT_CLAIMS) {
    it(`${c.page}: ${c.param} ${c.value}`, async () => {
      const { page, errors } = await openPage(`page.html?p=${c.page}&capture&lang=en`);
      try {
        /** What the page shows: the knob's value, its note, its status line and any failure. */
        const seen = () =>
          page.evaluate(
            (k) => ({
              value: window.__lab.view.params[k],
              note: document.querySelector('[data-testid=default-note]')?.textContent,
              status: document.querySelector('.stage .status')?.textContent,
              error: window.__lab.error,
            }),
            c.param,
          );
        const expected = (/** @type {number} */ value) => ({
          value,
          note: defaultNote(c).en,
          status: '',
          error: null,
        });
        expect(await seen()).toEqual(expected(c.value));
        /** The canvas at each setting drawn so far (the default: as the page opened). */
        const shots = new Map([[c.value, await captureCanvas(page)]]);
        /** The canvas at `value`, chosen in the panel, with no message. */
        const shot = async (/** @type {number} */ value) => {
          if (!shots.has(value)) {
            await setControl(page, c.label.en, value);
            await page.evaluate(() => window.__lab.nextFrame());
            expect(await seen()).toEqual(expected(value));
            shots.set(value, await captureCanvas(page));
          }
          return /** @type {import('pngjs').PNG} */ (shots.get(value));
        };
        const ref = await shot(c.finest);
        /** Share of the interior over 1/255 at `value`. */
        const over = async (/** @type {number} */ value) =>
          interiorError((await shot(value)).data, ref.data, ref.width, ref.height).share;
        const atDefault = await over(c.value);
        if (c.within === c.value) {
          expect(atDefault).toBeLessThanOrEqual(WITHIN_SHARE);
          expect(await over(stepBelow(c.value))).toBeGreaterThan(WITHIN_SHARE);
        } else {
          // Coarser on purpose: over the rule (and over what its note says, if it says a share).
          expect(atDefault).toBeGreaterThan(Math.max(WITHIN_SHARE, c.overAtDefault ?? 0));
          if (c.within === null) {
            expect(await over(stepBelow(c.finest))).toBeGreaterThan(WITHIN_SHARE);
          } else if (c.within !== undefined) {
            expect(await over(c.within)).toBeLessThanOrEqual(WITHIN_SHARE);
            expect(await over(stepBelow(c.within))).toBeGreaterThan(WITHIN_SHARE);
          }
        }
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }
});
