/**
 * Every page, once each (one load a page shares every check that needs only the page as it
 * opens):
 * - accessibility in both languages: axe-core (injected into the page) finds no serious or
 *   critical violation of WCAG 2 A/AA; in the light theme too (src/app/ui/theme.js), switched in the
 *   same load as the system's preference would, its colour contrast in both languages;
 * - in Portuguese, no decimal written with a point;
 * - "link to this view" gives a link that decodes, and the link opens the page without a message;
 * - Tab alone reaches every control, and each shows a visible focus (support/keyboard.js).
 */
import { describe, it, expect } from 'vitest';
import { openPage, viewLinkOf } from '../support/pages.js';
import { tabWalk } from '../support/keyboard.js';
import { seriousViolations } from '../support/axe.js';
import { readyPages } from '../../src/course.js';
import { decodeView } from '../../src/app/host/viewLink.js';

/**
 * Text in Portuguese that writes a decimal with a point: "0.5", "2.25" (a point followed by
 * exactly three digits, after a digit other than a lone 0, is the thousands separator, as in
 * "65.536"). Code, the editor and the panel's inputs are not prose. Whatever has been written by
 * the time it runs (a measurement may not have come yet): it finds, it does not prove absent.
 * @param {import('puppeteer-core').Page} page
 */
function pointDecimals(page) {
  return page.evaluate(() => {
    /** @type {string[]} */
    const out = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const e = n.parentElement;
      if (!e || e.closest('code, pre, textarea, script, style, .cm-editor, td.code')) continue;
      const m = (n.textContent ?? '').match(/(?<![\d.])0\.\d|\d\.(?!\d{3}(?!\d))\d/);
      if (m) out.push(`${e.tagName.toLowerCase()}: “${(n.textContent ?? '').trim().slice(0, 80)}”`);
    }
    return out;
  });
}

const PAGES = ['index.html', ...readyPages().map((p) => `page.html?p=${p.id}`)];

// One page load a page: axe runs in Portuguese; the view link is taken; axe runs again after the
// language switch (the header's button, as a student would), in English, and Tab walks the page.
// Then the system asks for the light theme (the page follows it live): axe's contrast check in
// English, and in Portuguese after the switch back (the theme changes colours only: the other
// rules' findings cannot differ). Then the link opens.
describe.concurrent(
  'every page: accessible in both languages and by keyboard, and its view link opens it',
  () => {
    for (const path of PAGES) {
      // Four minutes: two loads, four axe runs and a Tab walk; the heaviest pages (buffers, lab,
      // orange measure on load) took more than the suite's two minutes with the machine ten times
      // oversubscribed (load 22 on 2 CPUs, 2026-12-22), with or without the service worker.
      it(
        path,
        async () => {
          const sep = path.includes('?') ? '&' : '?';
          const index = path === 'index.html';
          // At a quarter of the pixels: axe reads the page, not the picture.
          const { page, errors } = await openPage(`${path}${sep}lang=pt&scale=0.25`, {
            width: 1280,
            height: 800,
            waitReady: !index,
          });
          let link = '';
          try {
            expect(['pt', ...(await seriousViolations(page))]).toEqual(['pt']);
            expect(['pt', ...(await pointDecimals(page))]).toEqual(['pt']);
            if (!index) {
              link = await viewLinkOf(page);
              const decoded = decodeView(new URL(link).hash);
              expect([path, decoded.present && decoded.ok]).toEqual([path, true]);
            }
            await page.click('header button.lang');
            await page.waitForFunction(() => document.documentElement.lang === 'en');
            expect(['en', ...(await seriousViolations(page))]).toEqual(['en']);
            const keys = await tabWalk(page);
            // (The message names what was missed, for a report that keeps only its first line.)
            expect(
              { path, missing: keys.missing, invisible: keys.invisible },
              `Tab walk on ${path}: ${JSON.stringify(keys)}`,
            ).toEqual({
              path,
              missing: [],
              invisible: [],
            });
            expect(keys.total).toBeGreaterThan(2);
            await page.emulateMediaFeatures([{ name: 'prefers-color-scheme', value: 'light' }]);
            await page.waitForFunction(() => document.documentElement.dataset.theme === 'light');
            expect(['en light', ...(await seriousViolations(page, ['color-contrast']))]).toEqual([
              'en light',
            ]);
            await page.click('header button.lang');
            await page.waitForFunction(() => document.documentElement.lang === 'pt-BR');
            expect(['pt light', ...(await seriousViolations(page, ['color-contrast']))]).toEqual([
              'pt light',
            ]);
            expect(errors).toEqual([]);
          } finally {
            await page.close();
          }
          if (index) return;
          const b = await openPage(link.slice(link.indexOf('page.html')));
          try {
            const status = await b.page.$eval('.status', (e) => e.textContent ?? '');
            expect([path, status, b.errors]).toEqual([path, '', []]);
          } finally {
            await b.page.close();
          }
        },
        240_000,
      );
    }
  },
);
