/**
 * Offline and new versions (src/app/host/offline.js), in the browser the suite drives, against the
 * production build served from a subfolder of a web server of the test's own (as the deploy test
 * does), so that it can count what reaches the server and put a new build at the same address:
 * - the service worker precaches every file a page can ask for (the build's own list);
 * - after one visit to the index, with the network off (the DevTools protocol's emulation for
 *   the tab and for the service worker, and a server that answers nothing), every page of the
 *   course draws its first frame with no failed request, and so do the editor (its lazily loaded
 *   chunk) and a page's plot (uPlot, loaded on first use); nothing reaches the server but the
 *   browser's own checks for a new sw.js;
 * - a new build at the same address reaches the returning visitor: a page nothing was done on
 *   takes it at once; a page being used says a new version is ready and the next load takes it;
 *   the student's storage (`shading-lab:*`: edits, exercise progress, language, theme) survives.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { build } from 'vite';
import { createServer } from 'node:http';
import { createReadStream, existsSync, mkdtempSync, readdirSync, rmSync, statSync } from 'node:fs';
import { readFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { extname, join, normalize, relative } from 'node:path';
import { getContext, newTab } from '../support/pages.js';
import { readyPages } from '../../src/course.js';

const SUBPATH = '/courses/shading-lab/';
const TYPES = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.wasm': 'application/wasm',
  '.webmanifest': 'application/manifest+json',
};
/** Three deploys of the same sources, told apart by the version they carry. */
const VERSIONS = ['offline-a', 'offline-b', 'offline-c'];

/** @type {Record<string, string>} version → build folder */
const dirs = {};
/** The build the server serves now. */
let current = '';
/** While true the server answers nothing (the socket is dropped) and counts what came. */
let offline = false;
/** @type {string[]} */
const offlineHits = [];
/** @type {import('node:http').Server} */
let server;
/** @type {string} */
let origin;

beforeAll(async () => {
  for (const v of VERSIONS) {
    dirs[v] = mkdtempSync(join(tmpdir(), `shading-lab-${v}-`));
    await build({
      configFile: new URL('../../vite.config.js', import.meta.url).pathname,
      build: { outDir: dirs[v], emptyOutDir: true },
      define: { 'import.meta.env.VITE_SITE_VERSION': JSON.stringify(v) },
      logLevel: 'warn',
    });
  }
  current = dirs[VERSIONS[0]];
  server = createServer((req, res) => {
    const url = req.url ?? '/';
    if (offline) {
      offlineHits.push(url);
      req.socket.destroy();
      return;
    }
    let path = decodeURIComponent(new URL(url, 'http://x').pathname);
    if (path.endsWith('/')) path += 'index.html';
    const file = path.startsWith(SUBPATH)
      ? normalize(join(current, path.slice(SUBPATH.length)))
      : '';
    if (!file.startsWith(current) || !existsSync(file) || !statSync(file).isFile()) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, {
      'content-type':
        TYPES[/** @type {keyof typeof TYPES} */ (extname(file))] ?? 'application/octet-stream',
    });
    createReadStream(file).pipe(res);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', () => r(null)));
  const addr = /** @type {import('node:net').AddressInfo} */ (server.address());
  origin = `http://127.0.0.1:${addr.port}`;
}, 180_000);

afterAll(async () => {
  await new Promise((r) => server?.close(r));
  for (const d of Object.values(dirs)) rmSync(d, { recursive: true, force: true });
});

/** Every file of a build folder, as paths relative to it. @param {string} dir @returns {string[]} */
function filesOf(dir) {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile())
    .map((e) => relative(dir, join(e.parentPath, e.name)));
}

/** The URLs the build's service worker precaches (from its generated sw.js). @param {string} dir */
async function precached(dir) {
  const sw = await readFile(join(dir, 'sw.js'), 'utf8');
  return [...sw.matchAll(/url:\s*"([^"]+)"/g)].map((m) => m[1]);
}

/**
 * A tab that records what goes wrong: failed requests, error statuses, page errors, console
 * errors. @param {import('puppeteer-core').Page} page
 */
function watch(page) {
  /** @type {string[]} */
  const failures = [];
  page.on('requestfailed', (r) => failures.push(`failed: ${r.url()} ${r.failure()?.errorText}`));
  page.on('response', (r) => {
    if (r.status() >= 400) failures.push(`${r.status()}: ${r.url()}`);
  });
  page.on('pageerror', (e) => failures.push(String(e)));
  page.on('console', (m) => {
    if (m.type() === 'error') failures.push(`console: ${m.text()}`);
  });
  return failures;
}

