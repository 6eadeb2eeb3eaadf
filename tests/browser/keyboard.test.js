/**
 * Keyboard and presentation (that Tab reaches every control of every page, with a visible focus,
 * is checked in every-page.test.js): the canvas turns with the arrow keys; in full screen a presentation clicker's keys (PageDown/PageUp,
 * the arrows) move through the lecture in place, still in full screen; a student who asks for
 * reduced motion gets a still playground.
 */
import { describe, it, expect } from 'vitest';
import { animationFrames, openPage } from '../support/pages.js';
import { readyPages } from '../../src/course.js';

describe('keyboard', () => {
  it('the focused canvas turns with the arrow keys, zooms with + and -, resets with 0', async () => {
    const { page, errors } = await openPage('page.html?p=teapot&lang=en&scale=0.25');
    try {
      await page.focus('canvas');
      const state = () => page.evaluate(() => ({ ...window.__lab.orbit.state }));
      const start = await state();
      const frames = await page.evaluate(() => window.__lab.frames);
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('+');
      await page.waitForFunction((n) => window.__lab.frames > n, {}, frames);
      const moved = await state();
      // As a drag to the right: the scene turns right (the orbit yaw goes down).
      expect(moved.yaw).toBeCloseTo(start.yaw - Math.PI / 15, 9);
      expect(moved.distance).toBeLessThan(start.distance);
      await page.keyboard.press('0');
      expect(await state()).toEqual(start);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('presenting', () => {
  const order = readyPages().map((p) => p.id);

  it('in full screen, PageDown/PageUp and the arrows move through the lecture in place', async () => {
    const { page, errors } = await openPage(`page.html?p=${order[0]}&lang=en&scale=0.25`);
    try {
      const where = () =>
        page.evaluate(() => ({
          page: window.__lab.page,
          full: document.fullscreenElement?.className ?? null,
          url: new URLSearchParams(location.search).get('p'),
          title: document.querySelector('h1')?.textContent,
          error: window.__lab.error,
          status: document.querySelector('.status')?.textContent ?? '',
        }));
      /** Press `key` and wait for page `id` to draw its first frame. */
      const press = async (
        /** @type {import('puppeteer-core').KeyInput} */ key,
        /** @type {string} */ id,
      ) => {
        const frames = await page.evaluate(() => window.__lab.frames);
        await page.keyboard.press(key);
        await page.waitForFunction(
          (want, n) => window.__lab.page === want && window.__lab.frames > n,
          {},
          id,
          frames,
        );
        return where();
      };
      await page.keyboard.press('f');
      await page.waitForFunction(() => document.fullscreenElement);
      // At the first page, "previous" stays.
      await page.keyboard.press('PageUp');
      await animationFrames(page, 5);
      expect((await where()).page).toBe(order[0]);
      const second = await press('PageDown', order[1]);
      const title = readyPages()[1].title.en;
      expect(second).toEqual({
        page: order[1],
        full: 'stage',
        url: order[1],
        title,
        error: null,
        status: '',
      });
      expect((await press('ArrowRight', order[2])).full).toBe('stage');
      expect((await press('ArrowLeft', order[1])).page).toBe(order[1]);
      expect((await press('PageUp', order[0])).full).toBe('stage');
      // The browser's back button goes back through the pages shown.
      const frames = await page.evaluate(() => window.__lab.frames);
      await page.evaluate(() => history.back());
      await page.waitForFunction(
        (want, n) => window.__lab.page === want && window.__lab.frames > n,
        {},
        order[1],
        frames,
      );
      // Out of full screen the keys scroll as usual: no page change.
      await page.keyboard.press('f');
      await page.waitForFunction(() => !document.fullscreenElement);
      await page.keyboard.press('PageDown');
      await animationFrames(page, 5);
      expect((await where()).page).toBe(order[1]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
  // Every page reached in place draws with no error: scene.test.js's tour checks that, with the
  // editor open, on the same switch the keys use.
});

describe('reduced motion', () => {
  it('the playground starts paused, and says so', async () => {
    const { page, errors } = await openPage('page.html?p=playground&lang=en&scale=0.25', {
      waitReady: false,
    });
    try {
      await page.emulateMediaFeatures([{ name: 'prefers-reduced-motion', value: 'reduce' }]);
      await page.reload();
      await page.waitForFunction('window.__lab && window.__lab.ready');
      await animationFrames(page, 5);
      const frames = await page.evaluate(() => window.__lab.frames);
      await animationFrames(page, 20);
      expect(await page.evaluate(() => window.__lab.frames)).toBe(frames);
      expect(await page.evaluate(() => window.__lab.view.clock.time)).toBe(0);
      expect(await page.$eval('[data-testid=reduced-motion]', (e) => e.textContent)).toMatch(
        /reduced motion/,
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
