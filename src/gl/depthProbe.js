/**
 * A z-fighting probe: depth precision measured by read-back, not asserted. Two planes facing the
 * eye, δ apart, are drawn into a `width` × 1 target with the depth test on, the far one green
 * first, the near one red second; δ resolves when every pixel is red. Across the row the planes
 * tilt through a few depth steps, with a column of vertices at every pixel edge, so many
 * alignments of the plane with the buffer's steps are tried at once (a plane parallel to the
 * screen has one depth, and would pass or fail by where that one value falls). Bisections in
 * log δ find the smallest δ that resolves at every pixel, and the one that resolves at half of
 * them (which estimates the buffer's step).
 *
 * The planes go through the whole pipeline (float32 vertex math, the projection, the divide,
 * the buffer's rounding): what is measured is this browser's precision, not the formula's.
 * Reversed Z: clip control "zero to one" (EXT_clip_control), a projection that maps near to 1
 * and far to 0, the depth test GREATER and a clear to 0.
 *
 * An instrument of its own, outside the renderer: it sets what it uses and the caller tells the
 * renderer to forget its record after (scene.measure).
 */
import { mat4 } from 'gl-matrix';
import { createTarget } from './framebuffers.js';

/** The bisection searches 2^±SPAN times the guess, in STEPS halvings (2·SPAN/2^STEPS octaves: 2 %). */
const SPAN = 5;
const STEPS = 9;

const VERTEX = `#version 300 es
in vec4 vPosition;
uniform mat4 projection;
uniform vec2 distances;  // eye distance at the left and right edges
uniform float spread;    // tan(fovy / 2): the plane fills the view
void main() {
  float d = mix(distances.x, distances.y, vPosition.x * 0.5 + 0.5);
  gl_Position = projection * vec4(vPosition.xy * d * spread, -d, 1.0);
}`;
const FRAGMENT = `#version 300 es
precision highp float;
uniform vec4 color;
out vec4 fragColor;
void main() { fragColor = color; }`;

/**
 * @param {WebGL2RenderingContext} gl
 */
