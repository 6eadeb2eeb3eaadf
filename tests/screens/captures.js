/** Every screenshot the suite takes, from the site's own page list. */
import { readyPages } from '../../src/course.js';

export const captures = readyPages().flatMap((p) =>
  (p.captures ?? [{ name: 'default' }]).map((c) => ({
    page: p.id,
    name: `${p.id}--${c.name}`,
    path: `page.html?p=${p.id}&capture${c.query ? `&${c.query}` : ''}`,
  })),
);

/**
 * The light theme (src/app/ui/theme.js), on a few pages only: a theme is the page around the
 * picture, not shading. Whole pages (header, panel, text, tables, a plot), in capture mode (its
 * fixed canvas and English; no service worker), with the system asking for the light theme: the
 * index, a page with the panel (blinn-phong), the listings' line-against-line diff
 * (lecture-shaders), and a uPlot chart (environment-mapping). Each also draws the canvas of its
 * dark-theme capture (the page's first, `canvas`), bit for bit.
 */
export const lightCaptures = ['index', 'blinn-phong', 'lecture-shaders', 'environment-mapping'].map(
  (id) => {
    const first = captures.find((c) => c.page === id);
    return {
      page: id,
      name: `${id}--light-page`,
      path: first ? first.path : 'index.html?capture&lang=en',
      canvas: first ? first.name : null,
    };
  },
);
