/**
 * The layers the design fixes, checked on the source: pages describe what they draw and make no
 * GL call (the renderer and src/gl/ do); nothing below the page host imports a page; the page
 * list is read from src/course.js, by the host alone. src/app/ is split into rooms by concern
 * (each folder's README.md says what it owns and may import); the rule between them is held here,
 * and no module of src/ is part of an import cycle. Type-only imports (JSDoc `import('…')`, in
 * comments) are not imports at run time and are free.
 */
import { describe, it, expect } from 'vitest';
import { readdirSync, readFileSync, statSync, existsSync } from 'node:fs';
import { join, dirname, resolve, relative } from 'node:path';

const SRC = join(import.meta.dirname, '../../src');
const files = (/** @type {string} */ dir) =>
  readdirSync(join(SRC, dir))
    .filter((f) => f.endsWith('.js'))
    .map((f) => ({ name: `${dir}/${f}`, text: readFileSync(join(SRC, dir, f), 'utf8') }));
/** Code without comments (a comment may name a GL call). */
const code = (/** @type {string} */ t) =>
  t.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
/** Every .js file under src/, as paths relative to it. @returns {string[]} */
const allFiles = (dir = '') =>
  readdirSync(join(SRC, dir)).flatMap((f) => {
    const rel = dir ? `${dir}/${f}` : f;
    if (statSync(join(SRC, rel)).isDirectory()) return allFiles(rel);
    return f.endsWith('.js') ? [rel] : [];
  });
/** A file's run-time imports of src/ modules (static and dynamic), as paths relative to src/. */
const importsOf = (/** @type {string} */ rel) =>
  [
    ...code(readFileSync(join(SRC, rel), 'utf8')).matchAll(
      /(?:\bfrom\s*|\bimport\s*\(\s*|^\s*import\s+)'(\.\.?\/[^'?]+\.js)'/gm,
    ),
  ]
    .map((m) => relative(SRC, resolve(dirname(join(SRC, rel)), m[1])))
    .filter((p) => !p.startsWith('..'));

/** The rooms of src/app/ and, for each, the rooms it may import (its README says the same). */
const ROOMS = {
  ui: [],
  panel: ['ui'],
  scene: ['ui', 'panel'],
  measure: ['ui'],
  editor: ['ui', 'scene'],
  host: ['ui', 'panel', 'scene', 'measure', 'editor'],
};

describe('layers', () => {
  it('no page makes a GL call or holds the context', () => {
    const pages = files('pages');
    expect(pages.length).toBeGreaterThanOrEqual(10);
    for (const f of pages) {
      expect(code(f.text).match(/\bgl\.\w+|ctx\.gl\b|\{ gl\b|getContext\(/g), f.name).toBeNull();
    }
  });

  it('only src/gl/ and the renderer call WebGL: the scene builders do not', () => {
    // scene.js hands the renderer its context and programs.js compiles: the rest of the room
    // composes draw items.
    const builders = files('app/scene').filter((f) => !/\/(scene|programs)\.js$/.test(f.name));
    expect(builders.length).toBeGreaterThanOrEqual(10);
    for (const f of builders) expect(code(f.text).match(/\bgl\.\w+/g), f.name).toBeNull();
  });

  it('app/, gl/, shading/ and geometry/ import no page; the page list is src/course.js', () => {
    const below = allFiles().filter((f) => /^(app|gl|shading|geometry)\//.test(f));
    expect(below.length).toBeGreaterThanOrEqual(80);
    for (const f of below)
      expect(
        importsOf(f).filter((p) => p.startsWith('pages/')),
        f,
      ).toEqual([]);
    expect(readFileSync(join(SRC, 'course.js'), 'utf8')).toMatch(
      /import\('\.\/pages\/teapot\.js'\)/,
    );
  });
});

describe('the rooms of src/app/', () => {
  it('every module of src/app/ is in a room with a README that names what it may import', () => {
    expect(files('app')).toEqual([]);
    const dirs = readdirSync(join(SRC, 'app')).filter((d) =>
      statSync(join(SRC, 'app', d)).isDirectory(),
    );
    expect(dirs.sort()).toEqual(Object.keys(ROOMS).sort());
    for (const r of dirs) {
      const readme = join(SRC, 'app', r, 'README.md');
      expect(existsSync(readme), readme).toBe(true);
      const may = readFileSync(readme, 'utf8').match(/\*\*May import:\*\*([^\n]*)/);
      expect(may, `${r}/README.md says what it may import`).not.toBeNull();
      for (const other of ROOMS[/** @type {keyof ROOMS} */ (r)])
        expect(may?.[1], `${r}/README.md`).toMatch(new RegExp(`${other}/|every room`));
    }
  });

  it('a room imports only the rooms below it; pages and exercises never import the host', () => {
    const bad = [];
    for (const rel of allFiles()) {
      const from = rel.match(/^app\/(\w+)\//)?.[1];
      for (const to of importsOf(rel)) {
        const room = to.match(/^app\/(\w+)\//)?.[1];
        if (!room) continue;
        if (from && from !== room && !ROOMS[/** @type {keyof ROOMS} */ (from)].includes(room))
          bad.push(`${rel} -> ${to}`);
        if (!from && room === 'host') bad.push(`${rel} -> ${to}`);
      }
    }
    expect(bad).toEqual([]);
  });

  it('no module of src/ is part of an import cycle', () => {
    const graph = new Map(allFiles().map((f) => [f, importsOf(f)]));
    /** @type {string[][]} */
    const cycles = [];
    const state = new Map();
    /** @param {string} f @param {string[]} trail */
    const visit = (f, trail) => {
      if (state.get(f) === 'done') return;
      if (state.get(f) === 'open') {
        cycles.push([...trail.slice(trail.indexOf(f)), f]);
        return;
      }
      state.set(f, 'open');
      for (const g of graph.get(f) ?? []) visit(g, [...trail, f]);
      state.set(f, 'done');
    };
    for (const f of graph.keys()) visit(f, []);
    expect(cycles.map((c) => c.join(' -> '))).toEqual([]);
    // The check sees imports: the host reads the course, which loads the pages.
    expect(graph.get('app/host/page.js')).toContain('course.js');
    expect(graph.get('course.js')).toContain('pages/lab.js');
  });
});
