/**
 * A Vite plugin for `vite preview` (and the test suite's server, which is `vite preview` of a
 * test build): the files of the build's assets folder are served as cacheable for good, the HTML
 * and the files copied from public/ are left to revalidate.
 *
 * Every name in the assets folder carries a hash of its content, so a changed file is a new URL
 * and a cached one can never be stale. Vite's preview sends `Cache-Control: no-cache` for every
 * file, so each page load asked again for each of its some thirty scripts, styles and modules
 * (304s), as a host set up for hashed files does not. A page load of the suite cost about a
 * quarter more CPU that way (measured, four pages loaded four times each, two rounds: 1.29 and
 * 1.40 CPU-s a load against 0.94 and 1.07).
 *
 * @returns {import('vite').Plugin}
 */
export function immutableAssets() {
  return {
    name: 'shading-lab:immutable-assets',
    configurePreviewServer(server) {
      const { base, build } = server.config;
      const prefix = `${base.endsWith('/') ? base : `${base}/`}${build.assetsDir}/`;
      server.middlewares.use((req, res, next) => {
        // The path only: a query does not change the file served.
        const path = (req.url ?? '').split('?')[0];
        if (path.startsWith(prefix)) {
          res.setHeader('Cache-Control', 'public, max-age=31536000, immutable');
        }
        next();
      });
    },
  };
}
