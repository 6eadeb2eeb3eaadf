/**
 * A slider moved at the bottom of a long panel, on a 390 × 844 phone and at 1280 × 800: the
 * canvas stays in view (whole), the slider is in view and not under it, the value reaches the
 * picture, and nothing scrolls sideways.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

const SIZES = [
  { width: 390, height: 844 },
  { width: 1280, height: 800 },
];
const PAGES = ['blinn-phong', 'teapot', 'shading-process'];

describe('the picture stays in view while a slider moves', () => {
  for (const size of SIZES)
    for (const id of PAGES)
      it(`${id} at ${size.width} × ${size.height}: the panel's last slider`, async () => {
        const { page, errors } = await openPage(`page.html?p=${id}&lang=en&scale=0.25`, size);
        try {
          // The last slider shown in the panel (folders open by default), the farthest down.
          const slider = await page.evaluateHandle(() => {
            const shown = [...document.querySelectorAll('.lil-controller .lil-slider')].filter(
              (s) => /** @type {HTMLElement} */ (s).offsetParent,
            );
            return /** @type {HTMLElement} */ (shown[shown.length - 1]);
          });
          const el = /** @type {import('puppeteer-core').ElementHandle<HTMLElement>} */ (slider);
          // Scrolled to as a student would: just far enough to see it.
          await el.evaluate((e) => e.scrollIntoView({ block: 'nearest' }));
          const box = await el.boundingBox();
          if (!box) throw new Error('no slider');
          const frames = await page.evaluate(() => window.__lab.frames);
          const y = box.y + box.height / 2;
          await page.mouse.move(box.x + box.width * 0.2, y);
          await page.mouse.down();
          await page.mouse.move(box.x + box.width * 0.6, y, { steps: 4 });
          const during = await page.evaluate(
            ([x, yy]) => {
              const canvas = /** @type {HTMLElement} */ (document.querySelector('canvas'));
              const r = canvas.getBoundingClientRect();
              const under = document.elementFromPoint(x, yy);
              return {
                canvasTop: r.top,
                canvasBottom: r.bottom,
                canvasHeight: r.height,
                viewport: innerHeight,
                sliderVisible: !!under?.closest('.lil-slider'),
                sideways:
                  document.documentElement.scrollWidth - document.documentElement.clientWidth,
              };
            },
            [box.x + box.width * 0.6, y],
          );
          await page.mouse.up();
          await page.waitForFunction((n) => window.__lab.frames > n, {}, frames);
          expect(during.canvasHeight).toBeGreaterThan(100);
          expect(during.canvasTop, JSON.stringify(during)).toBeGreaterThanOrEqual(0);
          expect(during.canvasBottom, JSON.stringify(during)).toBeLessThanOrEqual(during.viewport);
          expect(during.sliderVisible, JSON.stringify(during)).toBe(true);
          expect(during.sideways).toBeLessThanOrEqual(0);
          expect(errors).toEqual([]);
        } finally {
          await page.close();
        }
      });
});
