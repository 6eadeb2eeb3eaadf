import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import wasm from 'vite-plugin-wasm';
import { immutableAssets } from './src/tools/immutableAssets.js';
import { siteVersion } from './src/tools/siteVersion.js';

// Two HTML entries: the course index and the page host (page.html?p=<id>).
export default defineConfig({
  // Relative asset URLs: the built site runs from any folder of a web server (a lecturer's
  // ~user/shading/), not only at a domain's root (tests/browser/deploy.test.js).
  base: './',
  // The mikktspace package ships its WebAssembly as an ES module import (wasm-bindgen's bundler
  // target): this plugin lets Vite load it (the bump-mapping page only). `vite preview` caches the
  // hashed files of assets/ for good, as a static host should (src/tools/immutableAssets.js).
  plugins: [wasm(), immutableAssets()],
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
