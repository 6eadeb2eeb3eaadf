/**
 * Defaults on the front (app/defaults.js), measured again here on the renderer the suite runs on:
 * each page opens on its claimed default and says so; a default on the front is within 1/255 of
 * the page at its finest setting and the ladder's step below is not; a default coarser on purpose
 * is indeed over, and the cheapest setting its note names is within (and the step below it not).
 * The test fails when a page's default, its note or its picture moves away from its claim.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import {
  DEFAULT_CLAIMS,
  WITHIN_SHARE,
  defaultNote,
  interiorError,
  stepBelow,
} from '../../src/app/defaults.js';

describe.concurrent("each page's default against the reference", () => {
  for (const c of DEFAULT_CLAIMS) {
    it(`${c.page}: ${c.param} ${c.value}`, async () => {
      /** The page's canvas at `value` (its default when undefined), with no message. */
      const shot = async (/** @type {number|undefined} */ value) => {
        const q = value === undefined ? '' : `&${c.param}=${value}`;
        const { page, errors } = await openPage(`page.html?p=${c.page}&capture&lang=en${q}`);
        try {
          const seen = await page.evaluate(
            (k) => ({
              value: window.__lab.view.params[k],
              note: document.querySelector('[data-testid=default-note]')?.textContent,
              status: document.querySelector('.stage .status')?.textContent,
              error: window.__lab.error,
            }),
            c.param,
          );
          expect(seen).toEqual({
            value: value ?? c.value,
            note: defaultNote(c).en,
            status: '',
            error: null,
          });
          const img = await captureCanvas(page);
          expect(errors).toEqual([]);
          return img;
        } finally {
          await page.close();
        }
      };
      const ref = await shot(c.finest);
      /** Share of the interior over 1/255 at `value`. */
      const over = async (/** @type {number|undefined} */ value) => {
        const img = await shot(value);
        return interiorError(img.data, ref.data, ref.width, ref.height).share;
      };
      const atDefault = await over(undefined);
      if (c.within === c.value) {
        expect(atDefault).toBeLessThanOrEqual(WITHIN_SHARE);
        expect(await over(stepBelow(c.value))).toBeGreaterThan(WITHIN_SHARE);
        return;
      }
      // Coarser on purpose: over the rule (and over what its note says, if it says a share).
      expect(atDefault).toBeGreaterThan(Math.max(WITHIN_SHARE, c.overAtDefault ?? 0));
      if (c.within === null) {
        expect(await over(stepBelow(c.finest))).toBeGreaterThan(WITHIN_SHARE);
      } else if (c.within !== undefined) {
        expect(await over(c.within)).toBeLessThanOrEqual(WITHIN_SHARE);
        expect(await over(stepBelow(c.within))).toBeGreaterThan(WITHIN_SHARE);
      }
    });
  }
});
