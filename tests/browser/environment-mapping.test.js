/**
 * Environment mapping: the dynamic cube map rendered with the sky alone is the static one texel
 * for texel (GL's face conventions held); it is rendered again only when the scene changes (six
 * passes each time); the eye-space version's reflection on a sphere does not change when the
 * camera orbits (it turns with the camera), the world-space one does; Schlick's worst error is
 * reported for the chosen glass.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';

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

describe.concurrent('environment mapping', () => {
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
      const over = await page.$('[data-testid=fresnel-plot] .u-over');
      await over?.scrollIntoView();
      const box = await over?.boundingBox();
      if (!box) throw new Error('no plot area');
      await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2);
      expect(await values()).toEqual([
        expect.stringMatching(/^\d+$/),
        ...Array(3).fill(expect.stringMatching(/^0\.\d+$/)),
      ]);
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
