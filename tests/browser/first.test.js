/**
 * What a lecturer meets first: the implicit-surfaces page opens on the slide's sphere with f and
 * ∇f shown and says which surfaces central differences bias; a repair's verdict does not outlive
 * the model it spoke of; a 2-D page offers no camera.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl, animationFrames } from '../support/pages.js';

const text = (/** @type {import('puppeteer-core').Page} */ p, /** @type {string} */ id) =>
  p.$eval(`[data-testid=${id}]`, (e) => e.textContent ?? '');

describe.concurrent('first pictures', () => {
  it('implicit surfaces: the sphere first, with f and ∇f; bias named where f‴ ≠ 0', async () => {
    const { page, errors } = await openPage('page.html?p=implicit&capture&scale=0.25');
    try {
      expect(await page.evaluate(() => window.__lab.view.params.surface)).toBe('sphere');
      expect(await text(page, 'formula')).toContain('∇f = (2x, 2y, 2z) = 2p');
      expect(await text(page, 'cd-verdict')).toMatch(/^No bias: f is quadratic/);
      // The row marked best is the measured minimum; on the sphere even h = 0.5 has no bias.
      const rows = await page.$$eval('[data-testid=cd-errors] tr', (trs) =>
        trs.slice(1).map((tr) => ({
          best: tr.classList.contains('best'),
          step: tr.children[0].textContent,
          mean: parseFloat(tr.children[1].textContent ?? ''),
          max: parseFloat(tr.children[2].textContent ?? ''),
        })),
      );
      const min = Math.min(...rows.map((r) => r.mean));
      expect(rows.filter((r) => r.best).map((r) => r.mean)).toEqual([min]);
      expect(rows.find((r) => r.step === '5·10⁻¹')?.max).toBeLessThan(1e-3);
      await setControl(page, 'surface', 'torus');
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await text(page, 'formula')).toContain('q = √(x² + y²)');
      expect(await text(page, 'cd-verdict')).toMatch(/^Biased: f‴ ≠ 0/);
      await page.click('[data-testid=lang]');
      expect(await text(page, 'cd-verdict')).toMatch(/^Com viés/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('orientation: the verdict of a repair goes when the model changes (in both languages)', async () => {
    const { page, errors } = await openPage('page.html?p=orientation&capture&scale=0.25');
    try {
      await setControl(page, 'repair orientation', 'click');
      expect(await text(page, 'verdict')).toMatch(/^Repaired/);
      await setControl(page, 'model', 'torus');
      expect(await text(page, 'verdict')).toBe('');
      await page.click('[data-testid=lang]');
      expect(await text(page, 'verdict')).toBe('');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('teapot: distance attenuation of the ambient term too (classic OpenGL) is a named choice that compiles ATTENUATE_AMBIENT and changes the frame', async () => {
    const { page, errors } = await openPage('page.html?p=teapot&capture&scale=0.25');
    try {
      // A point light that falls off: b = 0.5.
      await page.evaluate(() =>
        window.__lab.update((/** @type {any} */ p) => {
          p.lights[0].attenuation[1] = 0.5;
          p.surface.ambient[0] = p.surface.ambient[1] = p.surface.ambient[2] = 1;
        }),
      );
      const frame = () =>
        page.$eval('canvas', (c) => /** @type {HTMLCanvasElement} */ (c).toDataURL());
      const defines = () =>
        page.evaluate(() =>
          window.__lab
            .sceneReport()
            .programs.map((/** @type {any} */ p) => p.defines)
            .filter(Boolean),
        );
      const kept = await frame();
      expect((await defines()).some((d) => d.ATTENUATE_AMBIENT)).toBe(false);
      await setControl(page, 'distance attenuation', 'ambient too (classic OpenGL)');
      await page.evaluate(() => window.__lab.nextFrame());
      expect((await defines()).some((d) => d.ATTENUATE_AMBIENT)).toBe(true);
      expect(await frame()).not.toBe(kept);
      await setControl(page, 'distance attenuation', 'diffuse and specular only (lecture text)');
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await frame()).toBe(kept);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the 2-D playground has no "camera: reset"; the 3-D pages do', async () => {
    const names = async (/** @type {string} */ id) => {
      const { page } = await openPage(`page.html?p=${id}&capture&scale=0.25`);
      try {
        return await page.$$eval('.lil-controller .lil-name', (n) => n.map((x) => x.textContent));
      } finally {
        await page.close();
      }
    };
    expect(await names('playground')).not.toContain('camera: reset (double click)');
    expect(await names('teapot')).toContain('camera: reset (double click)');
  });
});

describe("Blinn-Phong: where the slide's values clip", () => {
  it('opens on the studio preset; "show clipped channels" stripes the saturated sphere of the slide\'s values, and only where a channel passes 1', async () => {
    /** Share of the canvas in the overlay's magenta (the stripes' bright half). */
    const magenta = async (/** @type {string} */ query) => {
      const { page, errors } = await openPage(`page.html?p=blinn-phong&capture&${query}`);
      try {
        expect(errors).toEqual([]);
        return await page.$eval('canvas', (c) => {
          const cv = /** @type {HTMLCanvasElement} */ (c);
          const copy = document.createElement('canvas');
          copy.width = cv.width;
          copy.height = cv.height;
          const g = /** @type {CanvasRenderingContext2D} */ (copy.getContext('2d'));
          g.drawImage(cv, 0, 0);
          const d = g.getImageData(0, 0, cv.width, cv.height).data;
          let n = 0;
          for (let i = 0; i < d.length; i += 4)
            if (d[i] > 200 && d[i + 1] < 40 && d[i + 2] > 200) n++;
          return n / (d.length / 4);
        });
      } finally {
        await page.close();
      }
    };
    // The slide's values: red passes 1 over the whole sphere (two spheres, about 24% of the
    // canvas; the stripes' magenta half of that).
    const lecture = await magenta('preset=lecture&clipped=1');
    expect(lecture).toBeGreaterThan(0.08);
    // Studio: only the highlights pass 1; without the overlay, no magenta at all.
    const studio = await magenta('clipped=1');
    expect(studio).toBeLessThan(lecture / 4);
    expect(await magenta('preset=lecture')).toBe(0);
  });
});

describe('a frame that throws', () => {
  it('says so in the status line, keeps the last picture, does not count as drawn, and fails a capture', async () => {
    const { page, errors } = await openPage('page.html?p=meshes&capture&scale=0.25');
    try {
      const picture = () =>
        page.$eval('canvas', (c) => /** @type {HTMLCanvasElement} */ (c).toDataURL());
      const before = await picture();
      const frames = await page.evaluate(() => window.__lab.frames);
      await page.evaluate(() => {
        window.__lab.view.draw = () => {
          throw new Error('boom');
        };
        window.__lab.nextFrame(); // asks for a frame (it never comes: not awaited)
      });
      await animationFrames(page, 10);
      expect(await page.$eval('.stage .status', (e) => e.textContent)).toMatch(
        /The frame could not be drawn: boom/,
      );
      expect(await page.evaluate(() => window.__lab.frames)).toBe(frames);
      expect(await picture()).toBe(before);
      expect(await page.evaluate(() => window.__lab.error)).toMatch(/meshes frame failed/);
      expect(errors.join('\n')).toMatch(/frame failed: Error: boom/);
    } finally {
      await page.close();
    }
  });
});

describe('the meshes page draws what it counts', () => {
  it('"large sphere: divisions" changes the sphere drawn, with the triangles the text counts', async () => {
    const { page, errors } = await openPage('page.html?p=meshes&capture&scale=0.25');
    try {
      const drawn = () =>
        page.evaluate(
          () =>
            window.__lab
              .sceneReport()
              .meshes.find((/** @type {any} */ m) => m.label === 'large sphere')?.primitives,
        );
      const counted = async () =>
        Number(
          (await page.$eval('[data-testid=bytes]', (e) => e.textContent ?? ''))
            .match(/: ([\d,]+) triangles/)?.[1]
            .replace(/,/g, ''),
        );
      expect(await drawn()).toBe(await counted());
      await setControl(page, 'large sphere: divisions', '16');
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await counted()).toBeLessThan(1000);
      expect(await drawn()).toBe(await counted());
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
