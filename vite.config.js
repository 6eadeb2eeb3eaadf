import { defineConfig } from 'vite';
import { resolve } from 'node:path';
import wasm from 'vite-plugin-wasm';

// Two HTML entries: the course index and the page host (page.html?p=<id>).
export default defineConfig({
  // Relative asset URLs: the built site runs from any folder of a web server (a lecturer's
  // ~user/shading/), not only at a domain's root (tests/browser/deploy.test.js).
  base: './',
  // The mikktspace package ships its WebAssembly as an ES module import (wasm-bindgen's bundler
  // target): this plugin lets Vite load it (the bump-mapping page only).
  plugins: [wasm()],
  build: {
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        page: resolve(import.meta.dirname, 'page.html'),
      },
    },
  },
});
