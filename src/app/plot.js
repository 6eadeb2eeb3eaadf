import { numbers } from './i18n.js';

/**
 * The chart library, loaded only by the pages that plot: uPlot and its stylesheet, on first use.
 * Resolves with the uPlot class, or null when the page went away while it loaded (nothing to
 * draw into). A page destroys its charts when it unmounts (their listeners go with them).
 * @param {import('./page.js').PageContext} ctx
 * @returns {Promise<typeof import('uplot')|null>}
 */
export function loadUPlot(ctx) {
  return Promise.all([import('uplot'), import('uplot/dist/uPlot.min.css')]).then(([m]) =>
    ctx.signal.aborted ? null : m.default,
  );
}

/**
 * The page's colours and language on a chart's axes: uPlot draws its axes on the canvas in black
 * by default, which the site's dark background hides (every plot's ticks and labels were
 * unreadable), and writes tick values in the browser's language, not the page's (1,000 for a
 * thousand on a Portuguese page, where it reads as one). Each axis gets the text colour for its
 * values and label, dim lines for its grid and ticks, and values written by `axisNumber` in the
 * page's language, unless it sets its own.
 * @template {Record<string, any>} A
 * @param {{ t: (m: import('./i18n.js').Msg) => string }} ctx
 * @param {A[]} axes
 * @returns {A[]}
 */
export function themedAxes(ctx, axes) {
  const css = getComputedStyle(document.documentElement);
  const fg = css.getPropertyValue('--muted').trim() || '#9aa0a6';
  const values = (/** @type {unknown} */ _u, /** @type {(number|null)[]} */ splits) =>
    splits.map((v) => (v === null ? '' : ctx.t(numbers(axisNumber(v)))));
  return axes.map((a) => ({
    stroke: fg,
    values,
    ...a,
    grid: { stroke: '#2a2e35', width: 1, ...a.grid },
    ticks: { stroke: '#444', width: 1, ...a.ticks },
  }));
}

/**
 * A tick's value, in the English form: below 10⁻² with an exponent (1e-7: the decades of a
 * log axis), otherwise as it is (ticks are round numbers). @param {number} v
 */
export function axisNumber(v) {
  const a = Math.abs(v);
  if (a !== 0 && a < 1e-2) return v.toExponential().replace('e+', 'e');
  return v.toLocaleString('en-US', { maximumFractionDigits: 6 });
}

/**
 * A chart's legend values in the page's language, and blank while the cursor is off the plot:
 * uPlot writes "--" beside every series then, which reads as missing data (every chart opened
 * that way). Whole numbers (counts, N) are written in full, others with 4 significant digits
 * and below 10⁻³ with an exponent, with the decimal comma in Portuguese. A series with a
 * `value` of its own keeps it.
 * @template {Record<string, any>} S
 * @param {{ t: (m: import('./i18n.js').Msg) => string }} ctx
 * @param {S[]} series
 * @returns {S[]}
 */
export function legendValues(ctx, series) {
  const value = (/** @type {unknown} */ _u, /** @type {number|null|undefined} */ v) =>
    v === null || v === undefined || !Number.isFinite(v) ? '' : ctx.t(numbers(legendNumber(v)));
  return series.map((s) => ('value' in s ? s : { ...s, value }));
}

/** A legend's number, in the English form. @param {number} v */
export function legendNumber(v) {
  const a = Math.abs(v);
  if (Number.isInteger(v)) return v.toLocaleString('en-US');
  if (a < 1e-3) return v.toExponential(2);
  return v.toLocaleString('en-US', { maximumSignificantDigits: 4 });
}

/**
 * A chart's text alternative: uPlot draws on a canvas, which a screen reader passes over, so the
 * chart's box becomes an image named by what it plots, in the page's language (renamed on a
 * switch). Its legend goes with it; where the numbers are also in a table, the name says so.
 * @param {{ t: (m: import('./i18n.js').Msg) => string, onLang: (fn: () => void) => void }} ctx
 * @param {HTMLElement} box
 * @param {import('./i18n.js').Msg} name
 */
export function describePlot(ctx, box, name) {
  box.setAttribute('role', 'img');
  const say = () => box.setAttribute('aria-label', ctx.t(name));
  say();
  ctx.onLang(say);
}