/** Wait for a page's first frame; a page that failed says why. @param {import('puppeteer-core').Page} page */
async function firstFrame(page) {
  await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
    timeout: 120_000,
  });
  return page.evaluate(() => ({
    error: window.__lab.error ?? null,
    frames: window.__lab.frames,
    controlled: !!navigator.serviceWorker.controller,
  }));
}

/**
 * Wait for `fn` on the page; on a timeout, say what failed meanwhile (a file not in the cache).
 * @param {import('puppeteer-core').Page} page @param {() => boolean} fn @param {string[]} failures
 */
async function until(page, fn, failures) {
  try {
    await page.waitForFunction(fn, { timeout: 30_000 });
  } catch (e) {
    throw new Error(`${String(fn)} never came; failures: ${JSON.stringify(failures)}`, {
      cause: e,
    });
  }
}

/**
 * Wait until the site's service worker is active, and controls `page` (a first visit is not
 * controlled until its next load: it loads again). @param {import('puppeteer-core').Page} page
 */
async function controlled(page) {
  await page.waitForFunction(
    async () => (await navigator.serviceWorker.getRegistration())?.active?.state === 'activated',
    { timeout: 60_000, polling: 100 },
  );
  if (!(await page.evaluate(() => !!navigator.serviceWorker.controller)))
    await page.reload({ waitUntil: 'load' });
  await page.waitForFunction(() => !!navigator.serviceWorker.controller, { timeout: 60_000 });
}

