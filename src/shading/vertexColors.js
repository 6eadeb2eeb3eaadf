/**
 * Slide "Processo de tonalização": per-vertex shading done by the application. Each vertex's
 * colour is computed here, in float64 with the site's Blinn-Phong reference (blinnPhong.js), and
 * sent to the vertex shader as an attribute, instead of sending the light to the shader and
 * letting it compute the colour. Slide "Vetor normal": with one normal per triangle the three
 * corners' colours are almost the same, and identical for a distant viewer and a distant
 * (directional) light; `triangleSpread` measures how far apart they are.
 * Pure functions over typed arrays, no GL.
 */
import { addLight } from './blinnPhong.js';

const P = new Float64Array(3);
const N = new Float64Array(3);
const L = new Float64Array(3);
const E = new Float64Array(3);
const C = new Float64Array(3);

/**
 * The lit colour of every vertex, as the per-vertex shader computes it (before the framebuffer
 * clamps), into `out` (rgba, alpha 1).
 * @param {Float32Array} positions  object space, xyz per vertex
 * @param {Float32Array} normals  object space
 * @param {ArrayLike<number>} modelView  column-major 4x4
 * @param {ArrayLike<number>} normalMatrix  column-major 3x3
 * @param {import('./blinnPhong.js').LightTerms} terms  eye-space light position, products
 * @param {number} shininess
 * @param {{ localViewer?: boolean, out?: Float32Array }} [opts]  localViewer: the eye vector is
 *   -P at each vertex (false: the distant viewer of classic OpenGL's default, E = (0, 0, 1))
 */
export function vertexColors(
  positions,
  normals,
  modelView,
  normalMatrix,
  terms,
  shininess,
  opts = {},
) {
  const { localViewer = true } = opts;
  const n = positions.length / 3;
  const out = opts.out ?? new Float32Array(n * 4);
  const m = modelView;
  const q = normalMatrix;
  const lp = terms.position;
  const w = lp[3] === 0 ? 0 : 1;
  for (let v = 0; v < n; v++) {
    const x = positions[v * 3];
    const y = positions[v * 3 + 1];
    const z = positions[v * 3 + 2];
    P[0] = m[0] * x + m[4] * y + m[8] * z + m[12];
    P[1] = m[1] * x + m[5] * y + m[9] * z + m[13];
    P[2] = m[2] * x + m[6] * y + m[10] * z + m[14];
    const a = normals[v * 3];
    const b = normals[v * 3 + 1];
    const c = normals[v * 3 + 2];
    N[0] = q[0] * a + q[3] * b + q[6] * c;
    N[1] = q[1] * a + q[4] * b + q[7] * c;
    N[2] = q[2] * a + q[5] * b + q[8] * c;
    for (let k = 0; k < 3; k++) {
      L[k] = w ? lp[k] - P[k] : lp[k];
      E[k] = localViewer ? -P[k] : k === 2 ? 1 : 0;
    }
    C[0] = C[1] = C[2] = 0;
    addLight(C, N, L, E, w, terms, shininess);
    out[v * 4] = C[0];
    out[v * 4 + 1] = C[1];
    out[v * 4 + 2] = C[2];
    out[v * 4 + 3] = 1;
  }
  return out;
}

/**
 * How far apart the colours of each triangle's corners are, as shown (clamped to [0, 1]), in
 * 8-bit levels: the largest over all triangles and channels, and the mean of each triangle's
 * largest. 0 means every triangle is one flat colour.
 * @param {Float32Array} colors  rgba per vertex
 * @param {ArrayLike<number>} indices
 */
export function triangleSpread(colors, indices) {
  let max = 0;
  let sum = 0;
  const nt = Math.floor(indices.length / 3);
  const clamp = (/** @type {number} */ v) => (v > 1 ? 1 : v > 0 ? v : 0);
  for (let t = 0; t < nt; t++) {
    let worst = 0;
    for (let ch = 0; ch < 3; ch++) {
      const a = clamp(colors[indices[t * 3] * 4 + ch]);
      const b = clamp(colors[indices[t * 3 + 1] * 4 + ch]);
      const c = clamp(colors[indices[t * 3 + 2] * 4 + ch]);
      worst = Math.max(worst, Math.max(a, b, c) - Math.min(a, b, c));
    }
    sum += worst;
    if (worst > max) max = worst;
  }
  return { max: max * 255, mean: nt ? (sum / nt) * 255 : 0 };
}
