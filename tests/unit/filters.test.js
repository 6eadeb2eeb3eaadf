/**
 * The JS references of the render-to-texture page: Gaussian weights, blur, Sobel, the rounding
 * models of the targets, and the GPGPU grid's inputs and model.
 */
import { describe, it, expect } from 'vitest';
import {
  gaussianWeights,
  gaussianBlur,
  sobel,
  store8,
  storeHalf,
  maxDifference,
  MAX_RADIUS,
} from '../../src/shading/imageFilters.js';
import { gpgpuInputs, gpgpuReference, GPGPU_TERMS } from '../../src/shading/gpgpu.js';
import { addLight } from '../../src/shading/blinnPhong.js';

const flat = (/** @type {number} */ w, /** @type {number} */ h, /** @type {number} */ v) =>
  new Float64Array(w * h * 4).fill(v);

describe('image filters', () => {
  it('Gaussian weights sum to 1 over −r..r, fall off, and σ is clamped to the shader’s array', () => {
    for (const s of [0.5, 1, 3, 8]) {
      const w = gaussianWeights(s);
      const sum = w.reduce((a, v, k) => a + (k === 0 ? v : 2 * v), 0);
      expect(sum).toBeCloseTo(1, 6);
      for (let k = 1; k < w.length; k++) expect(w[k]).toBeLessThan(w[k - 1]);
    }
    expect(gaussianWeights(100).length - 1).toBeLessThanOrEqual(MAX_RADIUS);
    expect(gaussianWeights(0).length).toBe(gaussianWeights(0.5).length);
  });

  it('a flat image blurs to itself (to float32 weights) and has no edges; a 1 × 1 image too; a unit step is an edge of 1', () => {
    expect(maxDifference(gaussianBlur(flat(7, 5, 0.4), 7, 5, 2), flat(7, 5, 0.4))).toBeLessThan(
      1e-7,
    );
    expect(maxDifference(gaussianBlur(flat(1, 1, 0.7), 1, 1, 8), flat(1, 1, 0.7))).toBeLessThan(
      1e-7,
    );
    const e = sobel(flat(6, 6, 0.3), 6, 6);
    for (let i = 0; i < e.length; i += 4) expect(e[i]).toBe(0);
    // Left half black, right half white: the two columns either side of the step see |∇Y|/4 = 1.
    const step = new Float64Array(8 * 4 * 4);
    for (let y = 0; y < 4; y++)
      for (let x = 4; x < 8; x++) step.fill(1, (y * 8 + x) * 4, (y * 8 + x) * 4 + 4);
    const s = sobel(step, 8, 4);
    expect(s[(1 * 8 + 3) * 4]).toBeCloseTo(1, 9);
    expect(s[(1 * 8 + 4) * 4]).toBeCloseTo(1, 9);
    expect(s[(1 * 8 + 0) * 4]).toBe(0);
  });

  it('the rounding models: 8-bit levels clamped, half floats with 11 significant bits', () => {
    expect(store8(-1)).toBe(0);
    expect(store8(2)).toBe(1);
    expect(store8(0.5)).toBe(128 / 255);
    expect(storeHalf(1 / 3)).toBe(0.333251953125); // what a GPU's RGBA16F stores (read back)
    expect(storeHalf(0.1)).toBe(0.0999755859375);
    expect(storeHalf(0)).toBe(0);
    expect(Math.abs(storeHalf(0.7) - 0.7)).toBeLessThanOrEqual(2 ** -12);
  });
});

describe('GPGPU grid', () => {
  it('inputs: unit normals over the whole sphere, 16 lights, shininess 1 to 1024', () => {
    const N = new Float64Array(3);
    const L = new Float64Array(3);
    const betas = new Set();
    let minZ = 1;
    let maxZ = -1;
    for (let j = 0; j < 64; j++)
      for (let i = 0; i < 64; i++) {
        betas.add(gpgpuInputs(i, j, 64, 64, N, L));
        expect(Math.hypot(N[0], N[1], N[2])).toBeCloseTo(1, 12);
        minZ = Math.min(minZ, N[2]);
        maxZ = Math.max(maxZ, N[2]);
      }
    expect(betas.size).toBe(16);
    expect(Math.min(...betas)).toBe(1);
    expect(Math.max(...betas)).toBeCloseTo(1024, 9);
    expect(minZ).toBeLessThan(-0.9);
    expect(maxZ).toBeGreaterThan(0.9);
  });

  it('the reference is the lecture model at each pixel, finite everywhere', () => {
    const ref = gpgpuReference(32, 32);
    expect(ref.every(Number.isFinite)).toBe(true);
    const N = new Float64Array(3);
    const L = new Float64Array(3);
    const beta = gpgpuInputs(13, 21, 32, 32, N, L);
    const rgb = addLight([0, 0, 0], N, L, [0, 0, 1], 0, /** @type {any} */ (GPGPU_TERMS), beta);
    expect(ref[(21 * 32 + 13) * 4]).toBeCloseTo(rgb[0], 12);
    expect(ref[(21 * 32 + 13) * 4 + 2]).toBeCloseTo(rgb[2], 12);
  });
});
