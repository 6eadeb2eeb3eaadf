/**
 * The layers the design fixes, checked on the source: pages describe what they draw and make no
 * GL call (the renderer and src/gl/ do); nothing below the page host imports a page; the page
 * list is read from src/course.js.
 */
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const SRC = join(import.meta.dirname, '../../src');
const files = (/** @type {string} */ dir) =>
  readdirSync(join(SRC, dir))
    .filter((f) => f.endsWith('.js'))
    .map((f) => ({ name: `${dir}/${f}`, text: readFileSync(join(SRC, dir, f), 'utf8') }));
/** Code without comments (a comment may name a GL call). */
const code = (/** @type {string} */ t) =>
  t.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');

describe('layers', () => {
  it('no page makes a GL call or holds the context', () => {
    const pages = files('pages');
    expect(pages.length).toBeGreaterThanOrEqual(10);
    for (const f of pages) {
      expect(code(f.text).match(/\bgl\.\w+|ctx\.gl\b|\{ gl\b|getContext\(/g), f.name).toBeNull();
    }
  });

  it('only src/gl/ and the renderer call WebGL: the scene helpers do not', () => {
    for (const f of files('app').filter((x) => /Scene\.js$|viewports\.js$/.test(x.name)))
      expect(code(f.text).match(/\bgl\.\w+/g), f.name).toBeNull();
  });

  it('app/, gl/, shading/ and geometry/ import no page; the page list is src/course.js', () => {
    for (const dir of ['app', 'gl', 'shading', 'geometry'])
      for (const f of files(dir))
        expect(code(f.text).match(/from '\.\.\/pages\//g), f.name).toBeNull();
    expect(readFileSync(join(SRC, 'course.js'), 'utf8')).toMatch(
      /import\('\.\/pages\/teapot\.js'\)/,
    );
  });
});
