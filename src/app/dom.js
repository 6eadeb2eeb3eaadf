/** Small DOM helpers. Text goes in through textContent; nothing the user typed becomes HTML. */

/** @param {string} tag @param {Record<string, string>} [attrs] @param {HTMLElement} [parent] */
export function el(tag, attrs = {}, parent) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

/**
 * Empty a table and give it a header row, each heading in the page's language.
 * @param {{ bindText: (e: HTMLElement, m: import('./i18n.js').Msg) => void }} ctx
 * @param {HTMLElement} table @param {import('./i18n.js').Msg[]} headings
 */
export function tableHead(ctx, table, headings) {
  table.replaceChildren();
  // A wide table scrolls inside the text column (style.css): reachable by keyboard too.
  table.tabIndex = 0;
  const head = el('tr', {}, table);
  for (const h of headings) ctx.bindText(el('th', {}, head), h);
  return head;
}
