/**
 * Open a page in capture mode, collect console errors and page errors, wait for its frame.
 *
 * Test files run in parallel against one shared browser; each file gets its own browser context
 * (its own localStorage, cookies and cache), so one file's stored edits or language choice never
 * reach another's pages, while pages opened by the same file share storage as one user's tabs do.
 *
 * Tabs are reused: a page's `close()` leaves its document for about:blank and puts the tab back
 * in its file's pool, and the next `openPage` navigates it. A new tab costs the browser and a new
 * renderer process about 0.4 s of CPU on these machines (measured: a capture 1.33 s sequential in
 * new tabs, 0.89 s in one tab), the largest share of a page load after the scene itself. Nothing
 * of a test stays in a reused tab: the document is new, the listeners, the WebGL witness and the
 * emulated media are removed or reset. A page opened with `before` (request interception, scripts
 * of its own) gets a tab of its own, closed for good.
 */
import puppeteer from 'puppeteer-core';
import { inject } from 'vitest';
import { installGlTrace } from './glTrace.js';

/** @type {import('puppeteer-core').Browser|null} */
let browser = null;
/** @type {import('puppeteer-core').BrowserContext|null} */
let context = null;
/** @type {import('puppeteer-core').Page[]} */
let idle = [];
/** @type {WeakMap<import('puppeteer-core').Page, () => Promise<void>>} */
const realClose = new WeakMap();
/** @type {WeakMap<import('puppeteer-core').Page, import('puppeteer-core').Page['click']>} */
const realClick = new WeakMap();

/**
 * What the page showed of `selector` when a click on it failed: puppeteer's "not clickable" says
 * only that no box of the element was inside the viewport (seen once, under load, on a button
 * that is always there), so the error carries the element's boxes and the viewport's state.
 * @param {import('puppeteer-core').Page} page @param {string} selector
 */
async function clickState(page, selector) {
  return page
    .evaluate((sel) => {
      const all = document.querySelectorAll(sel);
      const e = all[0];
      const style = e && getComputedStyle(e);
      return {
        matches: all.length,
        rects: e ? [...e.getClientRects()].map((r) => [r.x, r.y, r.width, r.height]) : null,
        display: style?.display,
        visibility: style?.visibility,
        viewport: [document.documentElement.clientWidth, document.documentElement.clientHeight],
        inner: [innerWidth, innerHeight],
        scroll: [scrollX, scrollY],
        ready: document.readyState,
        visible: document.visibilityState,
        lab: {
          ready: window.__lab?.ready,
          lost: window.__lab?.contextLost,
          page: window.__lab?.page,
        },
      };
    }, selector)
    .catch((/** @type {unknown} */ e) => `unreadable: ${String(e)}`);
}

/** This test file's browser context in the shared browser (made on first use). */
export async function getContext() {
  if (!browser || !browser.connected) {
    browser = await puppeteer.connect({ browserWSEndpoint: inject('wsEndpoint') });
    context = null;
  }
  if (!context || context.closed) {
    context = await browser.createBrowserContext();
    idle = [];
  }
  return context;
}

/**
 * A tab in a window of its own: tabs sharing a window are hidden behind the front one and get no
 * animation frames, so pages opened at once (concurrent tests) would wait for ever.
 */
export async function newTab() {
  return (await getContext()).newPage({ type: 'window' });
}

/** A tab of this file's context: an idle one when there is one, else a new one. */
async function takeTab() {
  await getContext();
  for (let p = idle.pop(); p; p = idle.pop()) if (!p.isClosed()) return { page: p, reused: true };
  return { page: await newTab(), reused: false };
}

/**
 * @param {string} path  e.g. 'page.html?p=blinn-phong&capture'
 * @param {{ width?: number, height?: number, waitReady?: boolean, reducedMotion?: boolean,
 *   colorScheme?: 'dark'|'light', trace?: boolean,
 *   before?: (page: import('puppeteer-core').Page) => Promise<void> }} [opts]
 *   reducedMotion: the system asks for reduced motion (the playground starts paused);
 *   colorScheme: the system's preferred theme, dark unless asked (the site's own theme, which
 *   the suite was written for; headless Chromium would say light);
 *   trace: WebGL calls witnessed from outside the site (glTrace.js), as window.__glTrace;
 *   before: run before the page loads (a request intercepted: a missing file); the tab is new
 *   and is closed for good by `close()`
 */
