/** Small DOM helpers. Text goes in through textContent; nothing the user typed becomes HTML. */
import { numbers } from './i18n.js';

/** @param {string} tag @param {Record<string, string>} [attrs] @param {HTMLElement} [parent] */
export function el(tag, attrs = {}, parent) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

/**
 * Empty a table and give it a header row, each heading in the page's language. The table's
 * number cells (numberCell) follow the language too, by one subscription for the table.
 * @param {{ bindText: (e: HTMLElement, m: import('./i18n.js').Msg) => void,
 *   onLang: (fn: (l: import('./i18n.js').Lang) => void) => unknown }} ctx
 * @param {HTMLElement} table @param {import('./i18n.js').Msg[]} headings
 */
export function tableHead(ctx, table, headings) {
  table.replaceChildren();
  // A wide table scrolls inside the text column (style.css): reachable by keyboard too.
  table.tabIndex = 0;
  const head = el('tr', {}, table);
  for (const h of headings) ctx.bindText(el('th', {}, head), h);
  if (!localized.has(table)) {
    localized.add(table);
    ctx.onLang((l) => {
      for (const td of table.querySelectorAll('[data-en]'))
        td.textContent = numbers(/** @type {string} */ (td.getAttribute('data-en')))[l];
    });
  }
  return head;
}
/** Tables whose number cells follow the language. @type {WeakSet<HTMLElement>} */
const localized = new WeakSet();

/**
 * A table cell holding numbers, written in the English form ("1,234.5 ms"), shown in the page's
 * language (i18n.numbers: Portuguese takes the decimal comma). The row's table was headed by
 * tableHead, which keeps it in the language.
 * @param {{ t: (m: import('./i18n.js').Msg) => string }} ctx @param {HTMLElement} tr @param {string} en
 */
export function numberCell(ctx, tr, en) {
  const td = el('td', { 'data-en': en }, tr);
  td.textContent = ctx.t(numbers(en));
  return td;
}
