/**
 * A measurement's table, marked once the settings it was measured at have changed: dimmed
 * (style.css's table.stale) with a line under it that names the settings it is for and how to
 * measure again. A table is never shown as if it were the current settings'. The check runs from
 * the page's draw (the settings change through the panel, a view link, a preset or a test's
 * update alike) and allocates nothing.
 */
import { el } from '../ui/dom.js';

/**
 * @param {import('../host/page.js').PageContext} ctx
 * @param {HTMLElement} table  the measurement's table (the note goes after it)
 * @param {Record<string, any>} params  the page's values
 * @param {readonly string[]} keys  the values a measurement depends on
 * @param {(measured: readonly any[]) => import('../ui/i18n.js').Msg} say  the note, given the values
 *   measured at (in the order of `keys`)
 */
export function staleMark(ctx, table, params, keys, say) {
  /** The values measured at, or none yet. @type {any[]|null} */
  let measured = null;
  const note = el('p', { class: 'stale-note', 'data-testid': 'stale', hidden: '' });
  table.after(note);
  const check = () => {
    let isStale = false;
    if (measured) for (let i = 0; i < keys.length; i++) isStale ||= params[keys[i]] !== measured[i];
    if (isStale === !note.hidden) return;
    table.classList.toggle('stale', isStale);
    note.hidden = !isStale;
    if (isStale && measured) ctx.bindText(note, say(measured));
  };
  return {
    /** The values now, to give `measured` when a measurement that started now ends. */
    snapshot: () => keys.map((k) => params[k]),
    /**
     * A measurement was made, at `at` (the values when it started; by default the current).
     * @param {any[]} [at]
     */
    measured(at = keys.map((k) => params[k])) {
      measured = at;
      check();
    },
    /** From the page's draw. */
    check,
  };
}
