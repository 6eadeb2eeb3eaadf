/**
 * Framebuffer objects: an RGBA32F colour target with a depth buffer (render to texture, float
 * buffers: slides "Outros Buffers", "Renderizar em textura").
 */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {number} width
 * @param {number} height
 */
export function createFloatTarget(gl, width, height) {
  if (!gl.getExtension('EXT_color_buffer_float')) {
    throw new Error('EXT_color_buffer_float is not available: no float render targets');
  }
  return createTarget(gl, width, height, { float: true });
}

/**
 * A colour texture (RGBA8, or RGBA32F with `float`) and a depth-stencil buffer.
 * @param {WebGL2RenderingContext} gl
 * @param {number} width
 * @param {number} height
 * @param {{ float?: boolean }} [opts]
 */
export function createTarget(gl, width, height, { float = false } = {}) {
  const texture = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.bindTexture(gl.TEXTURE_2D, texture);
  if (float) gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, null);
  else gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.bindTexture(gl.TEXTURE_2D, null);
  const depth = /** @type {WebGLRenderbuffer} */ (gl.createRenderbuffer());
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH24_STENCIL8, width, height);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  const fbo = /** @type {WebGLFramebuffer} */ (gl.createFramebuffer());
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, depth);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  if (status !== gl.FRAMEBUFFER_COMPLETE)
    throw new Error(`float framebuffer incomplete: 0x${status.toString(16)}`);
  return {
    fbo,
    texture,
    width,
    height,
    float,
    dispose() {
      gl.deleteFramebuffer(fbo);
      gl.deleteTexture(texture);
      gl.deleteRenderbuffer(depth);
    },
  };
}

/**
 * Draw `draw` into a float target of the drawing buffer's size and count the pixels with a
 * non-finite channel (NaN or infinity): an 8-bit canvas would have turned them into black
 * speckles, indistinguishable from black.
 * @param {WebGL2RenderingContext} gl
 * @param {(target: ReturnType<typeof createTarget>) => void} draw  the frame, into `target`
 */
export function countNonFinitePixels(gl, draw) {
  const w = gl.drawingBufferWidth;
  const h = gl.drawingBufferHeight;
  const target = createFloatTarget(gl, w, h);
  try {
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.fbo);
    draw(target);
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.fbo);
    const px = new Float32Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.FLOAT, px);
    let bad = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (!Number.isFinite(px[i] + px[i + 1] + px[i + 2] + px[i + 3])) bad++;
    }
    return bad;
  } finally {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    target.dispose();
  }
}
