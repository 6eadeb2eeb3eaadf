import { numbers } from '../ui/i18n.js';
import { onTheme, theme } from '../ui/theme.js';

/**
 * The chart library, loaded only by the pages that plot: uPlot and its stylesheet, on first use.
 * Resolves with the uPlot class, or null when the page went away while it loaded (nothing to
 * draw into). A page destroys its charts when it unmounts (their listeners go with them).
 * @param {import('../host/page.js').PageContext} ctx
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
 * page's language, unless it sets its own. The colours are the theme's at each draw (functions,
 * read from the stylesheet): a chart drawn again on a change of theme (`themedCharts`) follows it.
 * @template {Record<string, any>} A
 * @param {{ t: (m: import('../ui/i18n.js').Msg) => string }} ctx
 * @param {A[]} axes
 * @returns {A[]}
 */
export function themedAxes(ctx, axes) {
  const values = (/** @type {unknown} */ _u, /** @type {(number|null)[]} */ splits) =>
    splits.map((v) => (v === null ? '' : ctx.t(numbers(axisNumber(v)))));
  return axes.map((a) => ({
    stroke: cssColour('--muted', '#9aa0a6'),
    values,
    ...a,
    grid: { stroke: cssColour('--plot-grid', '#2a2e35'), width: 1, ...a.grid },
    ticks: { stroke: cssColour('--plot-tick', '#444'), width: 1, ...a.ticks },
  }));
}

/** @typedef {{ root: HTMLElement, series: any[], redraw: (paths?: boolean, axes?: boolean) => void }} Chart */
/** The charts drawn so far that may still be on the page (each one drops out once it is not). */
const charts = new Set(/** @type {Chart[]} */ ([]));

/**
 * A stroke that reads `name` from the stylesheet when the chart draws, and enrols the chart to
 * be drawn again when the theme changes. The variable's own text is a light-dark() pair, which a
 * canvas does not take: the colour is the one an element of the page computes for it.
 * @param {string} name @param {string} fallback
 */
function cssColour(name, fallback) {
  return (/** @type {Chart} */ u) => {
    charts.add(u);
    probe ??= Object.assign(document.createElement('span'), { hidden: true });
    if (!probe.isConnected) document.body.appendChild(probe);
    probe.style.color = `var(${name}, ${fallback})`;
    return getComputedStyle(probe).color || fallback;
  };
}
/** The element whose computed colour resolves a variable (never shown). @type {HTMLElement|null} */
let probe = null;

/**
 * Draw every chart on the page again in the theme now in force (axes, series, legend markers);
 * charts no longer on the page are forgotten.
 */
export function themedCharts() {
  for (const u of charts) {
    if (!u.root.isConnected) {
      charts.delete(u);
      continue;
    }
    u.redraw(false);
    const rows = u.root.querySelectorAll('.u-legend .u-series');
    u.series.forEach((s, i) => {
      const marker = /** @type {HTMLElement|null|undefined} */ (
        rows[i]?.querySelector('.u-marker')
      );
      if (!marker || i === 0) return;
      // As uPlot's own legend marker: the line's colour, else the points'; the fill.
      const stroke = s.width ? s.stroke(u, i) : s.points?.width ? s.points.stroke(u, i) : null;
      if (stroke) marker.style.borderColor = stroke;
      const fill = s.fill?.(u, i);
      if (fill) marker.style.background = fill;
    });
  }
}
onTheme(themedCharts);

/**
 * A series colour as the theme draws it: the page's own colour on the dark background; on the
 * light one, darkened (mixed with black) until it stands out from white by at least 3:1 (WCAG's
 * contrast for graphics), so that a pale line (the Pareto front's near-white, a yellow) does not
 * vanish on a projector. Colours other than #rgb/#rrggbb (transparent) are kept.
 * @param {string} colour
 */
export function seriesColour(colour) {
  if (theme() !== 'light') return colour;
  let hit = darkened.get(colour);
  if (hit === undefined) darkened.set(colour, (hit = forLight(colour)));
  return hit;
}
/** @type {Map<string, string>} */
const darkened = new Map();

/** @param {string} colour */
function forLight(colour) {
  const m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(colour);
  if (!m) return colour;
  const hex = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
  const rgb = [0, 2, 4].map((i) => parseInt(hex.slice(i, i + 2), 16));
  const luminance = (/** @type {number[]} */ c) =>
    c
      .map((v) => v / 255)
      .map((v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4))
      .reduce((sum, v, i) => sum + v * [0.2126, 0.7152, 0.0722][i], 0);
  let k = 1;
  let out = rgb;
  while (1.05 / (luminance(out) + 0.05) < 3 && k > 0) {
    k -= 0.05;
    out = rgb.map((v) => Math.round(v * k));
  }
  return `#${out.map((v) => v.toString(16).padStart(2, '0')).join('')}`;
}

/**
 * A series' colours (its line, fill and points) as the theme draws them (`seriesColour`), read
 * at each draw. @template {Record<string, any>} S @param {S} s @returns {S}
 */
function themedSeries(s) {
  const wrap = (/** @type {unknown} */ c) => (typeof c === 'string' ? () => seriesColour(c) : c);
  /** @type {Record<string, any>} */
  const out = { ...s };
  if ('stroke' in s) out.stroke = wrap(s.stroke);
  if ('fill' in s) out.fill = wrap(s.fill);
  if (s.points && typeof s.points === 'object') {
    out.points = { ...s.points };
    if ('stroke' in s.points) out.points.stroke = wrap(s.points.stroke);
    if ('fill' in s.points) out.points.fill = wrap(s.points.fill);
  }
  return /** @type {S} */ (out);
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
 * `value` of its own keeps it. Every chart's series pass here, so their colours are made the
 * theme's here too (`seriesColour`).
 * @template {Record<string, any>} S
 * @param {{ t: (m: import('../ui/i18n.js').Msg) => string }} ctx
 * @param {S[]} series
 * @returns {S[]}
 */
export function legendValues(ctx, series) {
  const value = (/** @type {unknown} */ _u, /** @type {number|null|undefined} */ v) =>
    v === null || v === undefined || !Number.isFinite(v) ? '' : ctx.t(numbers(legendNumber(v)));
  return series.map((s) => themedSeries('value' in s ? s : { ...s, value }));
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
 * @param {{ t: (m: import('../ui/i18n.js').Msg) => string, onLang: (fn: () => void) => void }} ctx
 * @param {HTMLElement} box
 * @param {import('../ui/i18n.js').Msg} name
 */
export function describePlot(ctx, box, name) {
  box.setAttribute('role', 'img');
  const say = () => box.setAttribute('aria-label', ctx.t(name));
  say();
  ctx.onLang(say);
}
