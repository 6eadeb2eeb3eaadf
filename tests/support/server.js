/** Serve the site with Vite on 127.0.0.1, on an ephemeral port. */
import { createServer } from 'vite';

export async function startSite() {
  const server = await createServer({
    configFile: new URL('../../vite.config.js', import.meta.url).pathname,
    server: { host: '127.0.0.1', port: 0, strictPort: false, hmr: false },
    logLevel: 'warn',
    clearScreen: false,
  });
  await server.listen();
  const addr = /** @type {import('node:net').AddressInfo} */ (server.httpServer?.address());
  return { server, url: `http://127.0.0.1:${addr.port}/` };
}
