/**
 * What this browser's buffers are, read from the context rather than assumed (slides "Buffer",
 * "Onde estão estes buffers?", "Outros Buffers"): the canvas's own buffers (size, bits per
 * channel, depth and stencil bits, bytes), the limits, and which colour formats can be rendered
 * to, filtered and blended here, each found by trying it.
 *
 * Instruments outside the renderer: they set what they use; the caller makes the renderer forget
 * its record after (scene.measure).
 */
import { COLOR_FORMATS, createTarget } from './framebuffers.js';

/**
 * The canvas's buffers as this context has them.
 * @param {WebGL2RenderingContext} gl
 */
export function canvasBuffers(gl) {
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  const attrs = gl.getContextAttributes() ?? {};
  const bits = {
    red: gl.getParameter(gl.RED_BITS),
    green: gl.getParameter(gl.GREEN_BITS),
    blue: gl.getParameter(gl.BLUE_BITS),
    alpha: gl.getParameter(gl.ALPHA_BITS),
    depth: gl.getParameter(gl.DEPTH_BITS),
    stencil: gl.getParameter(gl.STENCIL_BITS),
  };
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const colorBits = bits.red + bits.green + bits.blue + bits.alpha;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return {
    width,
    height,
    bits,
    /** Bytes of one colour buffer (the back buffer; the front one the compositor holds is another). */
    colorBytes: (width * height * colorBits) / 8,
    depthStencilBytes: (width * height * (bits.depth + bits.stencil)) / 8,
    preserveDrawingBuffer: !!attrs.preserveDrawingBuffer,
    antialias: !!attrs.antialias,
    maxRenderbufferSize: gl.getParameter(gl.MAX_RENDERBUFFER_SIZE),
    maxTextureSize: gl.getParameter(gl.MAX_TEXTURE_SIZE),
    renderer: info
      ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL))
      : String(gl.getParameter(gl.RENDERER)),
  };
}

const VERTEX = `#version 300 es
in vec4 vPosition;
out vec2 uv;
void main() { uv = vPosition.xy * 0.5 + 0.5; gl_Position = vec4(vPosition.xy, 0.0, 1.0); }`;
const FRAGMENT = `#version 300 es
precision highp float;
uniform sampler2D image;
uniform vec4 color;
uniform int sampling;
in vec2 uv;
out vec4 fragColor;
void main() { fragColor = sampling == 1 ? texture(image, vec2(0.5, 0.5)) : color; }`;

/**
 * What each capability of a colour format needs in WebGL 2 (null: core). Float targets need
 * EXT_color_buffer_float; RGBA32F filters with OES_texture_float_linear and blends with
 * EXT_float_blend; RGBA16F filters in core and blends once renderable.
 */
const NEEDS = Object.freeze({
  rgba8: { render: null, filter: null, blend: null },
  rgba16f: { render: 'EXT_color_buffer_float', filter: null, blend: 'EXT_color_buffer_float' },
  rgba32f: {
    render: 'EXT_color_buffer_float',
    filter: 'OES_texture_float_linear',
    blend: 'EXT_float_blend',
  },
});

/**
 * @typedef {{ name: string|null, present: boolean }} Needed  an extension (null: none needed)
 * @typedef {{ format: string, renderable: boolean, filterable: boolean, blendable: boolean,
 *   needs: { render: Needed, filter: Needed, blend: Needed }, note: string }} FormatRow
 */

/**
 * Which colour formats this context can render to, filter (bilinear) and blend, each tried with
 * the extension it needs enabled: rendering by framebuffer completeness; filtering by sampling a
 * two-texel texture of the format half-way (0.5 when it filters; an unfilterable float texture
 * is incomplete and samples as black); blending by a draw with blending on (INVALID_OPERATION
 * when the format does not blend) and its value.
 * @param {WebGL2RenderingContext} gl
 * @returns {FormatRow[]}
 */
