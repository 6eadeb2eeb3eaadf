/**
 * Does SwiftShader's post-transform vertex cache keep its entries from one batch of 128 triangles
 * to the next? Two draws with a deliberately heavy vertex shader, both cutting into batches that
 * each walk 64 vertices six times over: in one every batch walks the same 64 vertices, in the
 * other each batch has 64 of its own. A cache cleared per batch costs both draws the same shader
 * runs (16 a batch); a cache that carries over costs the first almost none. The triangles are
 * zero-area (culled at setup), so the difference is vertex shading. See src/geometry/vertexCache.js.
 */
const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('c'));
const gl = /** @type {WebGL2RenderingContext} */ (
  canvas.getContext('webgl2', { antialias: false })
);
const VS = `#version 300 es
in vec4 p;
out vec4 col;
void main() {
  vec4 a = p;
  for (int i = 0; i < 48; i++) a = sin(a * 1.01 + 0.3);
  col = a;
  gl_Position = vec4(0.0, 0.0, 0.5, 1.0);
}`;
const FS = `#version 300 es
precision highp float;
in vec4 col;
out vec4 o;
void main() { o = col; }`;

function shader(/** @type {number} */ type, /** @type {string} */ src) {
  const s = /** @type {WebGLShader} */ (gl.createShader(type));
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(String(gl.getShaderInfoLog(s)));
  return s;
}
const program = /** @type {WebGLProgram} */ (gl.createProgram());
gl.attachShader(program, shader(gl.VERTEX_SHADER, VS));
gl.attachShader(program, shader(gl.FRAGMENT_SHADER, FS));
gl.bindAttribLocation(program, 0, 'p');
gl.linkProgram(program);
gl.useProgram(program);

const VERTICES = 1 << 16;
const TRIANGLES = 128 * 1024;
const positions = new Float32Array(VERTICES * 4).map((_, i) => (i % 7) / 7);
gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
gl.bufferData(gl.ARRAY_BUFFER, positions, gl.STATIC_DRAW);
gl.enableVertexAttribArray(0);
gl.vertexAttribPointer(0, 4, gl.FLOAT, false, 0, 0);

/** An index buffer: entry k of triangle t is index(t, k). */
function indexBuffer(/** @type {(t: number, k: number) => number} */ index) {
  const idx = new Uint16Array(TRIANGLES * 3);
  for (let t = 0; t < TRIANGLES; t++) for (let k = 0; k < 3; k++) idx[t * 3 + k] = index(t, k);
  const b = gl.createBuffer();
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, b);
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, idx, gl.STATIC_DRAW);
  return b;
}
const inBatch = (/** @type {number} */ t, /** @type {number} */ k) => ((t % 128) * 3 + k) % 64;
const same = indexBuffer(inBatch);
const distinct = indexBuffer((t, k) => ((Math.floor(t / 128) * 64) % VERTICES) + inBatch(t, k));

const one = new Uint8Array(4);
function time(/** @type {WebGLBuffer|null} */ buffer) {
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, buffer);
  const t0 = performance.now();
  gl.drawElements(gl.TRIANGLES, TRIANGLES * 3, gl.UNSIGNED_SHORT, 0);
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one); // forces completion
  return performance.now() - t0;
}

/** Median times of the two draws (paired, after two warm-up pairs) and their ratio. */
/** @type {any} */ (window).runCacheProbe = () => {
  const s = [];
  const d = [];
  const ratio = [];
  for (let i = 0; i < 13; i++) {
    const a = time(same);
    const b = time(distinct);
    if (i < 2) continue;
    s.push(a);
    d.push(b);
    ratio.push(a / b);
  }
  const median = (/** @type {number[]} */ x) => [...x].sort((p, q) => p - q)[x.length >> 1];
  return {
    sameVerticesEveryBatchMs: median(s),
    ownVerticesEachBatchMs: median(d),
    sameOverOwn: median(ratio),
  };
};
/** @type {any} */ (window).cacheReady = true;
