/**
 * Where students work: the code beside the picture on a wide screen, the canvas in view above it
 * on a phone, nothing wider than the screen; a texture of their own; the canvas saved as PNG.
 * Through the page as a student uses it (clicks, typing, a file chooser, a download).
 */
import { describe, it, expect } from 'vitest';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PNG } from 'pngjs';
import { openPage } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';
import { seriousViolations } from '../support/axe.js';

/** Is the element's box inside the viewport? @param {import('puppeteer-core').Page} page */
const inView = (page, /** @type {string} */ selector) =>
  page.$eval(selector, (e) => {
    const r = e.getBoundingClientRect();
    return (
      r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth && r.width > 0
    );
  });

/** Blinn-Phong at 1280 × 800 in English, its editor open. */
async function openEditorWide() {
  const opened = await openPage('page.html?p=blinn-phong&lang=en', { width: 1280, height: 800 });
  try {
    await opened.page.click('[data-testid=edit]');
    await opened.page.waitForSelector('[data-testid=editor] .cm-content');
  } catch (e) {
    await opened.page.close();
    throw e;
  }
  return opened;
}

describe('the editor beside the canvas', () => {
  it('at 1280 x 800 code and canvas are side by side, both in view with the cursor, the split moves', async () => {
    const { page, errors } = await openEditorWide();
    try {
      await page.click('.cm-content');
      await page.waitForSelector('.cm-editor.cm-focused');
      await page.keyboard.type('// mine');
      const box = (/** @type {string} */ s) =>
        page.$eval(s, (e) => {
          const r = e.getBoundingClientRect();
          return { x: r.x, y: r.y, w: r.width, h: r.height };
        });
      const canvas = await box('canvas');
      const code = await box('.cm-editor');
      expect(code.x).toBeGreaterThan(canvas.x + canvas.w - 1); // beside, not below
      expect(await inView(page, 'canvas')).toBe(true);
      expect(await inView(page, '.cm-cursor')).toBe(true);
      // The split, by keyboard: the picture gets wider.
      await page.focus('[data-testid=splitter]');
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(
        (w) => document.querySelector('canvas')?.getBoundingClientRect().width > w,
        {},
        canvas.w,
      );
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBe(1280);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('at 390 x 844 the canvas stays in view while typing, and nothing scrolls sideways', async () => {
    const { page, errors } = await openPage('page.html?p=blinn-phong&lang=en', {
      width: 390,
      height: 844,
    });
    try {
      await page.click('[data-testid=edit]');
      await page.waitForSelector('[data-testid=editor] .cm-content');
      await page.click('.cm-content');
      await page.waitForSelector('.cm-editor.cm-focused');
      await page.keyboard.down('Control');
      await page.keyboard.press('End');
      await page.keyboard.up('Control');
      await page.keyboard.type('\n// typing at the end of the file');
      expect(await inView(page, 'canvas')).toBe(true);
      expect(await inView(page, '.cm-cursor')).toBe(true);
      expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBe(390);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('open, it passes axe in both languages and both themes: named file list and code, readable colours', async () => {
    const { page, errors } = await openEditorWide();
    try {
      // With a compile's messages shown (a list inside the live region).
      await page.click('.cm-content .cm-line');
      await page.keyboard.press('End');
      await page.keyboard.type(' ');
      await page.waitForSelector('[data-testid=messages] li[data-testid=compile-state]');
      expect(['en dark', ...(await seriousViolations(page))]).toEqual(['en dark']);
      await page.click('[data-testid=lang]');
      await page.waitForFunction(() => document.documentElement.lang === 'pt-BR');
      expect(
        await page.$eval('.cm-content', (e) => e.getAttribute('aria-label')),
        'the code is named in the page language',
      ).toBe('Código do shader');
      expect(['pt dark', ...(await seriousViolations(page))]).toEqual(['pt dark']);
      await page.emulateMediaFeatures([{ name: 'prefers-color-scheme', value: 'light' }]);
      await page.waitForFunction(() => document.documentElement.dataset.theme === 'light');
      expect(['pt light', ...(await seriousViolations(page))]).toEqual(['pt light']);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('a texture and a picture of their own', () => {
  it('an uploaded image is the sampler2D the shader reads', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'shading-lab-texture-'));
    // A 4 x 4 image of one colour.
    const png = new PNG({ width: 4, height: 4 });
    for (let i = 0; i < 16; i++) png.data.set([200, 40, 120, 255], i * 4);
    const file = join(dir, 'mine.png');
    writeFileSync(file, PNG.sync.write(png));
    const { page, errors } = await openPage('page.html?p=playground&capture&example=book');
    try {
      await page.click('[data-testid=edit]');
      await page.waitForSelector('[data-testid=editor] .cm-content');
      const sampling = `precision highp float;
uniform vec2 u_resolution;
uniform sampler2D u_tex0;
void main() { gl_FragColor = texture2D(u_tex0, gl_FragCoord.xy / u_resolution); }
`;
      await page.evaluate((t) => {
        const e = window.__lab.editor;
        e.setText(e.file, t);
        e.flush();
      }, sampling);
      await page.evaluate(() => window.__lab.nextFrame());
      const centre = async () => {
        const img = await captureCanvas(page);
        const i = (img.width * (img.height >> 1) + (img.width >> 1)) * 4;
        return [...img.data.subarray(i, i + 3)];
      };
      // The default texture (made by code) is not the uploaded colour.
      expect(await centre()).not.toEqual([200, 40, 120]);
      const input = await page.$('[data-testid=texture-file]');
      const frames = await page.evaluate(() => window.__lab.frames);
      await /** @type {import('puppeteer-core').ElementHandle<HTMLInputElement>} */ (
        input
      ).uploadFile(file);
      await page.waitForFunction((n) => window.__lab.frames > n, {}, frames);
      expect(await centre()).toEqual([200, 40, 120]);
      // Not an image: said, and the texture stays.
      const bad = join(dir, 'notes.png');
      writeFileSync(bad, 'not a picture');
      await /** @type {import('puppeteer-core').ElementHandle<HTMLInputElement>} */ (
        input
      ).uploadFile(bad);
      await page.waitForFunction(() =>
        document.querySelector('.stage .status')?.textContent?.includes('could not be read'),
      );
      expect(await centre()).toEqual([200, 40, 120]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });

  it('"Save image (PNG)" downloads the canvas as drawn', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'shading-lab-download-'));
    const { page, errors } = await openPage('page.html?p=teapot&capture');
    try {
      const session = await page.createCDPSession();
      await session.send('Browser.setDownloadBehavior', {
        behavior: 'allow',
        downloadPath: dir,
        browserContextId: page.browserContext().id,
      });
      const shown = await captureCanvas(page);
      await page.click('[data-testid=save-png]');
      await page.waitForFunction(() => window.__lab.savedPngBytes > 0);
      let files = [];
      for (
        let i = 0;
        i < 100 && !(files = readdirSync(dir)).includes('shading-lab-teapot.png');
        i++
      ) {
        await new Promise((r) => setTimeout(r, 50)); // polling the download folder
      }
      expect(files).toContain('shading-lab-teapot.png');
      const saved = PNG.sync.read(readFileSync(join(dir, 'shading-lab-teapot.png')));
      expect([saved.width, saved.height]).toEqual([shown.width, shown.height]);
      expect(Buffer.compare(saved.data, shown.data)).toBe(0);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
