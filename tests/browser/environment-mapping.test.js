/**
 * Environment mapping: the dynamic cube map rendered with the sky alone is the static one texel
 * for texel (GL's face conventions held), for the sky and for a test cube whose faces differ from
 * their mirror images, rotations and each other (the sky does not: a face turned or flipped on
 * some of its faces would pass); it is rendered again only when the scene changes (six passes
 * each time); the eye-space version's reflection on a sphere does not change when the camera
 * orbits (it turns with the camera), the world-space one does; Schlick's worst error is reported
 * for the chosen glass. The page opens where per vertex and per fragment differ visibly (the
 * sphere at 6 divisions), and the teapot fits its view however the camera turns.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { CUBE_SIZE } from '../../src/pages/environment-mapping.js';

/**
 * Six RGBA8 faces, row 0 first: red grows with the column and green with the row (2 levels a
 * texel), blue says the face and alternates by 16 levels from texel to texel; so no face is the
 * mirror image, a rotation or a one-texel shift of itself or of another face.
 * @param {number} size
 */
function testCube(size) {
  return Array.from({ length: 6 }, (_, f) => {
    const px = new Uint8Array(size * size * 4);
    for (let j = 0; j < size; j++)
      for (let i = 0; i < size; i++) {
        const o = (j * size + i) * 4;
        px[o] = Math.round((255 * i) / (size - 1));
        px[o + 1] = Math.round((255 * j) / (size - 1));
        px[o + 2] = 20 + 40 * f + 16 * ((i + j) & 1);
        px[o + 3] = 255;
      }
    return px;
  });
}

/**
 * Face `px` seen through one of the square's eight symmetries (k: 0 is the identity, 1-3 turns,
 * 4-7 mirror images): texel (i, j) of the result. @param {Uint8Array} px @param {number} size
 * @param {number} k
 */
function symmetric(px, size, k) {
  const n = size - 1;
  const out = new Uint8Array(px.length);
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const [a, b] = [
        [i, j],
        [n - j, i],
        [n - i, n - j],
        [j, n - i],
        [n - i, j],
        [i, n - j],
        [j, i],
        [n - j, n - i],
      ][k];
      out.set(px.subarray((b * size + a) * 4, (b * size + a) * 4 + 4), (j * size + i) * 4);
    }
  return out;
}

/**
 * Face `px` shifted by (di, dj) texels (texel (i, j) of the result is (i + di, j + dj), clamped
 * at the edges). @param {Uint8Array} px @param {number} size @param {number} di @param {number} dj
 */
function shifted(px, size, di, dj) {
  const out = new Uint8Array(px.length);
  const at = (/** @type {number} */ v) => Math.max(0, Math.min(size - 1, v));
  for (let j = 0; j < size; j++)
    for (let i = 0; i < size; i++) {
      const o = (at(j + dj) * size + at(i + di)) * 4;
      out.set(px.subarray(o, o + 4), (j * size + i) * 4);
    }
  return out;
}

/** Mean |difference| over RGB, in levels. @param {Uint8Array} a @param {Uint8Array} b */
function meanDiff(a, b) {
  let sum = 0;
  for (let i = 0; i < a.length; i++) if ((i & 3) !== 3) sum += Math.abs(a[i] - b[i]);
  return sum / ((a.length / 4) * 3);
}

/** Mean |difference| between the centre of the left view now and after orbiting by `yaw`. */
const orbitChange = (
  /** @type {import('puppeteer-core').Page} */ page,
  /** @type {number} */ yaw,
) =>
  page.evaluate(async (y) => {
    const lab = window.__lab;
    const grab = () => {
      const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
      const g = document.createElement('canvas');
      g.width = c.width;
      g.height = c.height;
      const x = /** @type {CanvasRenderingContext2D} */ (g.getContext('2d'));
      x.drawImage(c, 0, 0);
      // A box well inside the sphere, at the centre of the left view.
      const s = Math.round(c.height * 0.12);
      return x.getImageData(Math.round(c.width / 4 - s / 2), Math.round(c.height / 2 - s / 2), s, s)
        .data;
    };
    await lab.nextFrame();
    const a = grab();
    const st = lab.orbit.state;
    lab.orbit.set({ yaw: st.yaw + y, pitch: st.pitch, distance: st.distance });
    await lab.nextFrame();
    const b = grab();
    let sum = 0;
    for (let i = 0; i < a.length; i += 4)
      for (let k = 0; k < 3; k++) sum += Math.abs(a[i + k] - b[i + k]);
    return sum / ((a.length / 4) * 3);
  }, yaw);

/**
 * The share of pixels where the left view (per fragment) and the right one (per vertex) differ by
 * more than 40 levels in a channel: the lesson as a person sees it.
 */
