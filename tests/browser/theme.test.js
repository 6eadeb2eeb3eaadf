/**
 * The light theme (src/app/ui/theme.js) as a lecturer uses it: the header's toggle switches it and
 * the page remembers it over the system's preference (also on the next load, before the first
 * paint); the canvas's picture does not change with it; the editor and a plot follow it; in full
 * screen the stage's text is larger. (axe's contrast check in both themes and languages is in
 * every-page.test.js; whole-page screenshots in the light theme in tests/screens/.)
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';

describe('the light theme', () => {
  it('the toggle switches it and is remembered over the system; the picture stays the same bytes', async () => {
    const { page, errors } = await openPage('page.html?p=blinn-phong&capture');
    try {
      const state = () =>
        page.evaluate(() => ({
          theme: document.documentElement.dataset.theme,
          pressed: document.querySelector('[data-testid=theme]')?.getAttribute('aria-pressed'),
          stored: localStorage.getItem('shading-lab:theme'),
          bg: getComputedStyle(document.documentElement).backgroundColor,
        }));
      expect(await state()).toEqual({
        theme: 'dark',
        pressed: 'false',
        stored: null,
        bg: 'rgb(20, 22, 26)',
      });
      const dark = await captureCanvas(page);
      await page.click('[data-testid=theme]');
      expect(await state()).toEqual({
        theme: 'light',
        pressed: 'true',
        stored: 'light',
        bg: 'rgb(255, 255, 255)',
      });
      await page.evaluate(() => window.__lab.nextFrame());
      const light = await captureCanvas(page);
      expect(Buffer.compare(dark.data, light.data), 'the canvas changed with the theme').toBe(0);
      // The next load: light from the first paint (the inline script), though the system says dark.
      await page.reload({ waitUntil: 'domcontentloaded' });
      expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('light');
      await page.waitForFunction(() => window.__lab?.ready);
      expect((await state()).pressed).toBe('true');
      await page.click('[data-testid=theme]');
      expect((await state()).stored).toBe('dark');
      expect(errors).toEqual([]);
    } finally {
      await page.evaluate(() => localStorage.removeItem('shading-lab:theme')).catch(() => {});
      await page.close();
    }
  });

  it('the editor and a plot follow the system; full screen has larger text', async () => {
    const { page, errors } = await openPage('page.html?p=environment-mapping&capture', {
      colorScheme: 'light',
    });
    try {
      const plotPixels = () =>
        page.$eval('.uplot canvas', (c) => /** @type {HTMLCanvasElement} */ (c).toDataURL());
      await page.waitForFunction(() => document.querySelector('.uplot canvas'));
      const lightPlot = await plotPixels();
      await page.click('[data-testid=edit]');
      await page.waitForFunction(() => document.querySelector('.cm-editor'));
      const editorBg = () => page.$eval('.cm-editor', (e) => getComputedStyle(e).backgroundColor);
      expect(await editorBg()).toBe('rgb(255, 255, 255)');
      await page.emulateMediaFeatures([{ name: 'prefers-color-scheme', value: 'dark' }]);
      await page.waitForFunction(() => document.documentElement.dataset.theme === 'dark');
      // One Dark's background; the plot drawn again in the dark theme's colours.
      expect(await editorBg()).toBe('rgb(40, 44, 52)');
      expect(await plotPixels()).not.toBe(lightPlot);
      await page.emulateMediaFeatures([{ name: 'prefers-color-scheme', value: 'light' }]);
      await page.waitForFunction(() => document.documentElement.dataset.theme === 'light');
      expect(await editorBg()).toBe('rgb(255, 255, 255)');
      expect(await plotPixels()).toBe(lightPlot);
      await page.click('[data-testid=edit]');

      const statusSize = () =>
        page.$eval('.stage .status', (e) => parseFloat(getComputedStyle(e).fontSize));
      const before = await statusSize();
      await page.evaluate(() =>
        /** @type {HTMLElement} */ (document.querySelector('.stage')).requestFullscreen(),
      );
      await page.waitForFunction(() => document.fullscreenElement);
      expect(await statusSize()).toBeGreaterThan(before * 1.3);
      await page.evaluate(() => document.exitFullscreen());
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
