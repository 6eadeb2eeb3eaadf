/**
 * The lecture's text as content (issue 36): each page's prose in Markdown, one file a language
 * beside the page's code (`src/pages/<id>/text.pt.md`, `text.en.md`), rendered once at build time
 * into the `{ pt, en }` record the page binds (`ctx.bindLecture`, src/app/ui/lecture.js). Nothing
 * of this ships: the page receives HTML.
 *
 * - Markdown by markdown-it (HTML allowed: the text is the course's own, not a visitor's).
 * - Formulas between `$…$` (inline) and `$$…$$` (a line of their own) typeset as MathML by temml;
 *   a formula temml cannot read is a build error that names the file and the formula.
 * - Placeholders by name: `{{name}}` alone on a line is a block the page puts there (a table, a
 *   plot, a control), `{{name}}` inside a sentence a word or number it writes (a measured
 *   figure). Each language must hold the same placeholders; the page must fill every one (the
 *   browser says which it did not).
 * - A page imports `./<id>/text.md`: no such file exists; the plugin reads one file a language
 *   (LANGS) and a missing one is a build error that names it, never an empty page.
 *
 * A third language: add its code to LANGS, a `text.<code>.md` beside every page's others (the
 * build names each one missing), and its column to the interface's messages (src/app/ui/i18n.js).
 */
import { readFileSync, existsSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import MarkdownIt from 'markdown-it';
import { tex } from '@mdit/plugin-tex';
import temml from 'temml';

/** The languages every page's text is written in, the lecture's first. */
export const LANGS = Object.freeze(['pt', 'en']);
/** What a page imports: its folder's text, in every language. */
export const TEXT_FILE = 'text.md';
const SLOT = /\{\{\s*([a-z][\w-]*)\s*\}\}/g;
const ROOT = resolve(import.meta.dirname, '../..');

/** A path as the error says it: from the repository's root. @param {string} file */
const shown = (file) => relative(ROOT, file) || file;

/**
 * One Markdown text as HTML.
 * @param {string} source @param {string} file  for the errors
 * @returns {{ html: string, slots: string[] }}  slots: the placeholders, in order
 */
export function renderText(source, file) {
  /** @type {string[]} */
  const slots = [];
  const md = new MarkdownIt({ html: true, typographer: false });
  md.use(tex, {
    delimiters: 'dollars',
    render: (content, displayMode) => {
      try {
        const math = temml.renderToString(content, { displayMode, throwOnError: true });
        // A displayed formula in a box that scrolls when it is wider than the column (a phone):
        // MathML's own box does not, and would widen the page.
        return displayMode ? `<div class="math-block">${math}</div>` : math;
      } catch (e) {
        throw new Error(
          `${shown(file)}: the formula $${content}$ does not typeset: ${/** @type {Error} */ (e).message}`,
          { cause: e },
        );
      }
    },
  });
  // A placeholder alone in its paragraph is a block; inside a sentence, a span.
  md.core.ruler.push('lecture_slots', (state) => {
    const tokens = state.tokens;
    for (let i = 0; i < tokens.length; i++) {
      const tok = tokens[i];
      if (tok.type !== 'inline') continue;
      const alone = tok.content.trim().match(/^\{\{\s*([a-z][\w-]*)\s*\}\}$/);
      if (
        alone &&
        tokens[i - 1]?.type === 'paragraph_open' &&
        tokens[i + 1]?.type === 'paragraph_close'
      ) {
        slots.push(alone[1]);
        const block = new state.Token('html_block', '', 0);
        block.content = `<div data-slot="${alone[1]}"></div>\n`;
        tokens.splice(i - 1, 3, block);
        i -= 1;
        continue;
      }
      for (const child of tok.children ?? []) {
        if (child.type !== 'text' || !SLOT.test(child.content)) continue;
        SLOT.lastIndex = 0;
        child.type = 'html_inline';
        child.content = md.utils.escapeHtml(child.content).replace(SLOT, (_, name) => {
          slots.push(name);
          return `<span data-slot="${name}"></span>`;
        });
      }
    }
  });
  const html = md.render(source);
  return { html: html.trim(), slots };
}

/**
 * A page's text in every language, from `dir/text.<lang>.md`.
 * @param {string} dir @param {readonly string[]} [langs]
 * @returns {{ text: Record<string, string>, slots: string[], files: string[] }}
 */
export function readLecture(dir, langs = LANGS) {
  /** @type {Record<string, string>} */
  const text = {};
  /** @type {string[]|null} */
  let slots = null;
  const files = [];
  for (const l of langs) {
    const file = join(dir, TEXT_FILE.replace(/\.md$/, `.${l}.md`));
    if (!existsSync(file))
      throw new Error(
        `missing translation: ${shown(file)} (every page's text is written in ${langs.join(', ')})`,
      );
    files.push(file);
    const r = renderText(readFileSync(file, 'utf8').replace(/^\uFEFF/, ''), file);
    text[l] = r.html;
    const names = [...r.slots].sort();
    if (slots && names.join() !== slots.join())
      throw new Error(
        `${shown(file)}: its placeholders {{${names.join('}} {{')}}} are not those of ${shown(files[0])} ({{${slots.join('}} {{')}}})`,
      );
    slots ??= names;
  }
  return { text, slots: slots ?? [], files };
}

const PREFIX = '\0lecture-text:';

/**
 * The Vite plugin: `import TEXT from './<id>/text.md'` gives the page `{ pt, en }` HTML, and the
 * placeholders' names (`TEXT.slots`, for the page host's check). Changing a text file reloads it.
 * @returns {import('vite').Plugin}
 */
export function lectureText() {
  return {
    name: 'lecture-text',
    enforce: 'pre',
    resolveId(id, importer) {
      if (!importer || !id.endsWith(`/${TEXT_FILE}`)) return null;
      return PREFIX + resolve(dirname(importer), dirname(id));
    },
    load(id) {
      if (!id.startsWith(PREFIX)) return null;
      const dir = id.slice(PREFIX.length);
      const { text, slots, files } = readLecture(dir);
      for (const f of files) this.addWatchFile(f);
      return `export default ${JSON.stringify({ ...text, slots })};\n`;
    },
  };
}
