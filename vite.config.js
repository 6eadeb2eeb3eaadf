import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import wasm from 'vite-plugin-wasm';
import { VitePWA } from 'vite-plugin-pwa';
import { immutableAssets } from './src/tools/immutableAssets.js';
import { siteVersion } from './src/tools/siteVersion.js';
import { lectureText } from './src/tools/lectureText.js';

// Two HTML entries: the course index and the page host (page.html?p=<id>).
export default defineConfig({
  // Relative asset URLs: the built site runs from any folder of a web server (a lecturer's
  // ~user/shading/), not only at a domain's root (tests/browser/deploy.test.js).
  base: './',
  // The mikktspace package ships its WebAssembly as an ES module import (wasm-bindgen's bundler
  // target): this plugin lets Vite load it (the bump-mapping page only). `vite preview` caches the
  // hashed files of assets/ for good, as a static host should (src/tools/immutableAssets.js).
  plugins: [
    // Each page's text, Markdown a language, rendered at build time (src/tools/lectureText.js).
    lectureText(),
    wasm(),
    immutableAssets(),
    // Offline and installable (src/app/host/offline.js): a service worker that Workbox writes at build
    // time, precaching every file a page may ask for (the HTML, every hashed script, style, the
    // WebAssembly, the texture, the icons), so that after one visit every page opens with no
    // network; a web app manifest. Registered by the page itself ('prompt': a new version waits
    // until the page takes it), never in capture mode.
    VitePWA({
      injectRegister: false,
      registerType: 'prompt',
      // The same worker whoever builds (vitest sets NODE_ENV=test, which would give Workbox's
      // development build, logging every request).
      mode: 'production',
      // The icons and the texture are in the precache's globs already (each file once).
      includeManifestIcons: false,
      manifest: {
        name: 'Shading Lab: MAC420/5744 Aula 6',
        short_name: 'Shading Lab',
        description:
          'Tonalização, Parte II: the lecture on shading, live and editable in the browser (Português / English).',
        lang: 'pt-BR',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#14161a',
        theme_color: '#14161a',
        icons: [
          { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png' },
          { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png' },
          {
            src: 'icons/icon-maskable-512.png',
            sizes: '512x512',
            type: 'image/png',
            purpose: 'maskable',
          },
        ],
      },
      workbox: {
        // Everything the pages load; not the README's pictures (screenshot.png, lab/).
        globPatterns: ['**/*.{html,js,css,wasm,svg,png}'],
        globIgnores: ['screenshot.png', 'lab/**'],
        // page.html?p=<id>&lang=en&... is page.html: the query is read by the page, not the host.
        ignoreURLParametersMatching: [/.*/],
        // An address the build does not have is not answered with the index.
        navigateFallback: null,
        cleanupOutdatedCaches: true,
      },
    }),
  ],
  // The version an exercise's submission names (package.json's, and the commit built from).
  define: { 'import.meta.env.VITE_SITE_VERSION': JSON.stringify(siteVersion()) },
  build: {
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        page: resolve(import.meta.dirname, 'page.html'),
      },
    },
  },
});
