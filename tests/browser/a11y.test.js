/**
 * Accessibility of the index and every page, in both languages: axe-core (injected into the page) finds no
 * serious or critical violation of WCAG 2 A/AA.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';
import { readyPages } from '../../src/course.js';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/**
 * Run axe on the page as it is; the serious and critical violations, one line each.
 * @param {import('puppeteer-core').Page} page
 */
async function seriousViolations(page) {
  if (!(await page.evaluate(() => 'axe' in window))) await page.evaluate(AXE);
  /** @type {{ id: string, impact: string, help: string, nodes: { target: string[] }[] }[]} */
  const violations = await page.evaluate(async () => {
    const r = await /** @type {any} */ (window).axe.run(document, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
    });
    return r.violations.map((/** @type {any} */ v) => ({
      id: v.id,
      impact: v.impact,
      help: v.help,
      nodes: v.nodes.map((/** @type {any} */ n) => ({ target: n.target })),
    }));
  });
  return violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map(
      (v) =>
        `${v.impact} ${v.id}: ${v.help} (${v.nodes.map((n) => n.target.join(' ')).join(', ')})`,
    );
}

const PAGES = ['index.html', ...readyPages().map((p) => `page.html?p=${p.id}`)];

// One page load a page: axe runs in Portuguese, then again after the language switch (the
// header's button, as a student would), in English.
describe.concurrent('accessibility (axe-core): no serious or critical violation', () => {
  for (const path of PAGES) {
    it(path, async () => {
      const sep = path.includes('?') ? '&' : '?';
      // At a quarter of the pixels: axe reads the page, not the picture.
      const { page, errors } = await openPage(`${path}${sep}lang=pt&scale=0.25`, {
        width: 1280,
        height: 800,
        waitReady: path !== 'index.html',
      });
      try {
        expect(['pt', ...(await seriousViolations(page))]).toEqual(['pt']);
        await page.click('header button.lang');
        await page.waitForFunction(() => document.documentElement.lang === 'en');
        expect(['en', ...(await seriousViolations(page))]).toEqual(['en']);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
  }
});
