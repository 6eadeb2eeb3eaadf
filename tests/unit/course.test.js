import { describe, it, expect } from 'vitest';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { LECTURE_SLIDES, pages } from '../../src/course.js';

/** A page's slides, as listed in the index (Portuguese titles, ' · ' between them). */
const slidesOf = (/** @type {(typeof pages)[number]} */ p) => p.slides.pt.split(' · ');

describe('every slide of the lecture has its place in the index', () => {
  it('each slide is named by exactly one entry, in the lecture order', () => {
    const owner = new Map();
    for (const [i, p] of pages.entries())
      for (const s of slidesOf(p)) {
        if (LECTURE_SLIDES.includes(s)) {
          expect(owner.has(s), `${s}: named by ${owner.get(s)?.id} and ${p.id}`).toBe(false);
          owner.set(s, { id: p.id, i });
        }
      }
    const missing = LECTURE_SLIDES.filter((s) => !owner.has(s));
    expect(missing).toEqual([]);
    // Pages follow the lecture: an entry's first slide comes no earlier than the previous entry's.
    // One exception, on purpose: the orange (slides 31 to 33 and 38) builds on the three mapping
    // pages, so it comes after them.
    const firsts = pages
      .filter((p) => p.id !== 'orange')
      .map((p) => slidesOf(p).find((s) => LECTURE_SLIDES.includes(s)))
      .filter((s) => s !== undefined)
      .map((s) => LECTURE_SLIDES.indexOf(/** @type {string} */ (s)));
    expect(firsts).toEqual([...firsts].sort((a, b) => a - b));
    // Every entry but the playground and the lab (beyond the lecture, said so) names a real slide.
    for (const p of pages)
      if (p.id !== 'playground' && p.id !== 'lab')
        expect(
          slidesOf(p).every((s) => LECTURE_SLIDES.includes(s)),
          p.id,
        ).toBe(true);
  });

  // The lecture's text lives beside the repository on the machines the course is written on
  // (../shared/lecture); a clone elsewhere checks the list above alone.
  const dir = new URL('../../../shared/lecture/', import.meta.url);
  it.runIf(existsSync(dir))("the list is the lecture's own slide titles", () => {
    const text = readdirSync(dir)
      .filter((f) => f.endsWith('.txt'))
      .map((f) => readFileSync(new URL(f, dir), 'utf8'))
      .join('\n');
    // A slide title: a short line between blank lines, not a list item, code or formula, nor
    // one of the figure captions inside slides (Gray's Kleinbottle, modelo geométrico, ...).
    const lines = text.split('\n');
    const titles = [];
    for (let i = 1; i < lines.length - 1; i++) {
      const l = lines[i]
        .trim()
        .replace(/\*/g, '')
        .replace(/\s+\?$/, '?');
      if (!l || lines[i - 1].trim() || lines[i + 1].trim()) continue;
      if (
        /^[-$`\\{}<:|.]|^\d|[;{}=()]|^MAC|^Marcel|^mjack|^Aula|Kleinbottle|modelo geom|mapeamento de textura$/.test(
          l,
        )
      )
        continue;
      if (l.length > 40) continue;
      if (titles[titles.length - 1] !== l) titles.push(l);
    }
    const unique = titles.filter((t, i) => titles.indexOf(t) === i);
    expect(unique).toEqual([...LECTURE_SLIDES]);
  });
});
