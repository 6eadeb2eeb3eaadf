/**
 * Framebuffer objects (slides "Outros Buffers", "Renderizar em textura"): a colour texture in one
 * of three formats and a depth attachment in one of five, so that a page can render the same
 * scene into RGBA8, RGBA16F or RGBA32F, and read or sample its depth at 16, 24 or 32-bit float.
 */

/**
 * Colour formats: internal format, upload type, bytes per pixel, the extension that makes it
 * renderable (WebGL 2 renders RGBA8 always; the float ones only with EXT_color_buffer_float).
 * @typedef {'rgba8'|'rgba16f'|'rgba32f'} ColorFormat
 */
export const COLOR_FORMATS = Object.freeze({
  rgba8: { internal: 'RGBA8', type: 'UNSIGNED_BYTE', bytes: 4, extension: null },
  rgba16f: {
    internal: 'RGBA16F',
    type: 'HALF_FLOAT',
    bytes: 8,
    extension: 'EXT_color_buffer_float',
  },
  rgba32f: { internal: 'RGBA32F', type: 'FLOAT', bytes: 16, extension: 'EXT_color_buffer_float' },
});

/**
 * Depth attachments: a renderbuffer with stencil (the default, not sampleable), or a depth
 * texture (sampleable: a page can show it) of 16 or 24 bits, or 32-bit float.
 * @typedef {'d24s8'|'d16'|'d24'|'d32f'|'none'} DepthFormat
 */
const DEPTH_FORMATS = Object.freeze({
  d24s8: {
    internal: 'DEPTH24_STENCIL8',
    texture: false,
    type: '',
    stencil: true,
    bytes: 4,
    bits: 24,
  },
  d16: {
    internal: 'DEPTH_COMPONENT16',
    texture: true,
    type: 'UNSIGNED_SHORT',
    stencil: false,
    bytes: 2,
    bits: 16,
  },
  d24: {
    internal: 'DEPTH_COMPONENT24',
    texture: true,
    type: 'UNSIGNED_INT',
    stencil: false,
    bytes: 4,
    bits: 24,
  },
  d32f: {
    internal: 'DEPTH_COMPONENT32F',
    texture: true,
    type: 'FLOAT',
    stencil: false,
    bytes: 4,
    bits: 32,
  },
  none: { internal: '', texture: false, type: '', stencil: false, bytes: 0, bits: 0 },
});

/**
 * @typedef {{ float?: boolean, color?: ColorFormat, depth?: DepthFormat, linear?: boolean }} TargetOptions
 *   float: RGBA32F (the same as color 'rgba32f'); linear: bilinear sampling of the colour
 *   (a float format needs OES_texture_float_linear for it)
 */

/** The colour format an options record asks for. @param {TargetOptions} opts @returns {ColorFormat} */
export function colorFormatOf(opts) {
  return opts.color ?? (opts.float ? 'rgba32f' : 'rgba8');
}

/** Bytes a target of this size and these options takes on the GPU. */
export function targetBytes(
  /** @type {number} */ width,
  /** @type {number} */ height,
  /** @type {TargetOptions} */ opts = {},
) {
  const c = COLOR_FORMATS[colorFormatOf(opts)].bytes;
  const d = DEPTH_FORMATS[opts.depth ?? 'd24s8'].bytes;
  return width * height * (c + d);
}

/**
 * @param {WebGL2RenderingContext} gl
 * @param {number} width
 * @param {number} height
 */
function createFloatTarget(gl, width, height) {
  return createTarget(gl, width, height, { float: true });
}

/**
 * A colour texture and a depth attachment. Throws, with a message naming what is missing, when
 * the format's extension is absent, the size is over the browser's limit or the framebuffer is
 * incomplete (nothing is left allocated then).
 * @param {WebGL2RenderingContext} gl
 * @param {number} width
 * @param {number} height
 * @param {TargetOptions} [opts]
 */
