/**
 * WebGL 2 context creation with a clear message where it is missing, and the lost/restored events.
 */

class WebGLUnavailableError extends Error {}

/**
 * @param {HTMLCanvasElement} canvas
 * @param {{ preserveDrawingBuffer?: boolean, antialias?: boolean }} [opts]
 * @returns {WebGL2RenderingContext}
 */
export function createContext(canvas, { preserveDrawingBuffer = false, antialias = false } = {}) {
  const gl = canvas.getContext('webgl2', {
    antialias,
    preserveDrawingBuffer,
    alpha: false,
    premultipliedAlpha: false,
    powerPreference: 'high-performance',
  });
  if (!gl) {
    const hasWebGL1 = !!document.createElement('canvas').getContext('webgl');
    throw new WebGLUnavailableError(
      hasWebGL1
        ? 'This browser has WebGL 1 but not WebGL 2, which these pages need.'
        : 'WebGL is not available in this browser (or it is turned off).',
    );
  }
  return gl;
}

/**
 * @param {HTMLCanvasElement} canvas
 * @param {{ lost: () => void, restored: () => void }} handlers
 */
export function onContextLoss(canvas, { lost, restored }) {
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // allows the restore
    lost();
  });
  canvas.addEventListener('webglcontextrestored', () => restored());
}

/**
 * Names of pending GL errors (empty when none). Used after each frame in capture mode.
 * @param {WebGL2RenderingContext} gl
 */
export function glErrors(gl) {
  const out = [];
  for (let i = 0; i < 8; i++) {
    const e = gl.getError();
    if (e === gl.NO_ERROR || e === gl.CONTEXT_LOST_WEBGL) break;
    out.push('0x' + e.toString(16));
  }
  return out;
}
