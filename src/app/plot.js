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
 * The page's colours on a chart's axes: uPlot draws its axes on the canvas in black by default,
 * which the site's dark background hides (every plot's ticks and labels were unreadable). Each
 * axis gets the text colour for its values and label, and dim lines for its grid and ticks,
 * unless it sets its own.
 * @template {Record<string, any>} A
 * @param {A[]} axes
 * @returns {A[]}
 */
export function themedAxes(axes) {
  const css = getComputedStyle(document.documentElement);
  const fg = css.getPropertyValue('--muted').trim() || '#9aa0a6';
  return axes.map((a) => ({
    stroke: fg,
    ...a,
    grid: { stroke: '#2a2e35', width: 1, ...a.grid },
    ticks: { stroke: '#444', width: 1, ...a.ticks },
  }));
}
