/**
 * What a person sees on the first screen (issue 35), on a 390 × 844 phone and at 1280 × 800: the
 * views' labels stay apart and inside their views; a panel's dropdown shows its whole value (at
 * 1280 × 800 every option on one line); the generic Light and Material folders are folded, so
 * the page's own text starts on the first screen; a phone's number boxes write the decimal
 * separator of the page's language; the lab's plot comes into the first screen.
 */
import { describe, it, expect } from 'vitest';
import { openPage } from '../support/pages.js';

const PHONE = { width: 390, height: 844 };
const PROJECTOR = { width: 1280, height: 800 };

/**
 * The page again on a phone: mobile and touch (lil-gui builds its boxes for a coarse pointer,
 * and the browser sizes text as a phone's does). The tab's next page sets its own viewport.
 * @param {import('puppeteer-core').Page} page
 */
async function asPhone(page) {
  await page.setViewport({ ...PHONE, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
  await page.reload({ waitUntil: 'load' });
  await page.waitForFunction('window.__lab && window.__lab.ready');
}

/** Each shown label over the canvas: its box, its view's column and its font size. */
const LABELS = () => {
  const c = /** @type {HTMLElement} */ (document.querySelector('canvas[data-testid="canvas"]'));
  const cr = c.getBoundingClientRect();
  return {
    canvas: { left: cr.left, right: cr.right, top: cr.top, bottom: cr.bottom },
    labels: [...document.querySelectorAll('.stage .vlabel')]
      .filter((e) => /** @type {HTMLElement} */ (e).offsetParent && e.textContent)
      .map((e) => {
        const r = e.getBoundingClientRect();
        return {
          text: e.textContent,
          left: r.left,
          right: r.right,
          top: r.top,
          bottom: r.bottom,
          font: parseFloat(getComputedStyle(e).fontSize),
        };
      }),
  };
};

/** @typedef {{ left: number, right: number, top: number, bottom: number }} Box */
/** @param {Box} a @param {Box} b */
const intersect = (a, b) =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

describe("the views' labels on a phone", () => {
  // The pages whose labels ran into each other at 390 px (float-buffers' "RGBA8: média de N"
  // under "RGBA16F: média de N", render-to-texture's "cena, desenhada numa textura" into "a
  // textura processada", ...).
  for (const id of [
    'float-buffers',
    'render-to-texture',
    'bump-mapping',
    'lecture-shaders',
    'shading-process',
  ])
    it(`${id}: in both languages no two labels meet and none leaves the canvas; readable`, async () => {
      const { page, errors } = await openPage(`page.html?p=${id}&lang=pt&scale=0.25`, PHONE);
      try {
        for (const lang of ['pt', 'en']) {
          if (lang === 'en') {
            await page.click('[data-testid=lang]');
            await page.evaluate(() => window.__lab.nextFrame());
          }
          const { canvas, labels } = await page.evaluate(LABELS);
          expect(labels.length, lang).toBeGreaterThanOrEqual(3);
          for (const l of labels) {
            const said = `${lang} "${l.text}": ${JSON.stringify(l)} in ${JSON.stringify(canvas)}`;
            expect(l.left, said).toBeGreaterThanOrEqual(canvas.left);
            expect(l.right, said).toBeLessThanOrEqual(canvas.right + 0.5);
            expect(l.font, said).toBeGreaterThanOrEqual(11);
          }
          for (let i = 0; i < labels.length; i++)
            for (let j = i + 1; j < labels.length; j++)
              expect(
                intersect(labels[i], labels[j]),
                `${lang}: "${labels[i].text}" meets "${labels[j].text}": ${JSON.stringify([labels[i], labels[j]])}`,
              ).toBe(false);
        }
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
});

/**
 * Every shown dropdown of the panel: its value's box (clipped or not), and for each option the
 * room left on one line of its widget (the widget less the box's padding less the text's width).
 */
const DROPDOWNS = () => {
  const g = /** @type {CanvasRenderingContext2D} */ (
    document.createElement('canvas').getContext('2d')
  );
  return [...document.querySelectorAll('.lil-controller.lil-option')]
    .filter((row) => /** @type {HTMLElement} */ (row).offsetParent)
    .map((row) => {
      const display = /** @type {HTMLElement} */ (row.querySelector('.lil-display'));
      const widget = /** @type {HTMLElement} */ (row.querySelector('.lil-widget'));
      const select = /** @type {HTMLSelectElement} */ (row.querySelector('select'));
      const cs = getComputedStyle(display);
      g.font = `${cs.fontSize} ${cs.fontFamily}`;
      const box = widget.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
      return {
        name: row.querySelector('.lil-name')?.textContent,
        shown: display.textContent,
        cut:
          display.scrollWidth > display.clientWidth || display.scrollHeight > display.clientHeight,
        room: [...select.options].map((o) => ({
          option: o.text,
          room: Math.floor(box - g.measureText(o.text).width),
        })),
      };
    });
};

describe("the panel's dropdowns show their whole value", () => {
  // teapot's "Phong (per fragment)" and "patch (dP/du × dP/dv)" were cut at 1280 × 800, and
  // render-to-texture's "desfoque gaussiano" on a phone.
  for (const id of ['teapot', 'render-to-texture'])
    for (const lang of ['pt', 'en'])
      it(`${id} (${lang}): at 1280 × 800 every option fits on one line; on a phone the value is not cut`, async () => {
        const { page, errors } = await openPage(
          `page.html?p=${id}&lang=${lang}&scale=0.25`,
          PROJECTOR,
        );
        try {
          const wide = await page.evaluate(DROPDOWNS);
          expect(wide.length).toBeGreaterThanOrEqual(2);
          for (const d of wide) {
            expect(d.cut, JSON.stringify(d)).toBe(false);
            for (const r of d.room)
              expect(r.room, `${d.name}: ${r.option}`).toBeGreaterThanOrEqual(0);
          }
          // A phone as look-pages.mjs shows one (mobile, touch: the browser's text sizes too),
          // where render-to-texture's "desfoque gaussiano" was cut.
          await asPhone(page);
          for (const d of await page.evaluate(DROPDOWNS))
            expect(d.cut, `on a phone: ${JSON.stringify(d)}`).toBe(false);
          expect(errors).toEqual([]);
        } finally {
          await page.close();
        }
      });
});

describe('the page before the generic folders', () => {
  for (const id of ['blinn-phong', 'lecture-shaders', 'shading-process', 'teapot'])
    it(`${id}: the Light and Material folders are folded, the page's text starts on the first screen at 1280 × 800, and a click opens a folder`, async () => {
      const { page, errors } = await openPage(`page.html?p=${id}&lang=pt&scale=0.25`, PROJECTOR);
      try {
        const seen = await page.evaluate(() => {
          const folders = [...document.querySelectorAll('.lil-gui .lil-gui')].map((f) => ({
            title: f.querySelector(':scope > .lil-title')?.textContent ?? '',
            closed: f.classList.contains('lil-closed'),
          }));
          const first = /** @type {HTMLElement} */ (
            document.querySelector('.side .text')?.firstElementChild
          );
          return { folders, textTop: first.getBoundingClientRect().top, screen: innerHeight };
        });
        const generic = seen.folders.filter((f) => /^(Luz|Material)/.test(f.title));
        expect(generic.length, JSON.stringify(seen)).toBeGreaterThanOrEqual(2);
        for (const f of generic) expect(f.closed, f.title).toBe(true);
        // The text's first lines on the first screen (not just its top pixel).
        expect(seen.textTop, JSON.stringify(seen)).toBeLessThan(seen.screen - 100);
        // Opened as a person opens it: a click on its title shows its controls.
        const title = await page.evaluateHandle(
          () =>
            /** @type {HTMLElement} */ (
              [...document.querySelectorAll('.lil-gui .lil-gui > .lil-title')].find((t) =>
                /^Luz/.test(t.textContent ?? ''),
              )
            ),
        );
        await /** @type {import('puppeteer-core').ElementHandle<HTMLElement>} */ (title).click();
        await page.waitForFunction(() =>
          [...document.querySelectorAll('.lil-controller .lil-name')].some(
            (n) => n.textContent === 'x' && /** @type {HTMLElement} */ (n).offsetParent,
          ),
        );
        expect(errors).toEqual([]);
      } finally {
        await page.close();
      }
    });
});

describe("a phone's number boxes in the page's language", () => {
  it('on a Portuguese phone a box shows 0,02 (as the desktop does), takes a typed comma, and shows 0.05 in English', async () => {
    const { page, errors } = await openPage('page.html?p=bump-mapping&lang=pt&scale=0.25', PHONE);
    try {
      // A touch screen (lil-gui makes its number boxes for a coarse pointer when it builds them).
      await asPhone(page);
      expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
      const box = /** @type {import('puppeteer-core').ElementHandle<HTMLInputElement>} */ (
        await page.evaluateHandle(
          () =>
            [...document.querySelectorAll('.lil-controller.lil-number')]
              .find((c) => c.querySelector('.lil-name')?.textContent === 'altura')
              ?.querySelector('input') ?? null,
        )
      );
      const seen = () =>
        box.evaluate((b) => ({ value: b.value, type: b.type, inputMode: b.inputMode }));
      expect(await seen()).toEqual({ value: '0,02', type: 'text', inputMode: 'decimal' });
      await box.tap();
      await box.evaluate((b) => b.select());
      await page.keyboard.type('0,05');
      await box.evaluate((b) => b.blur());
      expect((await seen()).value).toBe('0,05');
      expect(await page.evaluate(() => window.__lab.view.params.amplitude)).toBe(0.05);
      await page.click('[data-testid=lang]');
      expect((await seen()).value).toBe('0.05');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});

describe("the lab's plot", () => {
  it('comes into the first screen at 1280 × 800, under the panel; the Portuguese text says supertoróide, as the slide does', async () => {
    const { page, errors } = await openPage('page.html?p=lab&lang=pt', PROJECTOR);
    try {
      // While it measures, its room says so, in the page's language.
      const waiting = await page.evaluate(() => {
        const box = document.querySelector('.lab-plot');
        return box && !box.querySelector('canvas')
          ? getComputedStyle(box, '::before').content
          : 'drawn already';
      });
      expect(waiting).toMatch(/Medindo|drawn already/);
      await page.waitForFunction(() => document.querySelector('.side .plots canvas'), {
        timeout: 180_000,
      });
      const seen = await page.evaluate(() => {
        const r = document.querySelector('.side .plots canvas')?.getBoundingClientRect();
        // Portuguese words outside the code (a test's name is quoted as it is written).
        const words = [];
        const walk = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
        for (let n = walk.nextNode(); n; n = walk.nextNode())
          if (!n.parentElement?.closest('code')) words.push(n.textContent ?? '');
        const text = words.join(' ');
        return {
          plot: r && { top: r.top, bottom: r.bottom },
          screen: innerHeight,
          english: /supertoroid(?!e)/i.test(text),
          portuguese: /supertoróide/.test(text),
        };
      });
      expect(seen.plot, JSON.stringify(seen)).toBeTruthy();
      expect(seen.plot?.top, JSON.stringify(seen)).toBeGreaterThanOrEqual(0);
      expect(seen.plot?.bottom, JSON.stringify(seen)).toBeLessThanOrEqual(seen.screen);
      expect(seen.english).toBe(false);
      expect(seen.portuguese).toBe(true);
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });
});
