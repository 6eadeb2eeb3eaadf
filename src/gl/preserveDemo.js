/**
 * Front and back buffers, and preserveDrawingBuffer (slide "Onde estão estes buffers?": the
 * HTML5 canvas has front and back buffers by default, under the window system's control). A
 * small canvas of its own, with its own context: cleared once to a colour, read at once (the
 * back buffer holds it), then read again after the browser has shown a frame. Without
 * preserveDrawingBuffer the back buffer was handed to the compositor and the next one starts
 * cleared; with it, the browser copies and keeps the content. A context's attributes are fixed
 * at creation, so each run makes a new canvas (the previous context is released).
 */

/** @typedef {{ preserve: boolean, first: number[], second: number[], kept: boolean }} PreserveResult */

const COLOR = [230, 128, 26];

/** @param {HTMLElement} container  where the small canvas goes */
export function createPreserveDemo(container) {
  /** @type {HTMLCanvasElement|null} */
  let canvas = null;
  /** @type {WebGL2RenderingContext|null} */
  let gl = null;
  let runs = 0;
  const release = () => {
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    canvas?.remove();
    canvas = null;
    gl = null;
  };
  const read = (/** @type {WebGL2RenderingContext} */ g) => {
    const px = new Uint8Array(4);
    g.readPixels(0, 0, 1, 1, g.RGBA, g.UNSIGNED_BYTE, px);
    return Array.from(px);
  };
  const frameShown = () =>
    new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
  return {
    /**
     * @param {boolean} preserve
     * @returns {Promise<PreserveResult|null>}  null: a newer run took its place
     */
    async run(preserve) {
      const mine = ++runs;
      release();
      const c = document.createElement('canvas');
      c.width = c.height = 32;
      c.className = 'swatch';
      c.setAttribute('aria-hidden', 'true');
      container.appendChild(c);
      const g = c.getContext('webgl2', {
        preserveDrawingBuffer: preserve,
        alpha: false,
        antialias: false,
      });
      if (!g) throw new Error('no second WebGL 2 context for the demonstration');
      canvas = c;
      gl = g;
      g.clearColor(COLOR[0] / 255, COLOR[1] / 255, COLOR[2] / 255, 1);
      g.clear(g.COLOR_BUFFER_BIT);
      const first = read(g);
      await frameShown();
      if (mine !== runs || g.isContextLost()) return null;
      const second = read(g);
      const kept = second[0] === first[0] && second[1] === first[1] && second[2] === first[2];
      return { preserve, first, second, kept };
    },
    dispose() {
      runs++;
      release();
    },
  };
}