export function createDepthProbe(gl, width = 256) {
  const compile = (/** @type {number} */ type, /** @type {string} */ src) => {
    const s = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(s, src);
    gl.compileShader(s);
    return s;
  };
  const vs = compile(gl.VERTEX_SHADER, VERTEX);
  const fs = compile(gl.FRAGMENT_SHADER, FRAGMENT);
  const program = /** @type {WebGLProgram} */ (gl.createProgram());
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.bindAttribLocation(program, 0, 'vPosition');
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    const log = gl.getProgramInfoLog(program);
    gl.deleteProgram(program);
    throw new Error(`depth probe: ${log || 'link failed'}`);
  }
  const loc = {
    projection: gl.getUniformLocation(program, 'projection'),
    distances: gl.getUniformLocation(program, 'distances'),
    spread: gl.getUniformLocation(program, 'spread'),
    color: gl.getUniformLocation(program, 'color'),
  };
  const vao = gl.createVertexArray();
  const buffer = gl.createBuffer();
  gl.bindVertexArray(vao);
  gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
  // One column of vertices per pixel edge: each column's depth is computed (rounded) on its own,
  // so the row samples `width` alignments of the plane with the buffer's steps. (With only the
  // two end columns, every pixel would interpolate the same two rounded values.)
  const strip = new Float32Array((width + 1) * 4);
  for (let i = 0; i <= width; i++) {
    const x = -1 + (2 * i) / width;
    strip.set([x, -1, x, 1], i * 4);
  }
  gl.bufferData(gl.ARRAY_BUFFER, strip, gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  const clip = /** @type {any} */ (gl.getExtension('EXT_clip_control'));
  const pixels = new Uint8Array(width * 4);
  const projection = new Float32Array(16);
  const fovy = Math.PI / 4;
  /** @type {Map<string, ReturnType<typeof createTarget>>} */
  const targets = new Map();

  /** @param {import('./framebuffers.js').DepthFormat} depth */
  function targetOf(depth) {
    let t = targets.get(depth);
    if (!t) {
      t = createTarget(gl, width, 1, { depth });
      targets.set(depth, t);
    }
    return t;
  }

  /**
   * Draw the pair at distance z with separation δ; how many pixels the near plane wins.
   * @param {number} z @param {number} delta @param {number} tilt  eye-space span across the row
   */
  function wins(z, delta, tilt) {
    // The distances as the shader gets them (float32): the separation drawn is f0 − n0, which is
    // 0 below float32's own spacing at z (then nothing resolves, whatever the buffer).
    const n0 = Math.fround(z);
    const n1 = Math.fround(z + tilt);
    const f0 = Math.fround(z + delta);
    const f1 = Math.fround(f0 + (n1 - n0));
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.uniform2f(loc.distances, f0, f1);
    gl.uniform4f(loc.color, 0, 1, 0, 1);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 2 * (width + 1));
    gl.uniform2f(loc.distances, n0, n1);
    gl.uniform4f(loc.color, 1, 0, 0, 1);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 2 * (width + 1));
    gl.readPixels(0, 0, width, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let n = 0;
    for (let i = 0; i < width; i++) if (pixels[i * 4] > 127) n++;
    return n;
  }
  /** The separation actually drawn for δ (float32 distances). */
  const drawn = (/** @type {number} */ z, /** @type {number} */ delta) =>
    Math.fround(z + delta) - Math.fround(z);

  return {
    /** Whether reversed Z can be measured here (EXT_clip_control). */
    reversedAvailable: !!clip,
    /**
     * The smallest δ that resolves at eye distance z, for near n and far f, in this depth format.
     * @param {{ z: number, near: number, far: number, depth: import('./framebuffers.js').DepthFormat,
     *   reversed?: boolean, guess: number }} q  guess: the expected order of magnitude (the
     *   bisection searches 2^-5 to 2^5 times it; the tilt spans 4 × guess)
     * @returns {{ delta: number, step: number, bracketed: boolean }}  delta: the smallest δ that
     *   resolves at every pixel (the worst alignment, with the float32 vertex arithmetic's own
     *   rounding on top of the buffer's); step: the buffer's step, estimated as twice the δ that
     *   half the alignments resolve (two planes a step q apart at a uniformly random alignment
     *   collide with probability 1 − δ/q); bracketed false: the answer is outside the search
     */
    measure({ z, near, far, depth, reversed = false, guess }) {
      if (reversed && !clip)
        throw new Error('EXT_clip_control is not available: no reversed Z here');
      const t = targetOf(depth);
      gl.bindFramebuffer(gl.FRAMEBUFFER, t.fbo);
      gl.viewport(0, 0, width, 1);
      gl.useProgram(program);
      gl.bindVertexArray(vao);
      gl.disable(gl.CULL_FACE);
      gl.disable(gl.BLEND);
      gl.disable(gl.STENCIL_TEST);
      gl.enable(gl.DEPTH_TEST);
      gl.depthMask(true);
      gl.colorMask(true, true, true, true);
      gl.clearColor(0, 0, 0, 1);
      if (reversed) {
        // Near to 1, far to 0: z_clip = n/(f − n) · (f + z_eye), w_clip = −z_eye.
        projection.fill(0);
        const s = 1 / Math.tan(fovy / 2);
        projection[0] = s;
        projection[5] = s;
        projection[10] = near / (far - near);
        projection[11] = -1;
        projection[14] = (near * far) / (far - near);
        clip.clipControlEXT(clip.LOWER_LEFT_EXT, clip.ZERO_TO_ONE_EXT);
        gl.depthFunc(gl.GREATER);
        gl.clearDepth(0);
      } else {
        mat4.perspective(/** @type {any} */ (projection), fovy, 1, near, far);
        gl.depthFunc(gl.LESS);
        gl.clearDepth(1);
      }
      gl.uniformMatrix4fv(loc.projection, false, projection);
      gl.uniform1f(loc.spread, Math.tan(fovy / 2));
      const tilt = 4 * guess;
      /** The smallest δ (log2 bisection) at which at least `share` of the pixels resolve. */
      const search = (/** @type {number} */ share) => {
        const need = Math.ceil(share * width);
        let lo = Math.log2(guess) - SPAN;
        let hi = Math.log2(guess) + SPAN;
        const bracketed = wins(z, 2 ** hi, tilt) >= need && wins(z, 2 ** lo, tilt) < need;
        for (let i = 0; i < STEPS; i++) {
          const mid = (lo + hi) / 2;
          if (wins(z, 2 ** mid, tilt) >= need) hi = mid;
          else lo = mid;
        }
        return { delta: drawn(z, 2 ** hi), bracketed };
      };
      const all = search(1);
      const half = search(0.5);
      if (reversed) {
        clip.clipControlEXT(clip.LOWER_LEFT_EXT, clip.NEGATIVE_ONE_TO_ONE_EXT);
        gl.clearDepth(1);
      }
      gl.depthFunc(gl.LESS);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.bindVertexArray(null);
      return {
        delta: all.delta,
        step: 2 * half.delta,
        bracketed: all.bracketed && half.bracketed,
      };
    },
    dispose() {
      for (const t of targets.values()) t.dispose();
      targets.clear();
      gl.deleteProgram(program);
      gl.deleteBuffer(buffer);
      gl.deleteVertexArray(vao);
    },
  };
}
