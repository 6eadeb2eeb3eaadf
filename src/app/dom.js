/** Small DOM helpers. Text goes in through textContent; nothing the user typed becomes HTML. */

/** @param {string} tag @param {Record<string, string>} [attrs] @param {HTMLElement} [parent] */
export function el(tag, attrs = {}, parent) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}
