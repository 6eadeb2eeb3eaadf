/**
 * The site as a user meets it: the index in the lecture's order with no dead links, the language
 * switch (remembered), the real compile log on the corrections page, orbiting, and rendering only
 * on demand.
 */
import { describe, it, expect } from 'vitest';
import { animationFrames, openPage, setControl, viewLinkOf } from '../support/pages.js';
import { captureCanvas, diffImages } from '../support/images.js';
import { pages } from '../../src/course.js';

describe('the course index', () => {
  it('lists every section in the lecture order; built ones link, the reading is listed, others say "coming"', async () => {
    const { page, errors } = await openPage('?lang=en', { waitReady: false });
    try {
      await page.waitForSelector('ol.toc li');
      const items = await page.$$eval('ol.toc li', (lis) =>
        lis.map((li) => ({
          id: li.getAttribute('data-page'),
          href: li.querySelector('a')?.getAttribute('href') ?? null,
          coming: !!li.querySelector('.coming'),
          text: li.textContent,
        })),
      );
      expect(items.map((i) => i.id)).toEqual(pages.map((p) => p.id));
      for (const item of items) {
        const entry = pages.find((p) => p.id === item.id);
        if (entry?.load) expect(item.href).toBe(`page.html?p=${item.id}`);
        else if (entry?.reading) {
          expect(item.href === null && !item.coming).toBe(true);
          expect(item.text).toContain(entry.summary.en);
        } else expect(item.href === null && item.coming).toBe(true);
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('language', () => {
  it('switches between Portuguese and English and remembers the choice', async () => {
    const { page, errors } = await openPage('page.html?p=blinn-phong');
    try {
      await page.evaluate(() => localStorage.removeItem('shading-lab:lang'));
      await page.reload();
      await page.waitForFunction('window.__lab.ready');
      const before = await page.$eval('h1', (h) => h.textContent);
      await page.click('button[data-testid="lang"]');
      const after = await page.$eval('h1', (h) => h.textContent);
      expect(after).not.toBe(before);
      // The canvas is named after the scene, in the language shown.
      expect(await page.$eval('canvas', (c) => c.getAttribute('aria-label'))).toBe(after);
      expect([before, after].sort()).toEqual(
        [
          'Blinn-Phong na esfera: por vértice e por fragmento',
          'Blinn-Phong on a sphere: per vertex and per fragment',
        ].sort(),
      );
      await page.reload();
      await page.waitForFunction('window.__lab.ready');
      expect(await page.$eval('h1', (h) => h.textContent)).toBe(after);
      expect(await page.$eval('html', (h) => h.lang)).toBe(
        after?.startsWith('Blinn-Phong na') ? 'pt-BR' : 'en',
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe("the lecture's shaders page", () => {
  it("shows this browser's compile errors at the printed listing's own lines", async () => {
    const { page, errors } = await openPage('page.html?p=lecture-shaders&capture');
    try {
      const gouraud = await page.$eval(
        '[data-testid="log-lecture/printed-gouraud.vert"]',
        (e) => e.textContent,
      );
      const phong = await page.$eval(
        '[data-testid="log-lecture/printed-phong.vert"]',
        (e) => e.textContent,
      );
      // Line numbers are those of shaders/lecture/printed-*.vert as the page lists them.
      expect(gouraud).toMatch(/printed-gouraud\.vert:14: error: '\*' : wrong operand types/);
      expect(gouraud).toMatch(
        /printed-gouraud\.vert:25: error: 'AmbientProduct' : undeclared identifier/,
      );
      expect(gouraud).toMatch(/printed-gouraud\.vert:28: error: 'Vec4' : syntax error/);
      expect(phong).toMatch(/printed-phong\.vert:21: error: ';' : syntax error/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('camera and rendering on demand', () => {
  it('a drag orbits, a double click resets, and nothing draws while nothing changes', async () => {
    const { page, errors } = await openPage('page.html?p=blinn-phong&preset=studio&lang=en', {
      width: 1400,
    });
    try {
      await animationFrames(page, 10); // the first frame and the first resize
      const frames0 = await page.evaluate(() => window.__lab.frames);
      await animationFrames(page, 20);
      const idle = await page.evaluate(() => window.__lab.frames);
      expect(idle).toBe(frames0);

      const box = await page.$eval('canvas', (c) => {
        const r = c.getBoundingClientRect();
        return { x: r.x, y: r.y, w: r.width, h: r.height };
      });
      await page.mouse.move(box.x + box.w * 0.3, box.y + box.h * 0.5);
      await page.mouse.down();
      await page.mouse.move(box.x + box.w * 0.45, box.y + box.h * 0.55, { steps: 5 });
      await page.mouse.up();
      await page.waitForFunction((n) => window.__lab.frames > n, {}, idle);
      const yaw = await page.evaluate(() => window.__lab.orbit.state.yaw);
      expect(yaw).not.toBeCloseTo(0.6, 3);
      await page.mouse.click(box.x + box.w * 0.3, box.y + box.h * 0.5, { clickCount: 2 });
      await page.waitForFunction(() => Math.abs(window.__lab.orbit.state.yaw - 0.6) < 1e-9);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('full screen (button or F) fills the screen at the page shape, labels on their views', async () => {
    const { page, errors } = await openPage('page.html?p=blinn-phong&lang=en', {
      width: 1280,
      height: 900,
    });
    try {
      const layout = () =>
        page.evaluate(() => {
          const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
          const r = c.getBoundingClientRect();
          const labels = [...document.querySelectorAll('.vlabel')].map((e) => {
            const b = e.getBoundingClientRect();
            return { x: b.x, y: b.y };
          });
          return {
            full: document.fullscreenElement?.className ?? null,
            css: [r.x, r.y, r.width, r.height].map(Math.round),
            buffer: [c.width, c.height],
            labels,
            frames: window.__lab.frames,
            button: document.querySelector('[data-testid=fullscreen]')?.textContent,
            // Where the control panel is, and whether it is folded.
            panelIn: document.querySelector('.lil-gui.lil-root')?.closest('.stage, .side')
              ?.className,
            panelClosed: document
              .querySelector('.lil-gui.lil-root')
              ?.classList.contains('lil-closed'),
          };
        });
      const before = await layout();
      expect(before.full).toBeNull();
      expect(before.button).toBe('Full screen (F)');
      await page.click('[data-testid=fullscreen]');
      await page.waitForFunction(
        (n) => document.fullscreenElement && window.__lab.frames > n,
        {},
        before.frames,
      );
      const full = await layout();
      expect(full.full).toBe('stage');
      expect(full.button).toBe('Exit full screen');
      // 1280 x 900 holds a 16:9 canvas of 1280 x 720, centred: 90 px above and below.
      expect(full.css).toEqual([0, 90, 1280, 720]);
      expect(full.buffer).toEqual([1280, 720]);
      // Each view's label sits at the top left of its view, inside the canvas.
      expect(full.labels.length).toBe(2);
      expect(full.labels[0].y).toBe(94);
      expect(full.labels[1].x).toBeCloseTo(640 + 4, 0);
      // The control panel floats over the stage, folded until the lecturer opens it.
      expect([full.panelIn, full.panelClosed]).toEqual(['stage', true]);
      // F leaves it again (the key works outside text fields) and the page is as before.
      await page.keyboard.press('f');
      await page.waitForFunction(() => !document.fullscreenElement);
      await page.waitForFunction(
        (w) => document.querySelector('canvas')?.width === w,
        {},
        before.buffer[0],
      );
      const after = await layout();
      expect(after.css).toEqual(before.css);
      expect(after.labels).toEqual(before.labels);
      expect([before.panelIn, before.panelClosed]).toEqual(['side', false]);
      expect([after.panelIn, after.panelClosed]).toEqual(['side', false]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('capture mode ignores the viewport size and device pixel ratio', async () => {
    const a = await openPage('page.html?p=blinn-phong&capture', { width: 1000, height: 700 });
    const b = await openPage('page.html?p=blinn-phong&capture', { width: 1600, height: 1000 });
    try {
      const [ia, ib] = [await captureCanvas(a.page), await captureCanvas(b.page)];
      expect([ia.width, ia.height]).toEqual([800, 450]);
      expect(diffImages(ia, ib).diffPixels).toBe(0);
    } finally {
      await a.page.close();
      await b.page.close();
    }
  });
});

describe('without WebGL 2', () => {
  it('the page says so where the user looks, and nothing throws', async () => {
    const { getContext } = await import('../support/pages.js');
    const { inject } = await import('vitest');
    const b = await getContext();
    const page = await b.newPage();
    /** @type {string[]} */
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(String(e)));
    try {
      await page.evaluateOnNewDocument(() => {
        const original = HTMLCanvasElement.prototype.getContext;
        // @ts-ignore: a browser without WebGL 2
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return type === 'webgl2' ? null : original.call(this, type, ...rest);
        };
      });
      await page.goto(new URL('page.html?p=blinn-phong&lang=en', inject('baseUrl')).href);
      await page.waitForFunction(() => document.querySelector('.stage .status')?.textContent);
      expect(await page.$eval('.stage .status', (e) => e.textContent)).toMatch(
        /WebGL 1 but not WebGL 2|WebGL is not available/,
      );
      expect(pageErrors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('parameters out of range', () => {
  it('a bad URL parameter gets a message and a sane value, not NaN: not a number takes the default, out of range is clamped', async () => {
    const { page, errors } = await openPage(
      'page.html?p=parametric&capture&surface=supertoroid&e1=abc&e2=1e9',
    );
    try {
      const status = await page.$eval('.stage .status', (e) => e.textContent);
      expect(status).toMatch(/e1=abc is outside \[0.01, 20\]; using 0.3\./);
      expect(status).toMatch(/e2=1e9 is outside \[0.01, 20\]; using 20\./);
      expect(await page.evaluate(() => window.__lab.view.params.e1)).toBe(0.3);
      expect(await page.evaluate(() => window.__lab.view.params.e2)).toBe(20);
      expect(await page.evaluate(() => window.__lab.nonFinitePixels())).toBe(0);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('render scale', () => {
  it('scale= renders a fraction of the pixels at the same size; out of range is clamped, with a message', async () => {
    const a = await openPage('page.html?p=meshes&capture&scale=0.25');
    const b = await openPage('page.html?p=meshes&capture&scale=7');
    try {
      const size = (/** @type {import('puppeteer-core').Page} */ p) =>
        p.$eval('canvas', (c) => [c.width, c.height, c.getBoundingClientRect().width]);
      expect(await size(a.page)).toEqual([200, 113, 800]);
      expect(await a.page.$eval('.stage .status', (e) => e.textContent)).toBe('');
      expect(await size(b.page)).toEqual([800, 450, 800]);
      expect(await b.page.$eval('.stage .status', (e) => e.textContent)).toMatch(
        /scale=7 is outside \[0.1, 1\]; using 1\./,
      );
      expect([...a.errors, ...b.errors]).toEqual([]);
    } finally {
      await a.page.close();
      await b.page.close();
    }
  });
});

describe('presets', () => {
  it('choosing the slide\'s values ("lecture") in the panel gives the same frame as opening the page with them', async () => {
    // One page at a time: a tab in the background gets no animation frames.
    const a = await openPage('page.html?p=blinn-phong&capture');
    expect(await a.page.evaluate(() => window.__lab.view.params.preset)).toBe('studio');
    await a.page.select('.lil-gui select', 'lecture');
    await a.page.evaluate(() => window.__lab.nextFrame());
    const ia = await captureCanvas(a.page);
    await a.page.close();
    const b = await openPage('page.html?p=blinn-phong&capture&preset=lecture');
    try {
      expect(diffImages(ia, await captureCanvas(b.page)).diffPixels).toBe(0);
    } finally {
      await b.page.close();
    }
  });
});

describe('view links', () => {
  it('"link to this view" carries the camera and the panel: the link opens the same frame', async () => {
    const a = await openPage('page.html?p=teapot&capture');
    // The panel's material list: chosen through the control, as a lecturer would.
    await setControl(a.page, 'material', 'chrome');
    await a.page.evaluate(() => {
      window.__lab.orbit.rotate(0.8, -0.2);
      window.__lab.orbit.zoom(1.3);
      return window.__lab.nextFrame();
    });
    const before = await captureCanvas(a.page);
    const url = await viewLinkOf(a.page);
    await a.page.close();
    expect(url).toMatch(/#view=/);
    const b = await openPage(url.slice(url.indexOf('page.html')));
    const c = await openPage('page.html?p=teapot&capture');
    try {
      expect(diffImages(before, await captureCanvas(b.page)).diffPixels).toBe(0);
      expect(diffImages(before, await captureCanvas(c.page)).diffPixels).toBeGreaterThan(1000);
      expect(b.errors).toEqual([]);
    } finally {
      await b.page.close();
      await c.page.close();
    }
  });

  // Every page's own link: tests/browser/every-page.test.js (one load a page, with axe).

  it('a damaged view link says so, and the page opens with its own settings', async () => {
    const a = await openPage('page.html?p=teapot&capture#view=not-a-view');
    const plain = await openPage('page.html?p=teapot&capture');
    try {
      const status = await a.page.$eval('.status', (e) => e.textContent ?? '');
      expect(status).toMatch(/view link is damaged/);
      expect(
        diffImages(await captureCanvas(a.page), await captureCanvas(plain.page)).diffPixels,
      ).toBe(0);
    } finally {
      await a.page.close();
      await plain.page.close();
    }
  });
});

describe('normals made visible', () => {
  it('ticking "show the normals" draws the same frame as vectors=1, and unticking removes them', async () => {
    const a = await openPage('page.html?p=mesh-normals&capture');
    const plain = await captureCanvas(a.page);
    const tick = async () => {
      await setControl(a.page, 'show the normals', 'click');
      await a.page.evaluate(() => window.__lab.nextFrame());
    };
    await tick();
    const shown = await captureCanvas(a.page);
    await tick();
    const hidden = await captureCanvas(a.page);
    await a.page.close();
    const b = await openPage('page.html?p=mesh-normals&capture&vectors=1');
    try {
      expect(diffImages(shown, await captureCanvas(b.page)).diffPixels).toBe(0);
      expect(diffImages(plain, shown).diffPixels).toBeGreaterThan(500);
      expect(diffImages(plain, hidden).diffPixels).toBe(0);
    } finally {
      await b.page.close();
    }
  });
});

describe('teapot lights', () => {
  it('a light marker can be dragged in the scene (and the camera does not orbit)', async () => {
    const { page, errors } = await openPage('page.html?p=teapot&lang=en');
    try {
      await page.evaluate(() => window.__lab.nextFrame());
      const before = await page.evaluate(() => [...window.__lab.view.params.lights[0].position]);
      const s = await page.evaluate(() => window.__lab.view.lightOnScreen(0));
      const box = await page.$eval('canvas', (c) => {
        const r = c.getBoundingClientRect();
        return { x: r.x, y: r.y };
      });
      expect(s).not.toBeNull();
      await page.mouse.move(box.x + s.x, box.y + s.y);
      await page.mouse.down();
      await page.mouse.move(box.x + s.x + 80, box.y + s.y + 30, { steps: 6 });
      await page.mouse.up();
      await page.evaluate(() => window.__lab.nextFrame());
      const after = await page.evaluate(() => [...window.__lab.view.params.lights[0].position]);
      expect(
        Math.hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]),
      ).toBeGreaterThan(0.1);
      expect(after[3]).toBe(1);
      const moved = await page.evaluate(() => window.__lab.view.lightOnScreen(0));
      expect(moved.x - s.x).toBeCloseTo(80, 0);
      expect(await page.evaluate(() => window.__lab.orbit.state.yaw)).toBeCloseTo(0.6, 9);
      // The panel shows the new x.
      const shown = await page.$$eval('.lil-controller.lil-number input', (i) =>
        i.map((x) => /** @type {HTMLInputElement} */ (x).value),
      );
      expect(shown.some((v) => Math.abs(Number(v) - after[0]) < 1e-6)).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe('Gouraud against Phong, measured on the page', () => {
  it('the table has every view, the unlit floor, costs above it never negative, and errors that follow the slide', async () => {
    const { page, errors } = await openPage('page.html?p=compare&capture&level=3&lang=en');
    try {
      const out = await page.evaluate(() => window.__lab.view.measure());
      for (const mode of ['flat', 'gouraud', 'phong', 'unlit']) {
        expect(Number.isFinite(out[mode].ms) && out[mode].ms > 0).toBe(true);
        expect(out[mode].iqr).toBeGreaterThanOrEqual(0);
      }
      expect(['timer query', 'read-back']).toContain(out.method);
      // A cost is a positive time above the noise, or "below noise": never a negative number. The
      // flag is checked against the numbers it comes from (app/stats.js costAbove): the noise is
      // the larger of the paired differences' interquartile range and the clock's step (the same
      // step for every view: the timer query's 1e-3 ms, or performance.now()'s), and the cost is
      // "below noise" exactly when its median is not above that.
      const costs = ['flat', 'gouraud', 'phong'].map((mode) => ({ mode, ...out[mode].above }));
      for (const c of costs) {
        const said = JSON.stringify(c);
        expect(c.n, said).toBeGreaterThan(0);
        expect(c.q1 <= c.median && c.median <= c.q3, said).toBe(true);
        expect(c.iqr, said).toBeCloseTo(c.q3 - c.q1, 9);
        expect(c.noise, said).toBeGreaterThanOrEqual(c.iqr);
      }
      // The clock's step: where the noise is above the spread it is the step, one for all views.
      const steps = [...new Set(costs.filter((c) => c.noise > c.iqr).map((c) => c.noise))];
      expect(steps.length, JSON.stringify(costs)).toBeLessThanOrEqual(1);
      const step = steps[0] ?? 0;
      if (out.method === 'timer query') expect(step === 0 || step === 1e-3).toBe(true);
      else expect(step).toBeLessThanOrEqual(1);
      for (const c of costs) {
        const said = JSON.stringify(c);
        expect(c.noise, said).toBeCloseTo(Math.max(c.iqr, step), 12);
        expect(c.belowNoise, said).toBe(!(c.median > c.noise));
      }
      // At level 3 (coarse, curved) Gouraud loses the highlight: its error against the fine
      // Phong reference is above Phong's own, and flat shading's is above both.
      expect(out.gouraud.mean).toBeGreaterThan(out.phong.mean);
      expect(out.flat.mean).toBeGreaterThan(out.gouraud.mean);
      const rows = await page.$$eval('[data-testid=measurements] tr', (trs) =>
        trs.map((tr) => [tr.getAttribute('data-mode'), tr.children.length]),
      );
      expect(rows).toEqual([
        [null, 6],
        ['flat', 6],
        ['gouraud', 6],
        ['phong', 6],
        ['unlit', 6],
        [null, 1],
      ]);
      const above = await page.$$eval('[data-testid^=above-]', (tds) =>
        tds.map((td) => td.textContent ?? ''),
      );
      // And the table says what the numbers say, in the heading's unit (ms): the median ± half
      // the spread above the noise, else "< noise (noise)", to the clock's decimals (a number
      // kept with its sign by a no-break space).
      const digits = out.method === 'timer query' ? 3 : 2;
      expect(above.slice(0, 3)).toEqual(
        costs.map((c) =>
          c.belowNoise
            ? `<\u00a0${c.noise.toFixed(digits)} (noise)`
            : `+${c.median.toFixed(digits)}\u00a0± ${(c.iqr / 2).toFixed(digits)}`,
        ),
      );
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('after the level changes the table says it is stale, until measured again', async () => {
    const { page, errors } = await openPage('page.html?p=compare&capture&level=3&lang=en');
    try {
      await page.evaluate(() => window.__lab.view.measure());
      expect(
        await page.$eval('[data-testid=stale]', (e) => /** @type {HTMLElement} */ (e).hidden),
      ).toBe(true);
      await setControl(page, 'tessellation level', 5);
      await page.evaluate(() => window.__lab.nextFrame());
      expect(
        await page.$eval('[data-testid=stale]', (e) => /** @type {HTMLElement} */ (e).hidden),
      ).toBe(false);
      expect(await page.$eval('[data-testid=stale]', (e) => e.textContent)).toMatch(
        /measured at level 3, shininess 80; the view has changed/,
      );
      expect(
        await page.$eval('[data-testid=measurements]', (e) => e.classList.contains('stale')),
      ).toBe(true);
      const out = await page.evaluate(() => window.__lab.view.measure());
      expect(out.method).toBeTruthy();
      expect(
        await page.$eval('[data-testid=stale]', (e) => /** @type {HTMLElement} */ (e).hidden),
      ).toBe(true);
      expect(
        await page.$eval('[data-testid=measurements] tr:last-child', (e) => e.textContent),
      ).toMatch(/level 5/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
