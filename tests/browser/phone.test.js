/**
 * A slider moved at the bottom of a long panel, on a 390 × 844 phone and at 1280 × 800: the
 * canvas stays in view (whole), the slider is in view and not under it, the value reaches the
 * picture (it changes, and it is the picture a fresh page opened at that value draws), and
 * nothing scrolls sideways.
 */
import { describe, it, expect } from 'vitest';
import { PNG } from 'pngjs';
import { animationFrames, openPage, viewLinkOf } from '../support/pages.js';
import { diffImages, withinThresholds } from '../support/images.js';

const SIZES = [
  { width: 390, height: 844 },
  { width: 1280, height: 800 },
];
const PAGES = ['blinn-phong', 'teapot', 'shading-process'];

/**
 * The canvas as the screen shows it, after a frame drawn now (outside capture mode the drawing
 * buffer is not kept, so it is read from the screen, not from the canvas).
 * @param {import('puppeteer-core').Page} page
 */
async function onScreen(page) {
  await page.evaluate(() => window.__lab.nextFrame());
  const clip = await page.$eval('canvas[data-testid="canvas"]', (c) => {
    const r = c.getBoundingClientRect();
    return { x: r.x + scrollX, y: r.y + scrollY, width: r.width, height: r.height };
  });
  return PNG.sync.read(Buffer.from(await page.screenshot({ clip, captureBeyondViewport: false })));
}

/** The value shown by the panel's last slider (the one the test moves). */
const LAST_SLIDER_VALUE = () => {
  const shown = [...document.querySelectorAll('.lil-controller .lil-slider')].filter(
    (s) => /** @type {HTMLElement} */ (s).offsetParent,
  );
  const row = shown[shown.length - 1]?.closest('.lil-controller');
  return [
    row?.querySelector('.lil-name')?.textContent ?? null,
    /** @type {HTMLInputElement|null|undefined} */ (row?.querySelector('input'))?.value ?? null,
  ];
};

/**
 * Open the light's folder (folded at first, issue 35) as a student does: its title scrolled to
 * and clicked; back when its controls are shown and its opening has ended. Nothing on a page
 * without one.
 * @param {import('puppeteer-core').Page} page
 */
async function openLightFolder(page) {
  const found = await page.evaluateHandle(
    () =>
      /** @type {HTMLElement} */ (
        [...document.querySelectorAll('.lil-gui.lil-closed > .lil-title')].find((t) =>
          /^Light( 1)?$/.test(t.textContent ?? ''),
        ) ?? null
      ),
  );
  const title = /** @type {import('puppeteer-core').ElementHandle<HTMLElement>} */ (found);
  if (!(await title.evaluate((t) => !!t))) return;
  await title.evaluate((t) => t.scrollIntoView({ block: 'nearest' }));
  await title.click();
  // lil-gui starts its 300 ms opening on the next frame: wait for the folder to be open, then
  // for the opening to end.
  await page.waitForFunction((t) => !t.parentElement?.classList.contains('lil-closed'), {}, title);
  await animationFrames(page, 2);
  await page.waitForFunction(() => !document.querySelector('.lil-gui.lil-transition'));
}

describe('the picture stays in view while a slider moves', () => {
  for (const size of SIZES)
    for (const id of PAGES)
      it(`${id} at ${size.width} × ${size.height}: the panel's last slider`, async () => {
        const { page, errors } = await openPage(`page.html?p=${id}&lang=en&scale=0.25`, size);
        try {
          // The light's folder opened as a student opens it (folded at first, issue 35); then
          // the last slider shown in the panel, the farthest down.
          await openLightFolder(page);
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
          const [name, initial] = await page.evaluate(LAST_SLIDER_VALUE);
          const before = await onScreen(page);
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
          // A frame drawn after the last value came: the frames counted above may all be of
          // the drag's earlier values (a loaded machine: CI saw 'sphere divisions = 78: 50988
          // px' against a fresh page at 78).
          await page.evaluate(() => window.__lab.nextFrame());
          const [, value] = await page.evaluate(LAST_SLIDER_VALUE);
          const after = await onScreen(page);
          expect(during.canvasHeight).toBeGreaterThan(100);
          expect(during.canvasTop, JSON.stringify(during)).toBeGreaterThanOrEqual(0);
          expect(during.canvasBottom, JSON.stringify(during)).toBeLessThanOrEqual(during.viewport);
          expect(during.sliderVisible, JSON.stringify(during)).toBe(true);
          expect(during.sideways).toBeLessThanOrEqual(0);
          // The value reaches the picture: the slider moved, the picture changed (measured: 12 %
          // to 31 % of its pixels), and it is what a fresh page at the same size draws with that
          // value (the view link carries it): the same pixels, not a stale or other value's.
          expect(value, `${name}`).not.toBe(initial);
          const changed = diffImages(before, after);
          expect(changed.ratio, `${name}: ${initial} -> ${value}`).toBeGreaterThan(0.05);
          const fresh = await openPage(await viewLinkOf(page), size);
          try {
            await openLightFolder(fresh.page);
            expect(await fresh.page.evaluate(LAST_SLIDER_VALUE)).toEqual([name, value]);
            const same = diffImages(after, await onScreen(fresh.page));
            expect(withinThresholds(same), `${name} = ${value}: ${same.diffPixels} px`).toBe(true);
            expect(fresh.errors).toEqual([]);
          } finally {
            await fresh.page.close();
          }
          expect(errors).toEqual([]);
        } finally {
          await page.close();
        }
      });
});