export async function openPage(
  path,
  {
    width = 1280,
    height = 900,
    waitReady = true,
    reducedMotion = false,
    colorScheme = 'dark',
    trace = false,
    before,
  } = {},
) {
  const { page } = before ? { page: await newTab() } : await takeTab();
  // A test that replaces a file's response must see its request: past the site's service
  // worker (registered by a real page of this file's context, src/app/host/offline.js), which would
  // answer from its cache.
  if (before) {
    await page.setBypassServiceWorker(true);
    await before(page);
  }
  const traceScript = trace ? await page.evaluateOnNewDocument(installGlTrace) : null;
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  await page.emulateMediaFeatures([
    { name: 'prefers-reduced-motion', value: reducedMotion ? 'reduce' : '' },
    { name: 'prefers-color-scheme', value: colorScheme },
  ]);
  /** @type {string[]} */
  const errors = [];
  const onConsole = (/** @type {import('puppeteer-core').ConsoleMessage} */ m) => {
    if (m.type() === 'error') errors.push(m.text());
  };
  const onError = (/** @type {unknown} */ e) => errors.push(String(e));
  const onFailed = (/** @type {import('puppeteer-core').HTTPRequest} */ r) =>
    errors.push(`request failed: ${r.url()}`);
  page.on('console', onConsole);
  page.on('pageerror', onError);
  page.on('requestfailed', onFailed);
  // The tab's own close, kept once: a reused tab's close() is this file's override.
  if (!realClose.has(page)) realClose.set(page, page.close.bind(page));
  if (!realClick.has(page)) realClick.set(page, page.click.bind(page));
  const click = /** @type {import('puppeteer-core').Page['click']} */ (realClick.get(page));
  // The same click; a failure says what the page showed of the element (clickState).
  page.click = async (selector, options) => {
    try {
      return await click(selector, options);
    } catch (e) {
      const state = await clickState(page, String(selector));
      throw new Error(`click on ${selector}: ${String(e)}; the page: ${JSON.stringify(state)}`, {
        cause: e,
      });
    }
  };
  const closeForGood = /** @type {() => Promise<void>} */ (realClose.get(page));
  // Back to the pool: the test's document goes (its loops stop), and so do its hooks.
  page.close = async () => {
    page.off('console', onConsole);
    page.off('pageerror', onError);
    page.off('requestfailed', onFailed);
    if (before || page.isClosed()) return page.isClosed() ? undefined : closeForGood();
    try {
      if (traceScript) await page.removeScriptToEvaluateOnNewDocument(traceScript.identifier);
      await page.goto('about:blank', { waitUntil: 'load' });
      idle.push(page);
    } catch {
      if (!page.isClosed()) await closeForGood().catch(() => {});
    }
  };
  await page.goto(new URL(path, inject('baseUrl')).href, { waitUntil: 'load' });
  if (waitReady) {
    // Two minutes: a heavy page beside a second test run (issue 16's load check) was seen to
    // take more than one. On a timeout, what the page says is in the error.
    try {
      await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
        timeout: 120_000,
      });
    } catch (e) {
      const said = await page
        .evaluate(() => ({
          status: document.querySelector('.stage .status')?.textContent ?? null,
          frames: window.__lab?.frames ?? null,
          lost: window.__lab?.contextLost ?? null,
          visibility: document.visibilityState,
        }))
        .catch(() => null);
      throw new Error(`${path} was not ready: ${String(e)}; the page: ${JSON.stringify(said)}`, {
        cause: e,
      });
    }
  }
  return { page, errors };
}

/**
 * Use a panel control as a student does: the lil-gui controller labelled `name` (inside `scope`)
 * gets `value` typed into its box or chosen in its list (input and change events), or, for
 * 'click', a click (a checkbox, a button). Throws when there is no such control.
 * @param {import('puppeteer-core').Page} page
 * @param {string} name  the label, exactly as shown
 * @param {string|number} value  or 'click'
 * @param {string} [scope]  a selector the controller is inside
 */
export async function setControl(page, name, value, scope = 'body') {
  await page.evaluate(
    (n, v, sc) => {
      const row = [...document.querySelectorAll(`${sc} .lil-controller`)].find(
        (c) => c.querySelector('.lil-name')?.textContent === n,
      );
      const input = /** @type {HTMLInputElement|HTMLSelectElement|null|undefined} */ (
        row?.querySelector('select, input, button')
      );
      if (!input) throw new Error(`no control "${n}"`);
      if (v === 'click') {
        input.click();
        return;
      }
      input.value = String(v);
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
    },
    name,
    value,
    scope,
  );
}

/**
 * Let the page run `n` animation frames (its render loop had the chance to draw `n` times): the
 * way to wait for "nothing happened" without a fixed sleep.
 * @param {import('puppeteer-core').Page} page
 * @param {number} n
 */
export function animationFrames(page, n) {
  return page.evaluate(
    (count) =>
      new Promise((resolve) => {
        let left = count;
        const tick = () => (--left <= 0 ? resolve(null) : requestAnimationFrame(tick));
        requestAnimationFrame(tick);
      }),
    n,
  );
}

/**
 * "Link to this view" as a lecturer uses it: the button, then the link it shows.
 * @param {import('puppeteer-core').Page} page @returns {Promise<string>}
 */
export async function viewLinkOf(page) {
  await page.click('[data-testid=view-link]');
  return page.$eval('[data-testid=view-url]', (e) => /** @type {HTMLInputElement} */ (e).value);
}
