/**
 * Scenes as data: what each page built, and that it is only what the page draws. The figures come
 * from two sides: the scene's own report (the panel section "What this scene built") and a
 * witness outside the site that wraps WebGL itself (support/glTrace.js). Every capture of the
 * screenshot suite is checked the same way (support/minimal.js); here, what changes over time:
 * lights switched, variants, rebuilds, remounts.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { readyPages } from '../../src/course.js';
import { meshAttributes } from '../../src/shading/features.js';

const PAGES = readyPages().map((p) => p.id);

describe.concurrent('what each scene built, and nothing more', () => {
  it('an unlit mesh uploads no normals: the light markers; the lit teapot does', async () => {
    const { page } = await openPage('page.html?p=teapot&capture&scale=0.25', { trace: true });
    try {
      const r = await page.evaluate(() => window.__lab.sceneReport());
      const markers = r.meshes.find((/** @type {any} */ m) => m.label === 'light markers');
      const teapot = r.meshes.find((/** @type {any} */ m) => m.label === 'teapot');
      expect(markers.attributes).toEqual(['positions']);
      expect(teapot.attributes).toEqual(['positions', 'normals']);
      expect(meshAttributes(['vPosition'])).toEqual(markers.attributes);
    } finally {
      await page.close();
    }
  });

  it('n lights on compile exactly n lights, and no program is linked twice in a session', async () => {
    const { page, errors } = await openPage('page.html?p=teapot&capture&scale=0.25', {
      trace: true,
    });
    try {
      const defines = [];
      for (const on of [1, 2, 3, 4, 2, 1]) {
        await page.evaluate(
          (n) =>
            window.__lab.update((/** @type {any} */ p) =>
              p.lights.forEach(
                (/** @type {any} */ l, /** @type {number} */ i) => (l.enabled = i < n),
              ),
            ),
          on,
        );
        const r = await page.evaluate(() => window.__lab.sceneReport());
        const lit = r.programs.filter((/** @type {any} */ p) => p.defines?.NUM_LIGHTS);
        expect(lit.length, `${on} lights`).toBe(1);
        defines.push(lit[0].defines.NUM_LIGHTS);
      }
      expect(defines).toEqual([1, 2, 3, 4, 2, 1]);
      // Back and forth between shadings and levels: every variant is linked once.
      await setControl(page, 'shading', 'Gouraud (per vertex)');
      await page.evaluate(() => window.__lab.nextFrame());
      await setControl(page, 'shading', 'Phong (per fragment)');
      await setControl(page, 'tessellation level', 20);
      await page.evaluate(() => window.__lab.nextFrame());
      await setControl(page, 'shading', 'Gouraud (per vertex)');
      await setControl(page, 'tessellation level', 10);
      await page.evaluate(() => window.__lab.nextFrame());
      const links = await page.evaluate(() => [...window.__glTrace.links.values()]);
      expect(links.length).toBeGreaterThanOrEqual(6);
      expect(links.every((n) => n === 1)).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('rebuilding geometry frees what it replaced: GL objects return to where they started', async () => {
    const { page, errors } = await openPage('page.html?p=teapot&capture&scale=0.25', {
      trace: true,
    });
    try {
      const start = await page.evaluate(() => window.__glTrace.live());
      for (const level of [20, 4, 33, 10]) {
        await setControl(page, 'tessellation level', level);
        await page.evaluate(() => window.__lab.nextFrame());
      }
      await setControl(page, 'normals', 'averaged (Gouraud)');
      await page.evaluate(() => window.__lab.nextFrame());
      await setControl(page, 'normals', 'patch (dP/du × dP/dv)');
      await page.evaluate(() => window.__lab.nextFrame());
      const end = await page.evaluate(() => window.__glTrace.live());
      expect(end).toEqual(start);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the report is on every page, folded, in both languages', async () => {
    const { page, errors } = await openPage('page.html?p=compare&capture&lang=pt&scale=0.25');
    try {
      const closed = await page.$eval('[data-testid=scene-report]', (d) => d.hasAttribute('open'));
      expect(closed).toBe(false);
      await page.click('[data-testid=scene-report] summary');
      await page.evaluate(() => window.__lab.nextFrame());
      const pt = await page.$eval('[data-testid=scene-report] pre', (p) => p.textContent);
      expect(pt).toMatch(/^Programas \(\d+\)/);
      expect(pt).toMatch(/difference\.frag/);
      expect(pt).toMatch(/Alvos e texturas/);
      expect(pt).toMatch(/Gouraud \(alvo\)/);
      expect(pt).toMatch(/bule \(normais das faces\): \d+ vértices/);
      expect(pt).toMatch(
        /Último quadro: \d+ chamadas de desenho, \d+ mudanças de estado, 3 limpezas/,
      );
      await page.click('[data-testid=lang]');
      const en = await page.$eval('[data-testid=scene-report] pre', (p) => p.textContent);
      expect(en).toMatch(/^Programs \(\d+\)/);
      expect(en).toMatch(/teapot \(face normals\): \d+ vertices, \d+ triangles/);
      expect(en).toMatch(/Gouraud \(target\)/);
      expect(en).toMatch(/NUM_LIGHTS=\d/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

/**
 * Listeners on window, document and the canvas, read through the DevTools protocol, as sorted
 * "target:type" names.
 */
async function domListeners(/** @type {import('puppeteer-core').Page} */ page) {
  const cdp = await page.createCDPSession();
  try {
    /** @type {string[]} */
    const all = [];
    for (const expr of ['window', 'document', 'document.querySelector("canvas")']) {
      const { result } = await cdp.send('Runtime.evaluate', { expression: expr });
      const { listeners } = await cdp.send('DOMDebugger.getEventListeners', {
        objectId: /** @type {string} */ (result.objectId),
      });
      for (const l of listeners)
        all.push(`${expr.replace(/document\.querySelector.*/, 'canvas')}:${l.type}`);
    }
    return all.sort();
  } finally {
    await cdp.detach();
  }
}

/**
 * What a library adds once per document when its module is first evaluated, not per mount:
 * uPlot (the plots of the buffers pages) listens on window for resize, scroll (capture) and its
 * own dppxchange, for all its plots, and never removes them. Those may appear after the visits.
 */
const ONCE_PER_DOCUMENT = ['window:dppxchange', 'window:resize', 'window:scroll'];

describe('mount and unmount', () => {
  it('visiting every page in place and back, editor open (context lost and restored each time): each draws with no error, and GL objects and listeners return to where they started', async () => {
    const first = PAGES[0];
    const { page, errors } = await openPage(`page.html?p=${first}&scale=0.25`, { trace: true });
    try {
      const count = async () => ({
        gl: await page.evaluate(() => window.__glTrace.live()),
        lang: await page.evaluate(() => window.__lab.langListeners()),
        dom: await domListeners(page),
      });
      // Each page reached in place draws a frame with no error, as the lecture's order (and
      // the presentation keys, keyboard.test.js) reach them.
      const visit = async (/** @type {string} */ id) =>
        expect(
          await page.evaluate(async (to) => {
            const lab = /** @type {any} */ (window).__lab;
            const frames = lab.frames;
            lab.switchTo(to);
            // Mounted when the page shown is `to` and a frame has been drawn since.
            while (lab.page !== to || lab.contextLost || !(lab.frames > frames))
              await new Promise((r) => setTimeout(r, 20));
            await lab.nextFrame();
            const error = lab.error;
            // The editor open too: what it binds goes with its page.
            /** @type {HTMLButtonElement} */ (document.querySelector('[data-testid=edit]')).click();
            while (!lab.editor) await new Promise((r) => setTimeout(r, 20));
            return [to, error];
          }, id),
        ).toEqual([id, null]);
      await page.click('[data-testid=edit]');
      await page.waitForFunction(() => window.__lab.editor, { polling: 100 });
      const start = await count();
      expect(start.gl.program).toBeGreaterThan(0);
      for (const id of [...PAGES.slice(1), first]) await visit(id);
      const end = await count();
      expect({ ...end, dom: end.dom.length }).toEqual({
        ...start,
        dom: start.dom.length + ONCE_PER_DOCUMENT.length,
      });
      // The extra ones are exactly the library's, once each.
      const extra = [...end.dom];
      for (const l of start.dom) extra.splice(extra.indexOf(l), 1);
      expect(extra).toEqual(ONCE_PER_DOCUMENT);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
    // Forty page switches with the editor opened each time: about 48 s on a quiet 2-CPU machine,
    // past the default 120 s with a second suite running beside it (seen). Sized for that.
  }, 360_000);
});
