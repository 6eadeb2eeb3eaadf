/**
 * Students edit the shaders live: errors at the right line (with and without a prelude), the last
 * good render kept, edits surviving a reload, share links (round trip, malformed, no HTML
 * injection), context loss and restore, the pipeline panel, and the playground's conventions.
 */
import { describe, it, expect, afterEach } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { captureCanvas, diffImages } from '../support/images.js';

/** @type {import('puppeteer-core').Page[]} */
const opened = [];
async function open(/** @type {string} */ path) {
  const r = await openPage(path);
  opened.push(r.page);
  return r;
}
afterEach(async () => {
  const p = opened[0];
  if (p && !p.isClosed()) await p.evaluate(() => localStorage.clear());
  for (const q of opened.splice(0)) if (!q.isClosed()) await q.close();
});

/** Open the editor and show `file`. */
async function edit(/** @type {import('puppeteer-core').Page} */ page, /** @type {string} */ file) {
  await page.click('[data-testid=edit]');
  await page.waitForFunction('window.__lab.editor');
  await page.evaluate((f) => window.__lab.editor.showFile(f), file);
}

/** Replace a substring of the current file, compile now (the debounce's end), and draw. */
async function change(
  /** @type {import('puppeteer-core').Page} */ page,
  /** @type {string} */ from,
  /** @type {string} */ to,
) {
  const r = await page.evaluate(
    (a, b) => {
      const e = window.__lab.editor;
      if (!e.text.includes(a)) throw new Error(`text not found: ${a}`);
      e.setText(e.file, e.text.replace(a, b));
      return e.flush();
    },
    from,
    to,
  );
  await page.evaluate(() => window.__lab.nextFrame());
  return r;
}

const same = (/** @type {any} */ a, /** @type {any} */ b) => diffImages(a, b).diffPixels === 0;

