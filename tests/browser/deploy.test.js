/**
 * The built site works from any folder of a web server (a lecturer's `~user/shading/`, a course
 * site's subdirectory), not only at a domain's root: the production build, served under a
 * subpath, loads its index, a page with its frame, and the editor's lazily loaded chunk, with no
 * failed request.
 */
import { describe, it, expect, beforeAll, afterAll } from 'vitest';
import { build } from 'vite';
import { createServer } from 'node:http';
import { createReadStream, existsSync, mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join, normalize } from 'node:path';
import { getContext } from '../support/pages.js';

const SUBPATH = '/courses/shading-lab/';
const TYPES = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

/** @type {string} */
let dir;
/** @type {import('node:http').Server} */
let server;
/** @type {string} */
let origin;

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'shading-lab-dist-'));
  await build({
    configFile: new URL('../../vite.config.js', import.meta.url).pathname,
    build: { outDir: dir, emptyOutDir: true },
    logLevel: 'warn',
  });
  // Static files under SUBPATH only; everything else is a 404, as on a shared web server.
  server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    const file = path.startsWith(SUBPATH) ? normalize(join(dir, path.slice(SUBPATH.length))) : '';
    if (!file.startsWith(dir) || !existsSync(file) || !statSync(file).isFile()) {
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
}, 120_000);

afterAll(async () => {
  await new Promise((r) => server?.close(r));
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('the production build', () => {
  it('runs from a subdirectory of a web server: index, a page, the editor chunk', async () => {
    const page = await (await getContext()).newPage();
    /** @type {string[]} */
    const failures = [];
    page.on('requestfailed', (r) => failures.push(`failed: ${r.url()}`));
    page.on('response', (r) => {
      if (r.status() >= 400) failures.push(`${r.status()}: ${r.url()}`);
    });
    page.on('pageerror', (e) => failures.push(String(e)));
    try {
      await page.goto(`${origin}${SUBPATH}index.html`, { waitUntil: 'networkidle0' });
      const links = await page.$$eval('a[href*="page.html?p="]', (as) => as.length);
      expect(links).toBeGreaterThan(5);

      await page.goto(`${origin}${SUBPATH}page.html?p=blinn-phong&capture`, { waitUntil: 'load' });
      await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)', {
        timeout: 60_000,
      });
      expect(await page.evaluate('window.__lab.error ?? null')).toBeNull();
      await page.click('[data-testid=edit]');
      await page.waitForFunction('window.__lab.editor', { timeout: 30_000 });
      expect(failures).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
