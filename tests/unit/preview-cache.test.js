/**
 * `vite preview` with the site's configuration (the suite's server is the same): the hashed files
 * of the assets folder are cached for good; the HTML and the files copied from public/ revalidate.
 */
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { preview } from 'vite';

/** @type {string} */
let dir;
/** @type {import('vite').PreviewServer} */
let server;
/** @type {string} */
let origin;

beforeAll(async () => {
  // A stand-in build: the server serves whatever the folder holds.
  dir = mkdtempSync(join(tmpdir(), 'shading-lab-preview-'));
  mkdirSync(join(dir, 'assets'));
  mkdirSync(join(dir, 'textures'));
  writeFileSync(join(dir, 'page.html'), '<!doctype html><title>p</title>');
  writeFileSync(join(dir, 'assets', 'page-DBK7vQUu.js'), 'export {};');
  writeFileSync(join(dir, 'textures', 'uv-grid.png'), 'not really a png');
  server = await preview({
    configFile: new URL('../../vite.config.js', import.meta.url).pathname,
    build: { outDir: dir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    logLevel: 'warn',
  });
  const addr = /** @type {import('node:net').AddressInfo} */ (server.httpServer.address());
  origin = `http://127.0.0.1:${addr.port}`;
});

afterAll(async () => {
  await server?.close();
  if (dir) rmSync(dir, { recursive: true, force: true });
});

/** @param {string} path */
const cacheControl = async (path) => {
  const r = await fetch(origin + path);
  await r.arrayBuffer();
  return [r.status, r.headers.get('cache-control')];
};

describe('vite preview caching', () => {
  it('caches the hashed assets for good, with or without a query', async () => {
    const forGood = 'public, max-age=31536000, immutable';
    expect(await cacheControl('/assets/page-DBK7vQUu.js')).toEqual([200, forGood]);
    expect(await cacheControl('/assets/page-DBK7vQUu.js?v=1')).toEqual([200, forGood]);
  });

  it('revalidates the HTML and the files of public/', async () => {
    expect(await cacheControl('/page.html')).toEqual([200, 'no-cache']);
    expect(await cacheControl('/textures/uv-grid.png')).toEqual([200, 'no-cache']);
  });
});
