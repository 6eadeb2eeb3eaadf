/**
 * The lecture's text as content (src/tools/lectureText.js): every page's Markdown renders in
 * every language, its formulas typeset, its placeholders the same in each language and each one
 * filled by the page's code; a missing translation, a broken formula or a placeholder in one
 * language only is an error that names the file; a third language needs only its files.
 */
import { describe, it, expect } from 'vitest';
import {
  readdirSync,
  readFileSync,
  existsSync,
  mkdtempSync,
  writeFileSync,
  statSync,
} from 'node:fs';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { readLecture, renderText, lectureText, LANGS } from '../../src/tools/lectureText.js';

const PAGES = join(import.meta.dirname, '../../src/pages');
const EXERCISES = join(import.meta.dirname, '../../src/exercises/list');
/** The folders of `root` that hold a text. @param {string} root */
const textFolders = (root) =>
  readdirSync(root).filter(
    (d) => statSync(join(root, d)).isDirectory() && existsSync(join(root, d, 'text.pt.md')),
  );
const folders = textFolders(PAGES);
/** A folder of text files in the temporary directory. @param {Record<string, string>} files */
const fixture = (files) => {
  const dir = mkdtempSync(join(tmpdir(), 'lecture-'));
  for (const [name, text] of Object.entries(files)) writeFileSync(join(dir, name), text);
  return dir;
};

describe("every page's lecture text", () => {
  it('is in Markdown files, one a language, for the pages that moved theirs', () => {
    expect(folders.length).toBeGreaterThanOrEqual(1);
    expect(LANGS).toEqual(['pt', 'en']);
  });

  for (const id of folders)
    it(`${id}: renders in ${LANGS.join(' and ')}, its placeholders each filled by the page`, () => {
      const { text, slots } = readLecture(join(PAGES, id));
      for (const l of LANGS) {
        expect(text[l].length, `${id} ${l}`).toBeGreaterThan(100);
        // Formulas typeset as MathML, never left as TeX between dollars.
        expect(text[l]).not.toMatch(/\$[^$<]+\$/);
      }
      const code = readFileSync(join(PAGES, `${id}.js`), 'utf8');
      expect(code).toContain(`./${id}/text.md`);
      for (const name of slots)
        expect(code, `${id}.js fills {{${name}}}`).toMatch(new RegExp(`['"]?${name}['"]?\\s*:`));
    });
});

describe("every exercise's task", () => {
  it('is Markdown beside the exercise, in both languages, and every exercise has one', async () => {
    const { exercises } = await import('../../src/exercises/catalog.js');
    const { TASKS } = await import('../../src/exercises/tasks.js');
    const ids = exercises.map((/** @type {{ id: string }} */ e) => e.id).sort();
    expect(textFolders(EXERCISES).sort()).toEqual(ids);
    expect(Object.keys(TASKS).sort()).toEqual(ids);
    for (const id of ids) {
      const { text } = readLecture(join(EXERCISES, id));
      for (const l of LANGS) {
        expect(TASKS[id][l], `${id} ${l}`).toBe(text[l]);
        // The slide's formula, typeset.
        expect(text[l], `${id} ${l}`).toContain('<math');
        expect(text[l]).not.toMatch(/\$[^$<]+\$/);
      }
    }
  });
});

describe('the build of a lecture text', () => {
  it('typesets $…$ inline and $$…$$ as a block, as MathML', () => {
    const { html } = renderText(
      'The term $k_d \\max(0, l\\cdot n)$.\n\n$$h = \\frac{l+v}{|l+v|}$$\n',
      'x.md',
    );
    expect(html).toMatch(/<p>The term <math>.*<\/math>\.<\/p>/s);
    expect(html).toMatch(/<math display="block"/);
    expect(html).toContain('<mfrac>');
  });

  it('places named blocks and words: {{name}}', () => {
    const { html, slots } = renderText(
      '## Plot\n\n{{plot}}\n\nThe worst: {{worst}} at 85°.\n',
      'x.md',
    );
    expect(html).toContain('<div data-slot="plot"></div>');
    expect(html).toContain('The worst: <span data-slot="worst"></span> at 85°.');
    expect(slots).toEqual(['plot', 'worst']);
  });

  it('a missing translation is an error that names the file', () => {
    const dir = fixture({ 'text.pt.md': 'Olá.' });
    expect(() => readLecture(dir)).toThrow(/missing translation: .*text\.en\.md/);
  });

  it('a formula that does not typeset is an error that names the file and the formula', () => {
    const dir = fixture({ 'text.pt.md': 'Ok $a^2$.', 'text.en.md': 'Broken $\\frac{a$.' });
    expect(() => readLecture(dir)).toThrow(
      /text\.en\.md: the formula \$\\frac\{a\$ does not typeset/,
    );
  });

  it('a placeholder in one language only is an error that names the file', () => {
    const dir = fixture({ 'text.pt.md': 'Pior: {{worst}}.', 'text.en.md': 'Worst: {{wrost}}.' });
    expect(() => readLecture(dir)).toThrow(/text\.en\.md: its placeholders \{\{wrost\}\}/);
  });

  it('a third language is its files: a stub Spanish text builds, and its absence is named', () => {
    const files = { 'text.pt.md': 'Olá $x$.', 'text.en.md': 'Hello $x$.' };
    const langs = [...LANGS, 'es'];
    expect(() => readLecture(fixture(files), langs)).toThrow(/missing translation: .*text\.es\.md/);
    const { text } = readLecture(fixture({ ...files, 'text.es.md': 'Hola $x$.' }), langs);
    expect(Object.keys(text)).toEqual(['pt', 'en', 'es']);
    expect(text.es).toMatch(/^<p>Hola <math>/);
  });

  it("the Vite plugin gives a page its folder's text as { pt, en, slots }, and fails the build on a missing one", async () => {
    const plugin = lectureText();
    const dir = fixture({ 'text.pt.md': 'Olá {{n}}.', 'text.en.md': 'Hello {{n}}.' });
    const resolveId = /** @type {Function} */ (plugin.resolveId);
    const load = /** @type {Function} */ (plugin.load);
    const id = resolveId.call({}, './text.md', join(dir, 'page.js'));
    const watched = [];
    const code = load.call({ addWatchFile: (/** @type {string} */ f) => watched.push(f) }, id);
    const mod = JSON.parse(code.replace(/^export default /, '').replace(/;\s*$/, ''));
    expect(mod).toEqual({
      pt: '<p>Olá <span data-slot="n"></span>.</p>',
      en: '<p>Hello <span data-slot="n"></span>.</p>',
      slots: ['n'],
    });
    expect(watched).toHaveLength(2);
    const bare = fixture({ 'text.pt.md': 'Olá.' });
    const id2 = resolveId.call({}, './text.md', join(bare, 'page.js'));
    expect(() => load.call({ addWatchFile() {} }, id2)).toThrow(/missing translation/);
    expect(resolveId.call({}, './other.md', join(dir, 'page.js'))).toBeNull();
  });
});
