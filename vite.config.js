import { defineConfig } from 'vite';
import { resolve } from 'node:path';

// Two HTML entries: the course index and the page host (page.html?p=<id>).
export default defineConfig({
  // Relative asset URLs: the built site runs from any folder of a web server (a lecturer's
  // ~user/shading/), not only at a domain's root (tests/browser/deploy.test.js).
  base: './',
  build: {
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        page: resolve(import.meta.dirname, 'page.html'),
      },
    },
  },
});