export function formatSupport(gl) {
  const compile = (/** @type {number} */ type, /** @type {string} */ src) => {
    const s = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(s, src);
    gl.compileShader(s);
    return s;
  };
  const program = /** @type {WebGLProgram} */ (gl.createProgram());
  const vs = compile(gl.VERTEX_SHADER, VERTEX);
  const fs = compile(gl.FRAGMENT_SHADER, FRAGMENT);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.bindAttribLocation(program, 0, 'vPosition');
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  const vao = gl.createVertexArray();
  const buffer = gl.createBuffer();
  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  gl.useProgram(program);
  gl.disable(gl.DEPTH_TEST);
  gl.disable(gl.CULL_FACE);
  gl.disable(gl.STENCIL_TEST);
  gl.colorMask(true, true, true, true);
  const uColor = gl.getUniformLocation(program, 'color');
  const uSampling = gl.getUniformLocation(program, 'sampling');
  const uImage = gl.getUniformLocation(program, 'image');
  gl.uniform1i(uImage, 0);
  gl.activeTexture(gl.TEXTURE0);
  const g = /** @type {any} */ (gl);
  const out = new Float32Array(4);
  const bytes = new Uint8Array(4);
  /** Read one pixel of the bound framebuffer as floats (RGBA8 through bytes). */
  const readOne = (/** @type {boolean} */ floatTarget) => {
    if (floatTarget) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, out);
    else {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
      for (let i = 0; i < 4; i++) out[i] = bytes[i] / 255;
    }
    return out[0];
  };
  while (gl.getError() !== gl.NO_ERROR && !gl.isContextLost());
  /** @type {FormatRow[]} */
  const rows = [];
  for (const [name, f] of Object.entries(COLOR_FORMATS)) {
    const need = NEEDS[/** @type {keyof typeof NEEDS} */ (name)];
    const enable = (/** @type {string|null} */ ext) => ({
      name: ext,
      present: ext ? !!gl.getExtension(ext) : true,
    });
    /** @type {FormatRow} */
    const row = {
      format: name.toUpperCase(),
      renderable: false,
      filterable: false,
      blendable: false,
      needs: {
        render: enable(need.render),
        filter: enable(need.filter),
        blend: enable(need.blend),
      },
      note: '',
    };
    rows.push(row);
    /** @type {ReturnType<typeof createTarget>|null} */
    let target = null;
    try {
      target = createTarget(gl, 1, 1, { color: /** @type {any} */ (name), depth: 'none' });
      row.renderable = true;
    } catch (e) {
      row.note = /** @type {Error} */ (e).message;
    }
    // Filtering: a 2 × 1 texture (0 | 1) of this format sampled half-way, into a readable target.
    const tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    const data =
      name === 'rgba8'
        ? new Uint8Array([0, 0, 0, 255, 255, 255, 255, 255])
        : name === 'rgba16f'
          ? new Uint16Array([0, 0, 0, 0x3c00, 0x3c00, 0x3c00, 0x3c00, 0x3c00])
          : new Float32Array([0, 0, 0, 1, 1, 1, 1, 1]);
    gl.texImage2D(gl.TEXTURE_2D, 0, g[f.internal], 2, 1, 0, gl.RGBA, g[f.type], data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    // (Made after the texture, whose binding it leaves unbound: bound again below.)
    const probe = createTarget(gl, 1, 1, { color: 'rgba8', depth: 'none' });
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.bindFramebuffer(gl.FRAMEBUFFER, probe.fbo);
    gl.viewport(0, 0, 1, 1);
    gl.disable(gl.BLEND);
    gl.uniform1i(uSampling, 1);
    gl.bindVertexArray(vao);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    const sampled = readOne(false);
    row.filterable = Math.abs(sampled - 0.5) < 0.02;
    probe.dispose();
    gl.deleteTexture(tex);
    // Blending: clear to 0.25, add 0.5 with blending on; 0.75 and no error when it blends.
    if (target) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, target.fbo);
      gl.clearColor(0.25, 0.25, 0.25, 0.25);
      gl.clear(gl.COLOR_BUFFER_BIT);
      gl.enable(gl.BLEND);
      gl.blendFunc(gl.ONE, gl.ONE);
      gl.uniform1i(uSampling, 0);
      gl.uniform4f(uColor, 0.5, 0.5, 0.5, 0.5);
      gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
      const err = gl.getError();
      const v = readOne(name !== 'rgba8');
      row.blendable = err === gl.NO_ERROR && Math.abs(v - 0.75) < 0.01;
      gl.disable(gl.BLEND);
      target.dispose();
    }
  }
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindVertexArray(null);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.deleteVertexArray(vao);
  gl.deleteBuffer(buffer);
  gl.deleteProgram(program);
  while (gl.getError() !== gl.NO_ERROR && !gl.isContextLost());
  return rows;
}
