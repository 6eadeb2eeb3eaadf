/**
 * GPGPU (slide "Renderizar em textura"): the lecture's Blinn-Phong equation evaluated for a grid
 * of inputs, one per pixel, so that a fragment shader (shaders/rtt/gpgpu.frag) and this float64
 * reference (src/shading/blinnPhong.js's addLight) compute the same thing and can be compared
 * on the read-back. The grid is 4 × 4 blocks; block b has a directional light at angle 2πb/16
 * and shininess 2^(10b/15) (1 to 1024); inside a block the normal covers the whole sphere
 * (cos θ = 1 − 2u, φ = 2πv), back-facing normals included. The eye vector is (0, 0, 1).
 */
import { addLight } from './blinnPhong.js';

/** The fixed light and material products (unclamped sums stay under 1.35). */
export const GPGPU_TERMS = Object.freeze({
  position: [0, 0, 1, 0],
  ambientProduct: [0.05, 0.05, 0.05, 1],
  diffuseProduct: [0.7, 0.5, 0.3, 1],
  specularProduct: [0.6, 0.6, 0.6, 1],
  attenuation: [1, 0, 0],
});

/**
 * The inputs at pixel (i, j) of a w × h grid, into `N` and `L`; returns the shininess.
 * @param {number} i @param {number} j @param {number} w @param {number} h
 * @param {Float64Array|number[]} N @param {Float64Array|number[]} L
 */
export function gpgpuInputs(i, j, w, h, N, L) {
  const bw = w / 4;
  const bh = h / 4;
  const bx = Math.floor(i / bw);
  const by = Math.floor(j / bh);
  const b = bx + 4 * by;
  const u = (i - bx * bw + 0.5) / bw;
  const v = (j - by * bh + 0.5) / bh;
  const cz = 1 - 2 * u;
  const s = Math.sqrt(Math.max(0, 1 - cz * cz));
  const phi = 2 * Math.PI * v;
  N[0] = s * Math.cos(phi);
  N[1] = s * Math.sin(phi);
  N[2] = cz;
  const a = (2 * Math.PI * b) / 16;
  L[0] = Math.cos(a);
  L[1] = Math.sin(a);
  L[2] = 0.6;
  return 2 ** ((10 * b) / 15);
}

/**
 * The whole grid in float64, RGBA (alpha 1), rows bottom-up. @param {number} w @param {number} h
 * (multiples of 4)
 */
export function gpgpuReference(w, h) {
  const out = new Float64Array(w * h * 4);
  const N = new Float64Array(3);
  const L = new Float64Array(3);
  const E = [0, 0, 1];
  const rgb = new Float64Array(3);
  const t = /** @type {any} */ (GPGPU_TERMS);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      const beta = gpgpuInputs(i, j, w, h, N, L);
      rgb[0] = rgb[1] = rgb[2] = 0;
      addLight(rgb, N, L, E, 0, t, beta);
      const o = (j * w + i) * 4;
      out[o] = rgb[0];
      out[o + 1] = rgb[1];
      out[o + 2] = rgb[2];
      out[o + 3] = 1;
    }
  }
  return out;
}
