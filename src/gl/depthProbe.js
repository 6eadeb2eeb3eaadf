/**
 * A z-fighting probe: depth precision measured by read-back, not asserted. Two planes facing the
 * eye, δ apart, are drawn with the depth test on, the far one green first, the near one red
 * second; δ resolves when every pixel is red. Across a row the planes tilt through a few depth
 * steps, with a column of vertices at every pixel edge, so many alignments of the plane with the
 * buffer's steps are tried at once (a plane parallel to the screen has one depth, and would pass
 * or fail by where that one value falls).
 *
 * Each row of the target draws its own δ, so one read-back tries many δ at once. The search is
 * in log δ over 2^±SPAN times the guess, for two shares of the pixels together (every pixel, and
 * half of them, which estimates the buffer's step): each pass draws, for each share, the
 * interval's inner points that split it in PARTS, and keeps the part where it crosses; PASSES
 * passes narrow 2·SPAN octaves to 2·SPAN/PARTS^PASSES (10/512 of an octave, 1.4 %). That is a
 * bisection's precision in 3 read-backs; the bisection this replaces made 22, one a step, which
 * on a shared software GPU each waited behind every other page's work (the buffers page, 1056
 * of them, took 55 s in the browser suite). z-fighting need not be monotonic in δ: a pass keeps
 * the part after the last δ that fails, so a δ that resolves by luck below a failing one is not
 * taken.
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

/** The search spans 2^±SPAN times the guess; PASSES passes split it in PARTS each. */
const SPAN = 5;
const PARTS = 8;
const PASSES = 3;
/** Rows a pass draws at most: both shares, each with its inner points and, first, both ends. */
const ROWS = 2 * (PARTS + 1);

const VERTEX = `#version 300 es
in vec4 vPosition;       // x across the row, y -1 or 1: the row's bottom or top edge
in vec2 farDistances;    // the far plane's eye distance at the left and right edges, a row each
uniform mat4 projection;
uniform vec2 nearDistances;
uniform bool near;       // the near plane, the same in every row
uniform float spread;    // tan(fovy / 2): the plane fills the view
uniform float rows;
void main() {
  vec2 distances = near ? nearDistances : farDistances;
  float d = mix(distances.x, distances.y, vPosition.x * 0.5 + 0.5);
  float y = -1.0 + 2.0 * (float(gl_InstanceID) + vPosition.y * 0.5 + 0.5) / rows;
  gl_Position = projection * vec4(vec2(vPosition.x, y) * d * spread, -d, 1.0);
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
  gl.bindAttribLocation(program, 1, 'farDistances');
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
    nearDistances: gl.getUniformLocation(program, 'nearDistances'),
    near: gl.getUniformLocation(program, 'near'),
    spread: gl.getUniformLocation(program, 'spread'),
    rows: gl.getUniformLocation(program, 'rows'),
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
  // The far plane's distances, one pair a row (instance), rewritten each measurement.
  const farBuffer = gl.createBuffer();
  const far = new Float32Array(ROWS * 2);
  gl.bindBuffer(gl.ARRAY_BUFFER, farBuffer);
  gl.bufferData(gl.ARRAY_BUFFER, far.byteLength, gl.DYNAMIC_DRAW);
  gl.enableVertexAttribArray(1);
  gl.vertexAttribPointer(1, 2, gl.FLOAT, false, 0, 0);
  gl.vertexAttribDivisor(1, 1);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  const clip = /** @type {any} */ (gl.getExtension('EXT_clip_control'));
  const pixels = new Uint8Array(width * ROWS * 4);
  /** The exponents (log2 δ) of the rows, and each row's count of pixels the near plane wins. */
  const exponents = new Float64Array(ROWS);
  const wins = new Int32Array(ROWS);
  const projection = new Float32Array(16);
  const fovy = Math.PI / 4;
  /** @type {Map<string, ReturnType<typeof createTarget>>} */
  const targets = new Map();

  /** @param {import('./framebuffers.js').DepthFormat} depth */
  function targetOf(depth) {
    let t = targets.get(depth);
    if (!t) {
      t = createTarget(gl, width, ROWS, { depth });
      targets.set(depth, t);
    }
    return t;
  }

  /**
   * Draw the pair at distance z, row r < count with separation 2^exponents[r]; count in each row
   * the pixels the near plane wins.
   * @param {number} z @param {number} tilt  eye-space span across the row @param {number} count
   */
  function drawRows(z, tilt, count) {
    // The distances as the shader gets them (float32): the separation drawn is f0 − n0, which is
    // 0 below float32's own spacing at z (then nothing resolves, whatever the buffer).
    const n0 = Math.fround(z);
    const n1 = Math.fround(z + tilt);
    for (let r = 0; r < count; r++) {
      const f0 = Math.fround(z + 2 ** exponents[r]);
      far[2 * r] = f0;
      far[2 * r + 1] = Math.fround(f0 + (n1 - n0));
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, farBuffer);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, far, 0, 2 * count);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.uniform1i(loc.near, 0);
    gl.uniform4f(loc.color, 0, 1, 0, 1);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 2 * (width + 1), count);
    gl.uniform1i(loc.near, 1);
    gl.uniform2f(loc.nearDistances, n0, n1);
    gl.uniform4f(loc.color, 1, 0, 0, 1);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 2 * (width + 1), count);
    gl.readPixels(0, 0, width, count, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    for (let r = 0; r < count; r++) {
      let n = 0;
      for (let i = r * width; i < (r + 1) * width; i++) if (pixels[i * 4] > 127) n++;
      wins[r] = n;
    }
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
     *   rows span 2^-5 to 2^5 times it; the tilt spans 4 × guess)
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
      gl.viewport(0, 0, width, ROWS);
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
      gl.uniform1f(loc.rows, ROWS);
      const tilt = 4 * guess;
      // Per share: the interval [lo, hi] in log2 δ, and how many pixels must resolve.
      const shares = [1, 0.5].map((share) => ({
        need: Math.ceil(share * width),
        lo: Math.log2(guess) - SPAN,
        hi: Math.log2(guess) + SPAN,
        bracketed: true,
      }));
      for (let pass = 0; pass < PASSES; pass++) {
        // The first pass also draws both ends (j = 0 and PARTS): whether they bracket the answer.
        const first = pass === 0 ? 0 : 1;
        const last = pass === 0 ? PARTS : PARTS - 1;
        const per = last - first + 1;
        shares.forEach((q, k) => {
          for (let j = first; j <= last; j++)
            exponents[k * per + j - first] = q.lo + ((q.hi - q.lo) * j) / PARTS;
        });
        drawRows(z, tilt, shares.length * per);
        shares.forEach((q, k) => {
          const resolves = (/** @type {number} */ j) => wins[k * per + j - first] >= q.need;
          if (pass === 0) q.bracketed = resolves(PARTS) && !resolves(0);
          // The last part point that fails (lo itself counts as failing, hi as resolving).
          let f = 0;
          for (let j = Math.max(1, first); j <= PARTS - 1; j++) if (!resolves(j)) f = j;
          const step = (q.hi - q.lo) / PARTS;
          q.lo += f * step;
          q.hi = q.lo + step;
        });
      }
      const [all, half] = shares.map((q) => ({
        delta: drawn(z, 2 ** q.hi),
        bracketed: q.bracketed,
      }));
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
      gl.deleteBuffer(farBuffer);
      gl.deleteVertexArray(vao);
    },
  };
}