describe('the shader editor', () => {
  it('puts a compile error at the line the student sees, despite #include and #defines', async () => {
    const { page, errors } = await open('page.html?p=blinn-phong&capture&preset=studio');
    await edit(page, 'phong.frag');
    const before = await captureCanvas(page);
    const r = await change(page, 'gl_FragColor = vec4(', 'gl_FragColor = Vec4(');
    expect(r.ok).toBe(false);
    const lineOf = await page.evaluate(
      () => window.__lab.editor.text.split('\n').findIndex((l) => l.includes('Vec4(')) + 1,
    );
    expect(r.diagnostics[0]).toMatchObject({ file: 'phong.frag', line: lineOf, severity: 'error' });
    // Shown inline (CodeMirror's lint gutter) and in the message list.
    expect(await page.$$eval('.cm-lint-marker-error', (m) => m.length)).toBeGreaterThan(0);
    expect(await page.$eval('[data-testid=messages]', (e) => e.textContent)).toContain(
      `phong.frag:${lineOf}: error`,
    );
    // The last good program keeps rendering.
    expect(same(await captureCanvas(page), before)).toBe(true);
    expect(errors).toEqual([]);
  });

  it('an edit that compiles replaces the program, and survives a reload', async () => {
    const { page } = await open('page.html?p=blinn-phong&capture&preset=studio');
    await edit(page, 'gouraud.frag');
    const before = await captureCanvas(page);
    const r = await change(page, 'gl_FragColor = fColor;', 'gl_FragColor = vec4(fColor.bgr, 1.0);');
    expect(r.ok).toBe(true);
    const edited = await captureCanvas(page);
    expect(same(edited, before)).toBe(false);
    // Trusted once its first frame finished (a fence said so): only then does a load run it.
    await page.waitForFunction(() => window.__lab.editsVerified > 0);
    await page.reload();
    await page.waitForFunction('window.__lab.ready');
    expect(same(await captureCanvas(page), edited)).toBe(true);
    await edit(page, 'gouraud.frag');
    expect(await page.evaluate(() => window.__lab.editor.text)).toContain('fColor.bgr');
    // Reset to the lecture's version.
    await page.click('[data-testid=reset]');
    await page.evaluate(() => window.__lab.nextFrame());
    expect(same(await captureCanvas(page), before)).toBe(true);
    expect(
      await page.evaluate(() => Object.keys(localStorage).filter((k) => k.includes('edit:'))),
    ).toEqual([]);
  });

  it('a share link carries the edit (compressed) and opens the page with it', async () => {
    const { page } = await open('page.html?p=blinn-phong&capture&preset=studio');
    await edit(page, 'gouraud.frag');
    await change(page, 'gl_FragColor = fColor;', 'gl_FragColor = vec4(1.0 - fColor.rgb, 1.0);');
    const edited = await captureCanvas(page);
    await page.click('[data-testid=share]');
    const url = await page.$eval(
      '[data-testid=share-url]',
      (e) => /** @type {HTMLInputElement} */ (e).value,
    );
    expect(url).toMatch(/#shaders=[\w-]+$/);
    // A different stored edit must not be overwritten by opening the link.
    await page.evaluate(() => {
      localStorage.clear();
      localStorage.setItem('shading-lab:edit:blinn-phong:phong.frag', '// mine\n');
    });
    const { page: other, errors } = await open(url.replace(/^https?:\/\/[^/]+\//, ''));
    expect(same(await captureCanvas(other), edited)).toBe(true);
    expect(
      await other.evaluate(() => localStorage.getItem('shading-lab:edit:blinn-phong:phong.frag')),
    ).toBe('// mine\n');
    expect(errors).toEqual([]);
  });

  it('a malformed or oversized share link says so and changes nothing', async () => {
    const { page } = await open('page.html?p=blinn-phong&capture&preset=studio');
    const clean = await captureCanvas(page);
    for (const hash of ['#shaders=%%%garbage', `#shaders=${'A'.repeat(70000)}`]) {
      const { page: p } = await open(`page.html?p=blinn-phong&capture&preset=studio${hash}`);
      const status = await p.$eval('.stage .status', (e) => e.textContent);
      expect(status).toMatch(/share link/i);
      expect(same(await captureCanvas(p), clean)).toBe(true);
    }
  });

  it('student text is never inserted as HTML', async () => {
    const { page } = await open('page.html?p=playground&capture');
    await edit(page, 'playground/book.frag');
    const evil = '<img src=x onerror="window.__pwned = 1">';
    const r = await change(page, 'void main() {', `${evil}\nvoid main() {`);
    expect(r.ok).toBe(false);
    expect(await page.$eval('[data-testid=messages]', (e) => e.textContent)).toContain('<');
    expect(await page.evaluate(() => document.querySelectorAll('img').length)).toBe(0);
    expect(await page.evaluate(() => /** @type {any} */ (window).__pwned)).toBeUndefined();
  });

  it('a lost context is reported, the text kept, and the page recovers when it is restored', async () => {
    const { page } = await open('page.html?p=blinn-phong&capture&preset=studio');
    await edit(page, 'gouraud.frag');
    await change(page, 'gl_FragColor = fColor;', 'gl_FragColor = vec4(fColor.gbr, 1.0);');
    const edited = await captureCanvas(page);
    await page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
      /** @type {any} */ (window).__lose = /** @type {WebGL2RenderingContext} */ (
        c.getContext('webgl2')
      ).getExtension('WEBGL_lose_context');
      /** @type {any} */ (window).__lose.loseContext();
    });
    await page.waitForFunction('window.__lab.contextLost === true');
    expect(await page.$eval('.stage .status', (e) => e.textContent)).toMatch(/context was lost/);
    expect(await page.evaluate(() => window.__lab.editor.text)).toContain('fColor.gbr');
    await page.evaluate(() => /** @type {any} */ (window).__lose.restoreContext());
    await page.waitForFunction('window.__lab.contextLost === false');
    await page.evaluate(() => window.__lab.nextFrame());
    expect(same(await captureCanvas(page), edited)).toBe(true);
    expect(await page.evaluate(() => window.__lab.error)).toBeNull();
  });

  it('panel settings survive a lost context: the restored page draws what the student had set', async () => {
    const { page } = await open('page.html?p=blinn-phong&capture&preset=studio&lang=en');
    const fresh = await captureCanvas(page);
    // Set shininess in the panel as a student does: type into its box and commit.
    await setControl(page, 'shininess (β)', 3);
    await page.evaluate(() => window.__lab.nextFrame());
    const set = await captureCanvas(page);
    expect(same(set, fresh)).toBe(false);
    await page.evaluate(() => {
      const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
      const lose = /** @type {WebGL2RenderingContext} */ (c.getContext('webgl2')).getExtension(
        'WEBGL_lose_context',
      );
      /** @type {any} */ (window).__lose = lose;
      lose?.loseContext();
    });
    await page.waitForFunction('window.__lab.contextLost === true');
    await page.evaluate(() => /** @type {any} */ (window).__lose.restoreContext());
    await page.waitForFunction('window.__lab.contextLost === false');
    await page.evaluate(() => window.__lab.nextFrame());
    expect(same(await captureCanvas(page), set)).toBe(true);
    const shown = await page.evaluate(() =>
      [...document.querySelectorAll('.lil-controller.lil-number')]
        .filter((c) => /shininess/.test(c.querySelector('.lil-name')?.textContent ?? ''))
        .map((c) => /** @type {HTMLInputElement} */ (c.querySelector('input')).value),
    );
    expect(shown).toEqual(['3']);
    expect(await page.evaluate(() => window.__lab.error)).toBeNull();
  });

  it("the pipeline panel lists attributes, varyings and uniforms, with controls for the page's free uniforms", async () => {
    const { page } = await open('page.html?p=playground&capture');
    await edit(page, 'playground/book.frag');
    const panel = await page.$eval('[data-testid=pipeline]', (e) => e.textContent);
    expect(panel).toContain('vec4 vPosition');
    expect(panel).toMatch(/vec2 u_resolution/);
    const before = await captureCanvas(page);
    const r = await change(
      page,
      'uniform float u_time;',
      'uniform float u_time;\nuniform float gain;',
    );
    expect(r.ok).toBe(true);
    await change(
      page,
      'gl_FragColor = vec4(color, 1.0);',
      'gl_FragColor = vec4(color * gain, 1.0);',
    );
    // gain defaults to 0: black; its control sets it.
    expect(same(await captureCanvas(page), before)).toBe(false);
    await page.waitForFunction(() =>
      [...document.querySelectorAll('[data-testid=pipeline] .lil-name')].some(
        (n) => n.textContent === 'gain',
      ),
    );
    await setControl(page, 'gain', 0.5, '[data-testid=pipeline]');
    await page.evaluate(() => window.__lab.nextFrame());
    // A language switch rewrites the panel's words and keeps what the student set.
    const words = () =>
      page.$eval('[data-testid=pipeline]', (p) => ({
        title: p.querySelector('.lil-title')?.textContent,
        gain: /** @type {HTMLInputElement|null} */ (p.querySelector('.lil-number input'))?.value,
      }));
    expect(await words()).toEqual({ title: 'Free uniforms', gain: '0.5' });
    await page.click('[data-testid=lang]');
    await page.waitForFunction(() => document.documentElement.lang === 'pt-BR');
    expect(await words()).toEqual({ title: 'Uniformes livres', gain: '0,5' });
    await setControl(page, 'gain', 1, '[data-testid=pipeline]');
    await page.evaluate(() => window.__lab.nextFrame());
    expect(same(await captureCanvas(page), before)).toBe(true);
  });
});

describe('the playground', () => {
  it('runs a Shadertoy shader (wrapped) with errors at the student’s own lines', async () => {
    const { page, errors } = await open('page.html?p=playground&capture&example=shadertoy');
    await edit(page, 'playground/shadertoy.frag');
    const r = await change(
      page,
      'fragColor = vec4(col, 1.0);',
      'fragColor = vec4(col, 1.0) + undefinedThing;',
    );
    expect(r.ok).toBe(false);
    const lineOf = await page.evaluate(
      () => window.__lab.editor.text.split('\n').findIndex((l) => l.includes('undefinedThing')) + 1,
    );
    expect(
      r.diagnostics.some(
        (d) =>
          d.file === 'playground/shadertoy.frag' &&
          d.line === lineOf &&
          /undefinedThing/.test(d.message),
      ),
    ).toBe(true);
    expect(errors).toEqual([]);
  });

  it('a Book of Shaders shader and a Shadertoy shader draw something that depends on time', async () => {
    for (const example of ['book', 'shadertoy']) {
      const { page } = await open(`page.html?p=playground&capture&example=${example}`);
      const a = await captureCanvas(page);
      await page.evaluate(() => (window.__lab.view.clock.time += 0.7));
      await page.evaluate(() => window.__lab.nextFrame());
      const b = await captureCanvas(page);
      expect(same(a, b), example).toBe(false);
      const lit = a.data.filter((v, i) => i % 4 !== 3 && v > 20).length;
      expect(lit).toBeGreaterThan(a.width * a.height);
    }
  });
});
