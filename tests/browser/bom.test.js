/**
 * A shader saved with a UTF-8 byte-order mark (as editors on Windows save them) compiles, by
 * every way text enters the site: pasted into the editor, uploaded with its button, carried by a
 * share link, kept in the browser's storage. The mark is U+FEFF at the text's start, which a GLSL
 * compiler reads as a stray character on line 1 ("'?' : syntax error").
 */
import { describe, it, expect, afterEach } from 'vitest';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import { encodeShareLink } from '../../src/app/editor/edits.js';

const BOM = '\uFEFF';
const FILE = 'playground/book.frag';
/** One colour over the whole canvas: the page draws it only if the text compiled. */
const RED = `precision highp float;
void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }
`;

/** @type {import('puppeteer-core').Page[]} */
const opened = [];
afterEach(async () => {
  for (const p of opened.splice(0)) {
    if (p.isClosed()) continue;
    await p.evaluate(() => localStorage.clear()).catch(() => {});
    await p.close();
  }
});

async function open(/** @type {string} */ path) {
  const r = await openPage(path);
  opened.push(r.page);
  return r;
}

/** The canvas's centre pixel (RGB). @param {import('puppeteer-core').Page} page */
async function centre(page) {
  await page.evaluate(() => window.__lab.nextFrame());
  const img = await captureCanvas(page);
  const i = (img.width * (img.height >> 1) + (img.width >> 1)) * 4;
  return [...img.data.subarray(i, i + 3)];
}

/** Open the editor on the Book of Shaders file. @param {import('puppeteer-core').Page} page */
async function openEditor(page) {
  await page.click('[data-testid=edit]');
  await page.waitForSelector('[data-testid=editor] .cm-content');
  await page.select('[data-testid=file]', FILE);
}

/** What the editor's last compile said. @param {import('puppeteer-core').Page} page */
const lastCompile = (page) =>
  page.evaluate(() => {
    const r = window.__lab.editor.lastResult;
    return {
      ok: r?.ok ?? null,
      errors: (r?.diagnostics ?? [])
        .filter((/** @type {any} */ d) => d.severity === 'error')
        .map((/** @type {any} */ d) => `${d.line}: ${d.message}`),
      text: window.__lab.editor.text,
    };
  });

describe('a shader file that starts with a byte-order mark', () => {
  it('pasted into the editor: the mark is dropped, the text compiles', async () => {
    const { page, errors } = await open('page.html?p=playground&capture&lang=en&example=book');
    await openEditor(page);
    const before = await page.evaluate(() => window.__lab.editor.compiles);
    await page.click('.cm-content .cm-line');
    await page.waitForSelector('.cm-editor.cm-focused');
    await page.keyboard.down('Control');
    await page.keyboard.press('a');
    await page.keyboard.up('Control');
    await page.waitForFunction(() => window.__lab.editor.allSelected);
    await page.$eval(
      '.cm-content',
      (el, t) => {
        const data = new DataTransfer();
        data.setData('text/plain', t);
        el.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data, bubbles: true }));
      },
      BOM + RED,
    );
    await page.waitForFunction((n) => window.__lab.editor.compiles > n, {}, before);
    const r = await lastCompile(page);
    expect(r.errors).toEqual([]);
    expect(r.ok).toBe(true);
    expect(r.text).toBe(RED);
    expect(await centre(page)).toEqual([255, 0, 0]);
    expect(errors).toEqual([]);
  });

  it("uploaded with the editor's button: the mark is dropped, the text compiles", async () => {
    const dir = mkdtempSync(join(tmpdir(), 'shading-lab-bom-'));
    const file = join(dir, 'book.frag');
    // The bytes a Windows editor writes for "UTF-8 with BOM": EF BB BF, then the text.
    writeFileSync(file, Buffer.concat([Buffer.from([0xef, 0xbb, 0xbf]), Buffer.from(RED)]));
    const { page, errors } = await open('page.html?p=playground&capture&lang=en&example=book');
    await openEditor(page);
    const before = await page.evaluate(() => window.__lab.editor.compiles);
    const input = /** @type {import('puppeteer-core').ElementHandle<HTMLInputElement>} */ (
      await page.$('[data-testid=editor] .editor-bar input[type=file]')
    );
    await input.uploadFile(file);
    await page.waitForFunction((n) => window.__lab.editor.compiles > n, {}, before);
    const r = await lastCompile(page);
    expect(r.errors).toEqual([]);
    expect(r.text).toBe(RED);
    expect(await centre(page)).toEqual([255, 0, 0]);
    expect(errors).toEqual([]);
  });

  // The browser's own UTF-8 decoding (Blob.text()) drops one leading mark: the test above passes
  // without the site's help; a file that starts with two (a tool that adds a mark to a text that
  // had one) shows the editor's.
  it('uploaded with two marks (one more than the browser drops): both dropped', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'shading-lab-bom-'));
    const file = join(dir, 'book.frag');
    const mark = Buffer.from([0xef, 0xbb, 0xbf]);
    writeFileSync(file, Buffer.concat([mark, mark, Buffer.from(RED)]));
    const { page, errors } = await open('page.html?p=playground&capture&lang=en&example=book');
    await openEditor(page);
    const before = await page.evaluate(() => window.__lab.editor.compiles);
    const input = /** @type {import('puppeteer-core').ElementHandle<HTMLInputElement>} */ (
      await page.$('[data-testid=editor] .editor-bar input[type=file]')
    );
    await input.uploadFile(file);
    await page.waitForFunction((n) => window.__lab.editor.compiles > n, {}, before);
    const r = await lastCompile(page);
    expect(r.errors).toEqual([]);
    expect(r.text).toBe(RED);
    expect(errors).toEqual([]);
  });

  it("in a share link's texts: the page opens on the shared shader, compiled", async () => {
    const link = encodeShareLink({ [FILE]: BOM + RED });
    const { page, errors } = await open(`page.html?p=playground&capture&lang=en#${link}`);
    expect(await centre(page)).toEqual([255, 0, 0]);
    await openEditor(page);
    expect(await page.evaluate(() => window.__lab.editor.text)).toBe(RED);
    expect(errors).toEqual([]);
  });

  it("in the browser's stored edits: the page opens on the stored shader, compiled", async () => {
    const { page, errors } = await open('page.html?p=playground&capture&lang=en');
    await page.evaluate(
      (k, t) => localStorage.setItem(k, t),
      `shading-lab:edit:playground:${FILE}`,
      BOM + RED,
    );
    await page.reload({ waitUntil: 'load' });
    await page.waitForFunction('window.__lab && (window.__lab.ready || window.__lab.error)');
    expect(await page.evaluate(() => window.__lab.error ?? null)).toBe(null);
    expect(await centre(page)).toEqual([255, 0, 0]);
    await openEditor(page);
    expect(await page.evaluate(() => window.__lab.editor.text)).toBe(RED);
    expect(errors).toEqual([]);
  });
});