describe('offline, and new versions reaching a returning visitor', () => {
  it("the service worker precaches every file the pages can ask for (not the README's pictures)", async () => {
    const dir = dirs[VERSIONS[0]];
    const list = new Set(await precached(dir));
    const needed = filesOf(dir).filter(
      (f) => !/^(sw\.js|screenshot\.png|lab\/)/.test(f) && !/^workbox-[\w-]+\.js$/.test(f),
    );
    expect(needed.filter((f) => !list.has(f))).toEqual([]);
    expect(needed.length).toBeGreaterThan(60);
    expect([...list].filter((u) => u === 'screenshot.png' || u.startsWith('lab/'))).toEqual([]);
    // The size the README states: the files precached, together.
    let bytes = 0;
    for (const f of list) bytes += statSync(join(dir, f)).size;
    console.log(`offline cache: ${list.size} files, ${(bytes / 1024).toFixed(0)} KiB`);
    expect(bytes).toBeLessThan(2.5 * 1024 * 1024);
  });

  it('after one visit to the index, every page, the editor and a plot work with the network off', async () => {
    const context = await getContext();
    const page = await newTab();
    const failures = watch(page);
    /** @type {import('puppeteer-core').CDPSession[]} */
    const workers = [];
    try {
      await page.setViewport({ width: 1280, height: 800 });
      await page.goto(`${origin}${SUBPATH}?lang=en`, { waitUntil: 'load' });

      await controlled(page);
      expect(failures).toEqual([]);

      // The network off: for the tab, for the service worker, and at the server.
      await page.emulateNetworkConditions({ offline: true, download: 0, upload: 0, latency: 0 });
      for (const t of context.targets().filter((t) => t.type() === 'service_worker')) {
        const s = await t.createCDPSession();
        await s.send('Network.enable');
        await s.send('Network.emulateNetworkConditions', {
          offline: true,
          latency: 0,
          downloadThroughput: -1,
          uploadThroughput: -1,
        });
        workers.push(s);
      }
      expect(workers.length).toBe(1);
      offline = true;

      // The index again, then each page (capture mode: no measurement on load, the same files).
      await page.goto(`${origin}${SUBPATH}`, { waitUntil: 'load' });
      expect(await page.$$eval('a[href*="page.html?p="]', (as) => as.length)).toBeGreaterThan(5);
      /** @type {Record<string, unknown>} */
      const bad = {};
      for (const p of readyPages()) {
        const before = failures.length;

        await page.goto(`${origin}${SUBPATH}page.html?p=${p.id}&capture&scale=0.25`, {
          waitUntil: 'load',
        });
        const r = await firstFrame(page);
        if (r.error || !r.frames || !r.controlled || failures.length > before)
          bad[p.id] = { ...r, failures: failures.slice(before) };
      }
      expect(bad).toEqual({});

      // A real page (not capture mode): the editor's chunk, loaded only when opened.
      await page.goto(`${origin}${SUBPATH}page.html?p=blinn-phong&lang=en&scale=0.25`, {
        waitUntil: 'load',
      });
      expect((await firstFrame(page)).error).toBeNull();
      await page.click('[data-testid=edit]');
      await until(page, () => !!document.querySelector('.cm-editor'), failures);
      // A plot: uPlot and its stylesheet, loaded on first use.
      await page.goto(`${origin}${SUBPATH}page.html?p=environment-mapping&lang=en&scale=0.25`, {
        waitUntil: 'load',
      });
      expect((await firstFrame(page)).error).toBeNull();
      await until(page, () => !!document.querySelector('.uplot canvas'), failures);
      expect(failures).toEqual([]);
      // Nothing but the browser's own checks for a new worker (its script, asked for past the
      // emulation, from the browser itself: failed, as offline, and nothing depends on them).
      expect(offlineHits.filter((u) => u !== `${SUBPATH}sw.js`)).toEqual([]);
    } finally {
      offline = false;
      for (const s of workers) {
        await s
          .send('Network.emulateNetworkConditions', {
            offline: false,
            latency: 0,
            downloadThroughput: -1,
            uploadThroughput: -1,
          })
          .catch(() => {});
        await s.detach().catch(() => {});
      }
      await page.emulateNetworkConditions(null).catch(() => {});
      await page.close();
    }
  }, 300_000);

  it("a new build at the same address: taken at once where nothing is being done, else said and taken on the next load; the student's storage stays", async () => {
    const page = await newTab();
    const failures = watch(page);
    const version = () => page.evaluate(() => document.documentElement.dataset.version);
    try {
      await page.setViewport({ width: 1280, height: 800 });
      await page.goto(`${origin}${SUBPATH}?lang=en`, { waitUntil: 'load' });
      await controlled(page);
      expect(await version()).toBe(VERSIONS[0]);
      const stored = {
        'shading-lab:edit:blinn-phong:phong.frag': '// the student’s own text',
        'shading-lab:exercise:attenuation': JSON.stringify({ passed: true, at: 1 }),
        'shading-lab:lang': 'en',
        'shading-lab:theme': 'light',
      };
      await page.evaluate((s) => {
        for (const [k, v] of Object.entries(s)) localStorage.setItem(k, v);
      }, stored);

      // The second build: the index, where nothing is edited, takes it at once (it reloads).
      current = dirs[VERSIONS[1]];
      await page.goto(`${origin}${SUBPATH}?lang=en`, { waitUntil: 'load' });
      await page.waitForFunction(
        (v) => document.documentElement.dataset.version === v,
        { timeout: 60_000 },
        VERSIONS[1],
      );
      await controlled(page);

      // The third, found while a page is in use (its view turned): said, not forced on it.
      await page.goto(`${origin}${SUBPATH}page.html?p=blinn-phong&lang=en&scale=0.25`, {
        waitUntil: 'load',
      });
      expect((await firstFrame(page)).error).toBeNull();
      expect(await version()).toBe(VERSIONS[1]);
      await page.focus('canvas');
      await page.keyboard.press('ArrowRight');
      current = dirs[VERSIONS[2]];
      // As the page's own hourly check does (a lecture left open).
      await page.evaluate(() => navigator.serviceWorker.getRegistration().then((r) => r?.update()));
      await page.waitForFunction(
        () =>
          !(
            /** @type {HTMLElement} */ (document.querySelector('[data-testid=update-note]')).hidden
          ),
        { timeout: 60_000 },
      );
      const note = await page.$eval('[data-testid=update-note]', (e) => e.textContent);
      expect(note).toMatch(/new version of the course is ready/);
      expect(await version()).toBe(VERSIONS[1]);
      // The next load takes it before anything else.
      await page.goto(`${origin}${SUBPATH}page.html?p=blinn-phong&lang=en&scale=0.25`, {
        waitUntil: 'load',
      });
      await page.waitForFunction(
        (v) => document.documentElement.dataset.version === v,
        { timeout: 60_000 },
        VERSIONS[2],
      );
      expect((await firstFrame(page)).error).toBeNull();
      const after = await page.evaluate(
        (keys) => Object.fromEntries(keys.map((k) => [k, localStorage.getItem(k)])),
        Object.keys(stored),
      );
      expect(after).toEqual(stored);
      // The theme the student chose is the page's.
      expect(await page.evaluate(() => document.documentElement.dataset.theme)).toBe('light');
      expect(failures.filter((f) => !/net::ERR_ABORTED/.test(f))).toEqual([]);
    } finally {
      await page.close();
    }
  }, 180_000);
});
