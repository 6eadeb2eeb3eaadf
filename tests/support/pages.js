/**
 * Open a page in capture mode, collect console errors and page errors, wait for its frame.
 */
import puppeteer from 'puppeteer-core';
import { inject } from 'vitest';

/** @type {import('puppeteer-core').Browser|null} */
let browser = null;

export async function getBrowser() {
  if (!browser || !browser.connected) {
    browser = await puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint') });
  }
  return browser;
}

/**
 * @param {string} path  e.g. 'page.html?p=blinn-phong&capture'
 * @param {{ width?: number, height?: number, waitReady?: boolean }} [opts]
 */
export async function openPage(path, { width = 1280, height = 900, waitReady = true } = {}) {
  const b = await getBrowser();
  const page = await b.newPage();
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  /** @type {string[]} */
  const errors = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()}`));
  await page.goto(new URL(path, inject('baseUrl')).href, { waitUntil: 'load' });
  if (waitReady) {
    await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
      timeout: 60_000,
    });
  }
  return { page, errors };
}
