/**
 * Tab through a page as a keyboard user does and say what it misses: every visible, enabled
 * control in the Tab order (links, buttons, inputs, lists, text areas, tabindex 0, lil-gui's
 * folder titles; not inside a closed <details>, whose content Tab skips until it opens) must be
 * reached by Tab alone, with a visible focus (an outline of 2 px or more;
 * lil-gui's transparent inputs show it on the display beside them). tabindex -1 is out of the
 * order on purpose (lil-gui's colour swatch: its hex field is the keyboard's way to that colour).
 *
 * Focus is recorded in the page as it moves (listeners), so a walk is one key press a control
 * and two evaluations, not an evaluation a press; the presses go in one burst (their order kept),
 * not a round trip each. A control's ring is judged while it has the
 * focus: at the next Tab press (the last one at the end of the walk), on the element that then
 * has the focus. Judging at its focusin was seen to miss the ring twice in the suite on a busy
 * machine (the first control the walk reached, each time), and once more judged at the next Tab
 * but through the focusin path. The page counts as focused for the whole walk
 * (`emulateFocusedPage`): :focus-visible needs a focused page, and a headless window is not
 * always one while other windows come and go. A control that loses the focus without a Tab
 * (taken by a script) is reported as such, not as a missing ring.
 * @param {import('puppeteer-core').Page} page
 * @returns {Promise<{ total: number, missing: string[], invisible: string[] }>}
 */
export async function tabWalk(page) {
  await page.emulateFocusedPage(true);
  try {
    return await walk(page);
  } finally {
    if (!page.isClosed()) await page.emulateFocusedPage(false);
  }
}

/** @param {import('puppeteer-core').Page} page */
async function walk(page) {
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
    /** @type {Map<string, string>} data-kb -> '' (ring seen) or what was wrong */
    const seen = new Map();
    /** @type {any} */ (window).__tabSeen = seen;
    const name = (/** @type {HTMLElement} */ e) =>
      `${e.tagName} ${(e.textContent ?? '').trim().slice(0, 30)}`;
    /** The control that has the focus now: its ring, read while it has it. */
    const judge = () => {
      const e = /** @type {HTMLElement|null} */ (document.activeElement);
      if (!e?.dataset?.kb) return;
      const shown =
        getComputedStyle(e).opacity === '0'
          ? (e.parentElement?.querySelector('.lil-display') ?? e)
          : e;
      const cs = getComputedStyle(shown);
      const visible = cs.outlineStyle !== 'none' && parseFloat(cs.outlineWidth) >= 2;
      seen.set(
        e.dataset.kb,
        visible
          ? ''
          : `${name(e)} (outline ${cs.outlineStyle} ${cs.outlineWidth}, :focus-visible ${e.matches(':focus-visible')}, page focused ${document.hasFocus()})`,
      );
    };
    /** @type {any} */ (window).__tabJudge = judge;
    /** @type {any} */ (window).__tabName = name;
    document.addEventListener(
      'focusin',
      (ev) => {
        const e = /** @type {HTMLElement} */ (ev.target);
        // Reached; judged at the next Tab unless something else takes the focus first.
        if (e?.dataset?.kb && !seen.has(e.dataset.kb)) seen.set(e.dataset.kb, 'pending');
      },
      true,
    );
    document.addEventListener(
      'focusout',
      (ev) => {
        const e = /** @type {HTMLElement} */ (ev.target);
        const to = /** @type {HTMLElement|null} */ (ev.relatedTarget);
        // Focus moved to another control of the page with no Tab: a script took it.
        if (e?.dataset?.kb && seen.get(e.dataset.kb) === 'pending' && to?.dataset?.kb) {
          seen.set(e.dataset.kb, `${name(e)} lost the focus to ${name(to)} without a Tab`);
        }
      },
      true,
    );
    document.addEventListener('keydown', (ev) => ev.key === 'Tab' && judge(), true);
    /** @type {HTMLElement|null} */ (document.activeElement)?.blur();
    return all.length;
  });
  // One full round of the Tab order and a few more (the browser's own stops at the ends).
  // The presses are sent at once, in order (the DevTools connection keeps it), without waiting
  // for each answer; the page takes its input events in that order, each handled before the next.
  const cdp = await page.createCDPSession();
  try {
    const tab = { key: 'Tab', code: 'Tab', windowsVirtualKeyCode: 9, nativeVirtualKeyCode: 9 };
    /** @type {Promise<unknown>[]} */
    const sent = [];
    for (let i = 0; i < total + 5; i++)
      for (const type of /** @type {const} */ (['rawKeyDown', 'keyUp']))
        sent.push(cdp.send('Input.dispatchKeyEvent', { type, ...tab }));
    await Promise.all(sent);
  } finally {
    await cdp.detach();
  }
  const r = await page.evaluate(() => {
    /** @type {Map<string, string>} */
    const seen = /** @type {any} */ (window).__tabSeen;
    /** @type {any} */ (window).__tabJudge();
    return {
      missing: [...document.querySelectorAll('[data-kb]')]
        .filter((e) => !seen.has(/** @type {HTMLElement} */ (e).dataset.kb ?? ''))
        .map((e) => `${e.tagName} ${e.className} ${(e.textContent ?? '').trim().slice(0, 30)}`),
      invisible: [...seen.entries()]
        .filter(([, v]) => v !== '')
        .map(([k, v]) => {
          if (v !== 'pending') return v;
          const e = document.querySelector(`[data-kb="${k}"]`);
          return `${/** @type {any} */ (window).__tabName(e)} (reached, never judged: it lost the focus before the next Tab)`;
        }),
    };
  });
  return { total, ...r };
}