const halvesApart = (/** @type {import('puppeteer-core').Page} */ page) =>
  page.evaluate(async () => {
    await window.__lab.nextFrame();
    const c = /** @type {HTMLCanvasElement} */ (document.querySelector('canvas'));
    const g = document.createElement('canvas');
    g.width = c.width;
    g.height = c.height;
    const x = /** @type {CanvasRenderingContext2D} */ (g.getContext('2d'));
    x.drawImage(c, 0, 0);
    const w = c.width >> 1;
    const a = x.getImageData(0, 0, w, c.height).data;
    const b = x.getImageData(c.width - w, 0, w, c.height).data;
    let apart = 0;
    for (let i = 0; i < a.length; i += 4) {
      let d = 0;
      for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(a[i + k] - b[i + k]));
      if (d > 40) apart++;
    }
    return apart / (a.length / 4);
  });

describe.concurrent('environment mapping', () => {
  it('opens where per vertex and per fragment differ visibly; the teapot fits its view at any turn', async () => {
    const { page, errors } = await openPage('page.html?p=environment-mapping&capture');
    try {
      expect(await page.evaluate(() => window.__lab.view.params.object)).toBe('sphere');
      // Measured: 6.9 % of the pixels on SwiftShader at the default (the horizon and the grid
      // break at the triangles' edges on the right), 1.6 % with the teapot.
      const sphere = await halvesApart(page);
      expect(sphere).toBeGreaterThan(0.04);
      await setControl(page, 'object', 'teapot');
      const teapot = await halvesApart(page);
      expect(sphere).toBeGreaterThan(2 * teapot);
      // The teapot inside its view (normalised device coordinates within ±1, a margin kept),
      // from the default camera and turned all the way round.
      for (const yaw of [0.6, 0, 1.2, 1.8, 2.4, 3, 3.6, 4.2, 4.8, 5.4]) {
        const e = await page.evaluate(async (y) => {
          const lab = window.__lab;
          lab.orbit.set({ yaw: y, pitch: 0.35, distance: 4 });
          await lab.nextFrame();
          return lab.view.objectExtent();
        }, yaw);
        expect(Math.max(-e[0], e[1], -e[2], e[3]), `yaw ${yaw}: ${e}`).toBeLessThan(0.97);
      }
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the dynamic cube map of the sky alone is the static one; six passes only when the spheres move', async () => {
    const { page, errors } = await openPage(
      'page.html?p=environment-mapping&capture&scale=0.25&environment=dynamic',
    );
    try {
      expect(await page.evaluate(() => window.__lab.view.passes)).toBe(6);
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await page.evaluate(() => window.__lab.view.passes)).toBe(6);
      await page.evaluate(() => window.__lab.update((p) => (p.orbit = 90)));
      expect(await page.evaluate(() => window.__lab.view.passes)).toBe(12);
      const faces = await page.evaluate(() => window.__lab.view.checkFaces());
      expect(faces.length).toBe(6);
      for (const d of faces) expect(d).toBeLessThan(1);
      // The same through the asymmetric cube: any face turned, mirrored, shifted by a texel or
      // swapped with another would be off by far more than a level.
      const cube = testCube(CUBE_SIZE);
      for (let f = 0; f < 6; f++)
        for (let g = 0; g < 6; g++)
          for (let k = 0; k < 8; k++)
            if (f !== g || k !== 0) {
              const d = meanDiff(symmetric(cube[g], CUBE_SIZE, k), cube[f]);
              expect(d, `face ${f} against ${g} by symmetry ${k}`).toBeGreaterThan(10);
            }
      for (const [di, dj] of [
        [1, 0],
        [-1, 0],
        [0, 1],
        [0, -1],
      ])
        expect(meanDiff(shifted(cube[0], CUBE_SIZE, di, dj), cube[0])).toBeGreaterThan(3);
      const tested = await page.evaluate(
        (encoded) =>
          window.__lab.view.checkFaces(
            encoded.map((b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))),
          ),
        cube.map((px) => Buffer.from(px).toString('base64')),
      );
      expect(tested.length).toBe(6);
      // Measured: 0 on every face, on both renderers (each texel sampled at its centre).
      tested.forEach((d, f) => expect(d, `test cube, face ${f}`).toBeLessThan(1));
      await setControl(page, 'environment', 'static (made by code)');
      const before = await page.evaluate(() => window.__lab.view.passes);
      await page.evaluate(() => window.__lab.update((p) => (p.orbit = 200)));
      expect(await page.evaluate(() => window.__lab.view.passes)).toBe(before);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("the eye-space mistake: the sphere's reflection stays put when the camera orbits; in world space it changes", async () => {
    const { page, errors } = await openPage(
      'page.html?p=environment-mapping&capture&object=sphere&divisions=24',
    );
    try {
      const world = await orbitChange(page, 1.2);
      await setControl(page, 'R computed in', "eye space (textbook's mistake)");
      const eye = await orbitChange(page, 1.2);
      expect(world).toBeGreaterThan(10);
      expect(eye).toBeLessThan(1);
      expect(await page.$eval('[data-testid=fresnel-worst]', (e) => e.textContent)).toMatch(
        /worst error against the exact equations: 0\.03\d at 8\d/,
      );
      // The plot's legend follows the page's language.
      const legend = () =>
        page.$$eval('[data-testid=fresnel-plot] .u-legend .u-label', (ls) =>
          ls.map((l) => l.textContent),
        );
      await page.waitForFunction(() =>
        document.querySelector('[data-testid=fresnel-plot] .u-legend'),
      );
      expect(await legend()).toContain('exact');
      // A screen reader gets the chart as an image named by what it plots, in each language.
      const named = () =>
        page.$eval('[data-testid=fresnel-plot]', (b) => [
          b.getAttribute('role'),
          b.getAttribute('aria-label'),
        ]);
      expect(await named()).toEqual(['img', expect.stringMatching(/^Chart: the Fresnel/)]);
      // With the cursor off the plot the legend's values are blank, not uPlot's "--" (which
      // reads as missing data); on the plot, a value in the page's language (app/plot.js).
      const values = () =>
        page.$$eval('[data-testid=fresnel-plot] .u-legend .u-value', (vs) =>
          vs.map((v) => v.textContent),
        );
      expect(await values()).toEqual(['', '', '', '']);
      // ... and no colon after a name then (uPlot's "name:" read as a value missing).
      const colons = () =>
        page.$$eval('[data-testid=fresnel-plot] .u-legend .u-series th', (ths) =>
          ths.map((th) => getComputedStyle(th, '::after').content),
        );
      expect(await colons()).toEqual(Array(4).fill('none'));
      // The x variable's entry (no swatch) only with its value.
      const xShown = () =>
        page.$eval(
          '[data-testid=fresnel-plot] .u-legend .u-series:first-child',
          (e) => getComputedStyle(e).display !== 'none',
        );
      expect(await xShown()).toBe(false);
      const over = await page.$('[data-testid=fresnel-plot] .u-over');
      await over?.scrollIntoView();
      const box = await over?.boundingBox();
      if (!box) throw new Error('no plot area');
      await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2);
      expect(await values()).toEqual([
        expect.stringMatching(/^\d+$/),
        ...Array(3).fill(expect.stringMatching(/^0\.\d+$/)),
      ]);
      expect(await colons()).toEqual(Array(4).fill('":"'));
      expect(await xShown()).toBe(true);
      await page.mouse.move(0, 0);
      // Its axes are readable: drawn light (app/plot.js themedAxes; uPlot draws them in black by
      // default), on what is really behind the chart, the page's dark background (a light box
      // behind them once made them pale grey on pale grey).
      const axis = await page.$eval('[data-testid=fresnel-plot] .uplot canvas', (c) => {
        const g = /** @type {HTMLCanvasElement} */ (c).getContext('2d');
        const d = /** @type {CanvasRenderingContext2D} */ (g).getImageData(0, 0, 40, 200).data;
        let light = 0;
        let drawn = 0;
        for (let i = 0; i < d.length; i += 4) {
          if (d[i + 3] < 128) continue;
          drawn++;
          if (0.3 * d[i] + 0.59 * d[i + 1] + 0.11 * d[i + 2] > 100) light++;
        }
        // The first opaque background from the canvas up.
        let back = '';
        for (let e = c.parentElement; e && !back; e = e.parentElement) {
          const b = getComputedStyle(e).backgroundColor;
          if (!/rgba\(.*, 0\)$|transparent/.test(b)) back = b;
        }
        const [r, gr, bl] = (back.match(/\d+/g) ?? ['255', '255', '255']).map(Number);
        return { light, drawn, back: 0.3 * r + 0.59 * gr + 0.11 * bl };
      });
      expect(axis.drawn).toBeGreaterThan(20);
      expect(axis.light / axis.drawn).toBeGreaterThan(0.5);
      expect(axis.back).toBeLessThan(60);
      await page.click('[data-testid=lang]');
      await page.waitForFunction(() =>
        [...document.querySelectorAll('[data-testid=fresnel-plot] .u-legend .u-label')].some(
          (l) => l.textContent === 'exato',
        ),
      );
      expect(await named()).toEqual(['img', expect.stringMatching(/^Gráfico: a refletância/)]);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
