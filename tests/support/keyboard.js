/**
 * Tab through a page as a keyboard user does and say what it misses: every visible, enabled
 * control in the Tab order (links, buttons, inputs, lists, text areas, tabindex 0, lil-gui's
 * folder titles; not inside a closed <details>, whose content Tab skips until it opens) must be
 * reached by Tab alone, with a visible focus (an outline of 2 px or more;
 * lil-gui's transparent inputs show it on the display beside them). tabindex -1 is out of the
 * order on purpose (lil-gui's colour swatch: its hex field is the keyboard's way to that colour).
 *
 * Focus is recorded in the page as it moves (a focusin listener), so a walk is one key press a
 * control and two evaluations, not an evaluation a press.
 * @param {import('puppeteer-core').Page} page
 * @returns {Promise<{ total: number, missing: string[], invisible: string[] }>}
 */
export async function tabWalk(page) {
  const total = await page.evaluate(() => {
    const all = [
      ...document.querySelectorAll(
        'a[href], button, input, select, textarea, [tabindex="0"], .lil-title',
      ),
    ].filter((e) => {
      const h = /** @type {HTMLElement} */ (e);
      return (
        h.tabIndex >= 0 &&
        !h.closest('[hidden]') &&
        // Not inside a closed <details> (its content is skipped until it opens) or hidden.
        h.checkVisibility({ visibilityProperty: true }) &&
        h.getClientRects().length > 0 &&
        !h.matches(':disabled')
      );
    });
    all.forEach((e, i) => e.setAttribute('data-kb', String(i)));
    /** @type {Map<string, string>} */
    const seen = new Map();
    /** @type {any} */ (window).__tabSeen = seen;
    // A control's ring is judged while it has the focus, when the next Tab is pressed (and the
    // last one at the end), not at its focusin: the control Tab reaches as it comes back into the
    // page from the browser's side was once judged without its ring at that instant (the home
    // link, in the suite on a busy machine), though it shows one.
    /** @type {HTMLElement|null} */
    let current = null;
    const judge = () => {
      const e = current;
      current = null;
      if (!e?.dataset.kb) return;
      const shown =
        getComputedStyle(e).opacity === '0'
          ? (e.parentElement?.querySelector('.lil-display') ?? e)
          : e;
      const cs = getComputedStyle(shown);
      const visible = cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 2;
      seen.set(
        e.dataset.kb,
        visible ? '' : `${e.tagName} ${(e.textContent ?? '').trim().slice(0, 30)}`,
      );
    };
    /** @type {any} */ (window).__tabJudge = judge;
    document.addEventListener(
      'focusin',
      (ev) => {
        judge();
        const e = /** @type {HTMLElement} */ (ev.target);
        if (e?.dataset?.kb) current = e;
      },
      true,
    );
    document.addEventListener('keydown', (ev) => ev.key === 'Tab' && judge(), true);
    /** @type {HTMLElement|null} */ (document.activeElement)?.blur();
    return all.length;
  });
  // One full round of the Tab order and a few more (the browser's own stops at the ends).
  for (let i = 0; i < total + 5; i++) await page.keyboard.press('Tab');
  const r = await page.evaluate(() => {
    /** @type {Map<string, string>} */
    const seen = /** @type {any} */ (window).__tabSeen;
    /** @type {any} */ (window).__tabJudge();
    return {
      missing: [...document.querySelectorAll('[data-kb]')]
        .filter((e) => !seen.has(/** @type {HTMLElement} */ (e).dataset.kb ?? ''))
        .map((e) => `${e.tagName} ${e.className} ${(e.textContent ?? '').trim().slice(0, 30)}`),
      invisible: [...seen.values()].filter((v) => v !== ''),
    };
  });
  return { total, ...r };
}
