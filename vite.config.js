import { defineConfig } from 'vite';
import { resolve } from 'node:path';

// Two HTML entries: the course index and the page host (page.html?p=<id>).
export default defineConfig({
  build: {
    rollupOptions: {
      input: {
        index: resolve(import.meta.dirname, 'index.html'),
        page: resolve(import.meta.dirname, 'page.html'),
      },
    },
  },
});
