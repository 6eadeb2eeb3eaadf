/**
 * What a person sees first on four pages (issue 35): the playground's time buttons are drawn
 * icons beside words (no character a font may lack), named in both languages; the implicit
 * page's table marks its best row on screen, writes every step one way, and its verdict says
 * what the table shows; the orientation page draws the triangles' normals it is titled after;
 * the shading-process page opens where its banded view has bands inside the triangles, and its
 * view labels stay inside their views on a phone.
 */
import { describe, it, expect } from 'vitest';
import { openPage, setControl } from '../support/pages.js';
import { captureCanvas } from '../support/images.js';

describe('the playground: time buttons a browser can draw', () => {
  it('play, pause, step and restart: a drawn icon on the line of its words, which name the button in each language', async () => {
    const { page, errors } = await openPage('page.html?p=playground&lang=en&scale=0.25', {
      reducedMotion: true,
    });
    try {
      const buttons = () =>
        page.$$eval('.lil-controller.lil-function button', (bs) =>
          bs.map((b) => {
            const svg = b.querySelector('svg');
            const name = b.querySelector('.lil-name');
            const s = svg?.getBoundingClientRect();
            const n = name?.getBoundingClientRect();
            return {
              text: (b.textContent ?? '').trim(),
              hidden: svg?.getAttribute('aria-hidden') ?? null,
              path: svg?.querySelector('path')?.getAttribute('d') ?? null,
              // The icon is drawn (it has a size) and sits on its words' line.
              size: s ? Math.min(s.width, s.height) : 0,
              sameLine: !!(s && n && s.top < n.bottom && s.bottom > n.top),
            };
          }),
        );
      const en = await buttons();
      // No character from the block ⏸ ⏭ ⏮ come from (Miscellaneous Technical), nor ▶.
      for (const b of en) expect(b.text).not.toMatch(/[\u2300-\u23ff\u25b6]/);
      const time = en.filter((b) => b.path);
      expect(time.map((b) => b.text)).toEqual(['play', 'pause', 'step one frame', 'restart']);
      for (const b of time) {
        expect(b.hidden).toBe('true');
        expect(b.size).toBeGreaterThan(6);
        expect(b.sameLine, b.text).toBe(true);
      }
      // The accessible names are the words (the icon is decoration), in each language.
      for (const name of ['play', 'pause', 'step one frame', 'restart'])
        expect(await page.$(`aria/${name}[role="button"]`), name).not.toBe(null);
      await page.click('[data-testid=lang]');
      for (const name of ['tocar', 'pausar', 'avançar um quadro', 'reiniciar'])
        expect(await page.$(`aria/${name}[role="button"]`), name).not.toBe(null);
      expect((await buttons()).filter((b) => b.path).every((b) => b.sameLine)).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

/** @param {import('puppeteer-core').Page} page */
const tableRows = (page) =>
  page.$$eval('[data-testid=cd-errors] tr', (trs) =>
    trs.slice(1).map((tr) => ({
      best: tr.classList.contains('best'),
      step: tr.children[0].textContent ?? '',
      mean: parseFloat((tr.children[1].textContent ?? '').replace(',', '.')),
      meanText: tr.children[1].textContent ?? '',
      weight: Number(getComputedStyle(/** @type {Element} */ (tr.children[1])).fontWeight),
      mark: (tr.children[3]?.textContent ?? '').trim(),
    })),
  );

/** @param {import('puppeteer-core').Page} page */
const verdictOf = (page) => page.$eval('[data-testid=cd-verdict]', (e) => e.textContent ?? '');

describe('implicit surfaces: the table and the words about it', () => {
  it('the best row is bold and said; every step is written one way, in the table, the verdict and the text', async () => {
    const { page, errors } = await openPage('page.html?p=implicit&capture&lang=en&scale=0.25');
    try {
      // One way: a power with a superscript exponent (10⁻⁷, 5·10⁻¹, 2⁻⁸).
      const ONE_WAY = /^(?:\d·)?(?:10|2)⁻[⁰¹²³⁴⁵⁶⁷⁸⁹]+$/;
      for (const surface of ['sphere', 'torus']) {
        if (surface !== 'sphere') await setControl(page, 'surface', surface);
        const rows = await tableRows(page);
        const best = rows.filter((r) => r.best);
        expect(best).toHaveLength(1);
        expect(best[0].mean).toBe(Math.min(...rows.map((r) => r.mean)));
        expect(best[0].weight).toBeGreaterThanOrEqual(600);
        expect(best[0].mark).toBe('← the best');
        for (const r of rows.filter((x) => !x.best)) {
          expect(r.weight).toBeLessThan(600);
          expect(r.mark).toBe('');
        }
        for (const r of rows) expect(r.step).toMatch(ONE_WAY);
        const verdict = await verdictOf(page);
        // Every step the verdict names is written as in the table, and it names the best.
        const named = [...verdict.matchAll(/h\s=\s([^\s).,;]+)/g)].map((m) => m[1]);
        expect(named.length).toBeGreaterThan(0);
        for (const s of named) expect(rows.map((r) => r.step)).toContain(s);
        expect(named[named.length - 1]).toBe(best[0].step);
      }
      const text = await page.$eval('.text', (e) => e.textContent ?? '');
      expect(text).not.toMatch(/2\^-8|\d(?:\.\d+)?e-\d+(?!°)/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it("on a quadric the verdict's numbers are the table's: the largest error at the smallest step, and the dip at 2⁻⁸ it names", async () => {
    const { page, errors } = await openPage('page.html?p=implicit&capture&lang=en&scale=0.25');
    try {
      for (const tessellation of ['24', '4', '64']) {
        if (tessellation !== '24') await setControl(page, 'tessellation', tessellation);
        const rows = await tableRows(page);
        const verdict = await verdictOf(page);
        const largest = rows.reduce((a, r) => (r.mean > a.mean ? r : a));
        expect(largest).toBe(rows[0]);
        expect(verdict).toContain(`(${rows[0].meanText} at h\u00a0=\u00a0${rows[0].step})`);
        const i = rows.findIndex((r) => r.step === '2⁻⁸');
        const dip = rows[i].mean < Math.min(rows[i - 1].mean, rows[i + 1].mean);
        expect(verdict.includes('It does not fall evenly'), verdict).toBe(dip);
        expect(verdict).not.toMatch(/falls as h grows/);
      }
      await page.click('[data-testid=lang]');
      expect(await verdictOf(page)).toMatch(/^Sem viés.*maior no menor passo \(\d,\d\de[+-]\d+°/);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

/**
 * Share of the canvas in the face normals' cyan (NORMAL_COLOURS.face, [0.3, 0.85, 1]).
 * @param {import('pngjs').PNG} png
 */
function cyanShare(png) {
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    const [r, g, b] = [png.data[i], png.data[i + 1], png.data[i + 2]];
    if (r < 130 && g > 170 && b > 210 && b - r > 110) n++;
  }
  return n / (png.width * png.height);
}

describe('orientation: the triangle normal of the title', () => {
  it('draws one normal a triangle from its centroid, seen in the default view, and none when unticked', async () => {
    const { page, errors } = await openPage('page.html?p=orientation&capture&lang=en');
    try {
      const report = await page.evaluate(() => window.__lab.sceneReport());
      const mesh = report.meshes.find((/** @type {any} */ m) => m.label === 'mesh');
      const lines = report.meshes.find((/** @type {any} */ m) => m.label === 'lines');
      expect(lines?.primitives).toBe(mesh?.primitives);
      const shown = cyanShare(await captureCanvas(page));
      expect(shown).toBeGreaterThan(0.01);
      await setControl(page, 'triangle normals', 'click');
      await page.evaluate(() => window.__lab.nextFrame());
      expect(cyanShare(await captureCanvas(page))).toBeLessThan(shown / 20);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

/**
 * How many colours one view of a 3 × 1 canvas holds, and the share of its pixels that differ
 * from their right neighbour by 1 to 3 levels (a gradient inside triangles; flat triangles have
 * none).
 * @param {import('pngjs').PNG} png @param {number} view
 */
function gradientShare(png, view) {
  const w = Math.floor(png.width / 3);
  let soft = 0;
  let n = 0;
  for (let y = 0; y < png.height; y++)
    for (let x = view * w; x < (view + 1) * w - 1; x++) {
      const i = (y * png.width + x) * 4;
      let d = 0;
      for (let k = 0; k < 3; k++) d = Math.max(d, Math.abs(png.data[i + k] - png.data[i + 4 + k]));
      if (d >= 1 && d <= 3) soft++;
      n++;
    }
  return soft / n;
}

describe('shading-process: the first picture shows the text', () => {
  it('opens with one normal per vertex, so the colour changes inside each triangle (the bands have something to show)', async () => {
    const { page, errors } = await openPage(
      'page.html?p=shading-process&capture&lang=en&scale=0.75',
    );
    try {
      expect(await page.evaluate(() => window.__lab.view.params.normals)).toBe('vertex');
      const smooth = gradientShare(await captureCanvas(page), 1);
      await setControl(page, 'normals', 'per triangle');
      await page.evaluate(() => window.__lab.nextFrame());
      const flat = gradientShare(await captureCanvas(page), 1);
      // Measured on SwiftShader: 0.24 against 0.0004.
      expect(smooth).toBeGreaterThan(0.03);
      expect(flat).toBeLessThan(smooth / 10);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  for (const lang of ['pt', 'en'])
    it(`on a phone (${lang}): the three view labels stay inside their views, and the normals list shows each choice whole`, async () => {
      const { page, errors } = await openPage(`page.html?p=shading-process&lang=${lang}`, {
        width: 390,
        height: 844,
      });
      try {
        const layout = await page.evaluate(() => {
          const c = /** @type {HTMLElement} */ (document.querySelector('canvas'));
          const cr = c.getBoundingClientRect();
          const labels = [...document.querySelectorAll('.stage .vlabel')].map((e) => {
            const r = e.getBoundingClientRect();
            return { left: r.left, right: r.right, top: r.top, bottom: r.bottom };
          });
          const select = /** @type {HTMLSelectElement} */ (
            [...document.querySelectorAll('.lil-controller select')][0]
          );
          const g = /** @type {CanvasRenderingContext2D} */ (
            document.createElement('canvas').getContext('2d')
          );
          const cs = getComputedStyle(select);
          g.font = `${cs.fontSize} ${cs.fontFamily}`;
          const box = select.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
          return {
            canvas: { left: cr.left, right: cr.right, width: cr.width },
            labels,
            // Each choice's text against the box, less its padding and the list's arrow: 32 px,
            // as measured on the cut "uma por triângul" this test was written against.
            room: [...select.options].map((o) => ({
              option: o.text,
              room: box - 32 - g.measureText(o.text).width,
            })),
          };
        });
        expect(layout.labels).toHaveLength(3);
        const third = layout.canvas.width / 3;
        layout.labels.forEach((l, i) => {
          expect(l.left, JSON.stringify(layout)).toBeGreaterThanOrEqual(
            layout.canvas.left + i * third,
          );
          expect(l.right, JSON.stringify(layout)).toBeLessThanOrEqual(
            layout.canvas.left + (i + 1) * third,
          );
        });
        for (const r of layout.room) expect(r.room, JSON.stringify(r)).toBeGreaterThanOrEqual(0);
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
});
