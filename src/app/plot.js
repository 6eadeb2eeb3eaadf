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
