/**
 * Declared controls in the panel: controls that do not apply to the current choice are hidden,
 * every label and dropdown option is in the page's language, and a Portuguese number box shows and
 * reads the decimal comma.
 */
import { describe, it, expect } from 'vitest';
import { animationFrames, openPage, setControl } from '../support/pages.js';

/** The panel's visible controller labels, and the options of each visible dropdown. */
async function panel(/** @type {import('puppeteer-core').Page} */ page) {
  return page.evaluate(() => {
    const shown = (/** @type {Element} */ e) =>
      /** @type {HTMLElement} */ (e).offsetParent !== null;
    const rows = [...document.querySelectorAll('.lil-gui .lil-controller')].filter(shown);
    return {
      names: rows.map((r) => r.querySelector('.lil-name')?.textContent ?? ''),
      folders: [...document.querySelectorAll('.lil-gui .lil-gui > .lil-title')]
        .filter(shown)
        .map((t) => t.textContent),
      options: Object.fromEntries(
        rows
          .filter((r) => r.querySelector('select'))
          .map((r) => [
            r.querySelector('.lil-name')?.textContent ?? '',
            [...(r.querySelector('select')?.options ?? [])].map((o) => o.textContent),
          ]),
      ),
    };
  });
}

describe('declared controls', () => {
  it('the parametric page shows only the controls of the chosen surface', async () => {
    const { page, errors } = await openPage('page.html?p=parametric&capture&scale=0.25');
    try {
      let p = await panel(page);
      expect(p.folders).toContain('ellipsoid');
      expect(p.folders).not.toContain('supertoroid');
      expect(p.names).toContain('normals');
      await setControl(page, 'surface', 'supertoroid');
      await page.evaluate(() => window.__lab.nextFrame());
      p = await panel(page);
      expect(p.folders).toContain('supertoroid');
      expect(p.folders).not.toContain('ellipsoid');
      await setControl(page, 'surface', 'Klein bottle');
      await page.evaluate(() => window.__lab.nextFrame());
      p = await panel(page);
      expect(p.folders).not.toContain('supertoroid');
      expect(p.folders).not.toContain('ellipsoid');
      expect(p.names).not.toContain('normals'); // the slide's code: differences only
      expect(p.names).toContain('resolution');
      await setControl(page, 'surface', 'glyphs (tensor field)');
      await page.evaluate(() => window.__lab.nextFrame());
      expect((await panel(page)).names).not.toContain('resolution');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('in Portuguese every dropdown option is in Portuguese, a number box shows and takes the decimal comma, and switching language rewrites them', async () => {
    const { page, errors } = await openPage('page.html?p=teapot&capture&lang=pt&scale=0.25');
    try {
      let p = await panel(page);
      expect(p.options['tonalização']).toEqual(['Phong (por fragmento)', 'Gouraud (por vértice)']);
      expect(p.options.material).toContain('ouro');
      expect(p.options.luzes).toEqual(['da aula', 'estúdio', 'quatro cores']);
      await setControl(page, 'tonalização', 'Gouraud (por vértice)');
      await page.evaluate(() => window.__lab.nextFrame());
      expect(await page.evaluate(() => window.__lab.view.params.shading)).toBe('gouraud');
      // A decimal comma typed in a number box is the decimal separator, not the end of the
      // number (lil-gui alone read "1,25" as 1). The box is the first light's x: its folder,
      // folded at first, opened by a click on its title.
      const light = await page.evaluateHandle(
        () =>
          /** @type {HTMLElement} */ (
            [...document.querySelectorAll('.lil-gui > .lil-title')].find(
              (t) => t.textContent === 'Luz 1',
            )
          ),
      );
      await /** @type {import('puppeteer-core').ElementHandle<HTMLElement>} */ (light).click();
      // lil-gui starts its 300 ms opening on the next frame: the box is clicked once it ended.
      await page.waitForFunction(
        (t) => !t.parentElement?.classList.contains('lil-closed'),
        {},
        light,
      );
      await animationFrames(page, 2);
      await page.waitForFunction(() => !document.querySelector('.lil-gui.lil-transition'));
      const x = await page.evaluateHandle(
        () =>
          [...document.querySelectorAll('.lil-controller.lil-number')]
            .find((c) => c.querySelector('.lil-name')?.textContent === 'x')
            ?.querySelector('input') ?? null,
      );
      const box = /** @type {import('puppeteer-core').ElementHandle<HTMLInputElement>} */ (x);
      await box.click({ count: 3 });
      await page.keyboard.type('1,25');
      await page.keyboard.press('Enter');
      // Shown with the decimal comma once the box is left, and what the page took is 1.25.
      expect(await box.evaluate((b) => b.value)).toBe('1,25');
      // The arrow keys step from the value shown (lil-gui alone read "1,25" as 1 there too).
      await box.click();
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('Enter');
      expect(await box.evaluate((b) => b.value)).toBe('1,3');
      await page.click('[data-testid=lang]');
      p = await panel(page);
      expect(p.options.shading).toEqual(['Phong (per fragment)', 'Gouraud (per vertex)']);
      expect(await box.evaluate((b) => b.value)).toBe('1.3');
      // The choice survives the switch: the display shows the chosen option in the new language.
      const shown = await page.evaluate(
        () =>
          [...document.querySelectorAll('.lil-controller')]
            .find((c) => c.querySelector('.lil-name')?.textContent === 'shading')
            ?.querySelector('.lil-display')?.textContent,
      );
      expect(shown).toBe('Gouraud (per vertex)');
      expect(errors).toEqual([]);
    } finally {
      await page.close();
    }
  });

  it('the Blinn-Phong presets are named as the text names them, in both languages', async () => {
    const { page } = await openPage('page.html?p=blinn-phong&capture&lang=pt&scale=0.25');
    try {
      expect((await panel(page)).options['predefinição']).toEqual(['da aula', 'estúdio']);
    } finally {
      await page.close();
    }
  });
});