export function createTarget(gl, width, height, opts = {}) {
  const color = colorFormatOf(opts);
  const cf = COLOR_FORMATS[color];
  const depthName = opts.depth ?? 'd24s8';
  const df = DEPTH_FORMATS[depthName];
  if (!cf) throw new Error(`unknown colour format ${color}`);
  if (!df) throw new Error(`unknown depth format ${depthName}`);
  if (cf.extension && !gl.getExtension(cf.extension))
    throw new Error(`${cf.extension} is not available: no ${color.toUpperCase()} render targets`);
  const max = gl.getParameter(gl.MAX_RENDERBUFFER_SIZE);
  if (width > max || height > max || width < 1 || height < 1)
    throw new Error(`a ${width} × ${height} target is outside this browser's limit (1 to ${max})`);
  const g = /** @type {any} */ (gl);
  const texture = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, g[cf.internal], width, height, 0, gl.RGBA, g[cf.type], null);
  const filter = opts.linear ? gl.LINEAR : gl.NEAREST;
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  /** @type {WebGLRenderbuffer|null} */
  let depthBuffer = null;
  /** @type {WebGLTexture|null} */
  let depthTexture = null;
  if (df.texture) {
    depthTexture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, depthTexture);
    gl.texImage2D(
      gl.TEXTURE_2D,
      0,
      g[df.internal],
      width,
      height,
      0,
      gl.DEPTH_COMPONENT,
      g[df.type],
      null,
    );
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  } else if (df.internal) {
    depthBuffer = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depthBuffer);
    gl.renderbufferStorage(gl.RENDERBUFFER, g[df.internal], width, height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  }
  gl.bindTexture(gl.TEXTURE_2D, null);
  const fbo = /** @type {WebGLFramebuffer} */ (gl.createFramebuffer());
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  if (depthTexture)
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depthTexture, 0);
  if (depthBuffer)
    gl.framebufferRenderbuffer(
      gl.FRAMEBUFFER,
      df.stencil ? gl.DEPTH_STENCIL_ATTACHMENT : gl.DEPTH_ATTACHMENT,
      gl.RENDERBUFFER,
      depthBuffer,
    );
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const dispose = () => {
    gl.deleteFramebuffer(fbo);
    gl.deleteTexture(texture);
    if (depthTexture) gl.deleteTexture(depthTexture);
    if (depthBuffer) gl.deleteRenderbuffer(depthBuffer);
  };
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    dispose();
    throw new Error(
      `the ${color.toUpperCase()} + ${depthName} framebuffer is incomplete here (status 0x${status.toString(16)})`,
    );
  }
  return {
    fbo,
    texture,
    width,
    height,
    float: color !== 'rgba8',
    color,
    depth: depthName,
    linear: !!opts.linear,
    /** The depth texture as a sampler input (null: not sampleable). */
    depthView: depthTexture ? { texture: depthTexture } : null,
    stencil: df.stencil,
    bytes: targetBytes(width, height, opts),
    dispose,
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

/**
 * A cube-map render target (a dynamic environment map): an RGBA8 cube texture, bilinear, and
 * one framebuffer a face sharing one depth buffer. Each face is a target of its own
 * (`faces[f]`, GL's order +X, −X, +Y, −Y, +Z, −Z); the whole is sampled as a cube.
 * @param {WebGL2RenderingContext} gl @param {number} size
 */
export function createCubeTarget(gl, size) {
  const max = gl.getParameter(gl.MAX_CUBE_MAP_TEXTURE_SIZE);
  if (size > max || size < 1)
    throw new Error(`a ${size} × ${size} cube map is outside this browser's limit (1 to ${max})`);
  const texture = /** @type {WebGLTexture} */ (gl.createTexture());
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, texture);
  for (let f = 0; f < 6; f++)
    gl.texImage2D(
      gl.TEXTURE_CUBE_MAP_POSITIVE_X + f,
      0,
      gl.RGBA8,
      size,
      size,
      0,
      gl.RGBA,
      gl.UNSIGNED_BYTE,
      null,
    );
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
  gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
  gl.bindTexture(gl.TEXTURE_CUBE_MAP, null);
  const depth = /** @type {WebGLRenderbuffer} */ (gl.createRenderbuffer());
  gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
  gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, size, size);
  gl.bindRenderbuffer(gl.RENDERBUFFER, null);
  /** @type {{ fbo: WebGLFramebuffer, width: number, height: number, color: string, float: boolean }[]} */
  const faces = [];
  for (let f = 0; f < 6; f++) {
    const fbo = /** @type {WebGLFramebuffer} */ (gl.createFramebuffer());
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    gl.framebufferTexture2D(
      gl.FRAMEBUFFER,
      gl.COLOR_ATTACHMENT0,
      gl.TEXTURE_CUBE_MAP_POSITIVE_X + f,
      texture,
      0,
    );
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    faces.push({ fbo, width: size, height: size, color: 'rgba8', float: false });
  }
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const dispose = () => {
    for (const f of faces) gl.deleteFramebuffer(f.fbo);
    gl.deleteTexture(texture);
    gl.deleteRenderbuffer(depth);
  };
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    dispose();
    throw new Error(
      `the cube-map framebuffer is incomplete here (status 0x${status.toString(16)})`,
    );
  }
  return {
    texture,
    cube: true,
    width: size,
    height: size,
    faces,
    bytes: size * size * 6 * 4 + size * size * 4,
    dispose,
  };
}
