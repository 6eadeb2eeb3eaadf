/**
 * Split the drawing buffer into a grid of views (same camera, several shadings), their matrices,
 * and their labels.
 */
import { mat4 } from 'gl-matrix';
import { updateMatrices } from '../../shading/frame.js';

/** @typedef {[number, number, number, number]} Rect  x, y (GL, from the bottom), width, height */

/**
 * Views in reading order (left to right, top to bottom), in device pixels.
 * @param {number} width
 * @param {number} height
 * @param {number} cols
 * @param {number} rows
 * @param {Rect[]} [out] reused when given (no allocation per frame)
 * @returns {Rect[]}
 */
function viewports(width, height, cols, rows, out = []) {
  const n = cols * rows;
  for (let i = 0; i < n; i++) {
    const c = i % cols;
    const r = Math.floor(i / cols);
    const x0 = Math.round((c * width) / cols);
    const x1 = Math.round(((c + 1) * width) / cols);
    const y1 = height - Math.round((r * height) / rows);
    const y0 = height - Math.round(((r + 1) * height) / rows);
    const rect = out[i] ?? (out[i] = [0, 0, 0, 0]);
    rect[0] = x0;
    rect[1] = y0;
    rect[2] = x1 - x0;
    rect[3] = y1 - y0;
  }
  out.length = n;
  return out;
}

/**
 * The largest width × height rectangle (that aspect) centred inside `rect`, whole pixels, into
 * `out` (no allocation): a picture letterboxed in its view.
 * @param {Rect} rect @param {number} width @param {number} height @param {Rect} out
 */
export function fitRect(rect, width, height, out) {
  const s = Math.min(rect[2] / width, rect[3] / height);
  out[2] = Math.max(1, Math.round(width * s));
  out[3] = Math.max(1, Math.round(height * s));
  out[0] = rect[0] + ((rect[2] - out[2]) >> 1);
  out[1] = rect[1] + ((rect[3] - out[3]) >> 1);
  return out;
}

/**
 * The matrices of one view: the frame uniforms' model matrix to `model` (identity without one),
 * and the matrices that follow at the rect's aspect. Pure: the viewport itself is the draw
 * item's.
 * @param {ReturnType<typeof import('../../shading/frame.js').createFrameUniforms>} u
 * @param {Rect} rect
 * @param {mat4} [model]
 * @param {number} [near] @param {number} [far]  the clipping planes (frame.js's by default)
 */
export function viewMatrices(u, rect, model, near, far) {
  if (model) mat4.copy(u.model, model);
  else mat4.identity(u.model);
  updateMatrices(u, rect[2] / rect[3], undefined, near, far);
}

/** A label's offset from its view's corner, and the least gap to the next view (CSS px). */
const LABEL_INSET = 4;

/**
 * The views' labels, each at its view's top left and no wider than its view (less the inset on
 * both sides): a long name wraps inside its view (a phone's view is ~120 px wide) instead of
 * running into the next view's label or off the canvas.
 * @param {import('../host/page.js').PageContext} ctx
 * @param {import('../ui/i18n.js').Msg[]} names
 */
function addViewportLabels(ctx, names) {
  const els = names.map((m) => {
    const e = document.createElement('span');
    e.className = 'vlabel';
    // The width given below holds the padding too.
    e.style.boxSizing = 'border-box';
    ctx.stage.appendChild(e);
    ctx.bindText(e, m);
    return e;
  });
  // What the labels were last placed for: they move only when the layout changes.
  const last = new Float64Array(names.length * 4 + 4).fill(NaN);
  return {
    /** @param {Rect[]} rects */
    place(rects) {
      const sx = ctx.canvas.clientWidth / ctx.canvas.width;
      const h = ctx.canvas.height;
      // The canvas's place in the stage (not at its corner when full screen letterboxes it).
      const ox = ctx.canvas.offsetLeft;
      const oy = ctx.canvas.offsetTop;
      let same = last[0] === sx && last[1] === h && last[2] === ox && last[3] === oy;
      for (let i = 0; i < els.length && i < rects.length; i++) {
        const r = rects[i];
        const k = 4 + i * 4;
        same =
          same &&
          last[k] === r[0] &&
          last[k + 1] === r[1] &&
          last[k + 2] === r[2] &&
          last[k + 3] === r[3];
      }
      if (same) return;
      last[0] = sx;
      last[1] = h;
      last[2] = ox;
      last[3] = oy;
      for (let i = 0; i < els.length && i < rects.length; i++) {
        const r = rects[i];
        const k = 4 + i * 4;
        last[k] = r[0];
        last[k + 1] = r[1];
        last[k + 2] = r[2];
        last[k + 3] = r[3];
        els[i].style.left = `${ox + r[0] * sx + LABEL_INSET}px`;
        els[i].style.top = `${oy + (h - r[1] - r[3]) * sx + LABEL_INSET}px`;
        els[i].style.maxWidth = `${Math.max(24, Math.floor(r[2] * sx) - 2 * LABEL_INSET)}px`;
      }
    },
  };
}

/**
 * A grid of labelled views over the canvas: `layout()` (per frame) gives the views' rects for the
 * canvas's current size, `place()` puts the labels on them. The rects are made once.
 * @param {import('../host/page.js').PageContext} ctx
 * @param {number} cols @param {number} rows
 * @param {import('../ui/i18n.js').Msg[]} names  one per view, in reading order
 */
export function createViews(ctx, cols, rows, names) {
  const labels = addViewportLabels(ctx, names);
  /** @type {Rect[]} */
  const rects = [];
  return {
    rects,
    layout() {
      return viewports(ctx.scene.width, ctx.scene.height, cols, rows, rects);
    },
    place() {
      labels.place(rects);
    },
  };
}
