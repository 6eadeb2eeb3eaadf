/**
 * Serve the site for the browser tests on 127.0.0.1, on an ephemeral port.
 *
 * The suite loads the production build, not the dev server: a page is then a few bundled files
 * instead of some sixty transformed modules, which is what a student's browser gets and makes a
 * capture's load about three times faster. The build adds the test-only probe pages
 * (tests/probe/*.html) and goes to a fresh folder of its own, never to dist/.
 * `startSite({ dev: true })` serves the sources through Vite's dev server instead.
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { build, createServer, preview } from 'vite';

const ROOT = new URL('../../', import.meta.url).pathname;
const CONFIG = join(ROOT, 'vite.config.js');
const PROBES = ['reference', 'bench', 'cache', 'gpgpu', 'record'];

/**
 * @param {{ dev?: boolean }} [opts]
 * @returns {Promise<{ url: string, close: () => Promise<void> }>}
 */
export async function startSite({ dev = false } = {}) {
  if (dev) {
    const server = await createServer({
      configFile: CONFIG,
      server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false },
      logLevel: 'warn',
      clearScreen: false,
    });
    await server.listen();
    const addr = /** @type {import('node:net').AddressInfo} */ (server.httpServer?.address());
    return { url: `http://127.0.0.1:${addr.port}/`, close: () => server.close() };
  }
  const outDir = mkdtempSync(join(tmpdir(), 'shading-lab-test-site-'));
  await build({
    configFile: CONFIG,
    logLevel: 'warn',
    build: {
      outDir,
      emptyOutDir: true,
      // Readable stacks in a failing test; the size of the test build does not matter.
      minify: false,
      rollupOptions: {
        input: {
          index: resolve(ROOT, 'index.html'),
          page: resolve(ROOT, 'page.html'),
          ...Object.fromEntries(
            PROBES.map((p) => [`probe-${p}`, resolve(ROOT, `tests/probe/${p}.html`)]),
          ),
        },
      },
    },
  });
  const server = await preview({
    configFile: CONFIG,
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    logLevel: 'warn',
  });
  const addr = /** @type {import('node:net').AddressInfo} */ (server.httpServer?.address());
  return {
    url: `http://127.0.0.1:${addr.port}/`,
    // The build goes with the server: a run leaves nothing in the temporary folder.
    close: async () => {
      await server.close();
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}
