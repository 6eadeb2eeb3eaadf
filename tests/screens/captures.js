/** Every screenshot the suite takes, from the site's own page list. */
import { readyPages } from '../../src/course.js';

export const captures = readyPages().flatMap((p) =>
  (p.captures ?? [{ name: 'default' }]).map((c) => ({
    page: p.id,
    name: `${p.id}--${c.name}`,
    path: `page.html?p=${p.id}&capture${c.query ? `&${c.query}` : ''}`,
  })),
);
