/**
 * Image processing on a read-back (slide "Renderizar em textura": "processamento de imagens"), in
 * float64: the references the GPU's passes (shaders/rtt/blur.frag, sobel.frag) are checked
 * against. Images are RGBA, rows bottom-up, values in [0, 1]; edges clamp (the texture's
 * CLAMP_TO_EDGE, texelFetch with clamped indices on the GPU). A `store` function models the
 * intermediate target (rounding to 8 bits, or to half floats), so that the reference rounds where
 * the GPU does.
 *
 * Extremes: σ is clamped to [0.5, 8] (radius ⌈3σ⌉ ≤ 24, the shader's array); a 1 × 1 image
 * blurs to itself; a flat image has no edges (0 everywhere, no NaN).
 */
import { toHalf } from './half.js';

/** The most taps either side the blur shader holds. */
export const MAX_RADIUS = 24;

/**
 * Normalised Gaussian weights w[0..r] (w[0] the centre; the kernel is w[|k|] for k in −r..r).
 * @param {number} sigma @returns {Float32Array}
 */
export function gaussianWeights(sigma) {
  const s = Math.min(8, Math.max(0.5, sigma));
  const r = Math.min(MAX_RADIUS, Math.ceil(3 * s));
  const w = new Float64Array(r + 1);
  let sum = 0;
  for (let k = 0; k <= r; k++) {
    w[k] = Math.exp(-(k * k) / (2 * s * s));
    sum += k === 0 ? w[k] : 2 * w[k];
  }
  const out = new Float32Array(r + 1);
  for (let k = 0; k <= r; k++) out[k] = w[k] / sum;
  return out;
}

/** No rounding (a float32 target is close enough to float64 for these bounds). */
const keep = (/** @type {number} */ v) => v;
/** An RGBA8 target: clamped to [0, 1], rounded to the nearest of 255 levels. */
export const store8 = (/** @type {number} */ v) =>
  Math.round(Math.min(1, Math.max(0, v)) * 255) / 255;

/** Round to the nearest half float, as an RGBA16F target stores it (half.js: ties to even). */
export const storeHalf = toHalf;

/**
 * One pass of the separable blur along x (dx = 1) or y (dy = 1), each result through `store`.
 * @param {ArrayLike<number>} src @param {number} w @param {number} h
 * @param {ArrayLike<number>} weights @param {number} dx @param {number} dy
 * @param {(v: number) => number} store
 */
function blurPass(src, w, h, weights, dx, dy, store = keep) {
  const out = new Float64Array(w * h * 4);
  const r = weights.length - 1;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (let k = -r; k <= r; k++) {
          const sx = Math.min(w - 1, Math.max(0, x + k * dx));
          const sy = Math.min(h - 1, Math.max(0, y + k * dy));
          sum += weights[Math.abs(k)] * src[(sy * w + sx) * 4 + c];
        }
        out[(y * w + x) * 4 + c] = store(sum);
      }
    }
  }
  return out;
}

/**
 * The separable Gaussian: along x into an intermediate target, then along y.
 * @param {ArrayLike<number>} src @param {number} w @param {number} h @param {number} sigma
 * @param {(v: number) => number} [store]
 */
export function gaussianBlur(src, w, h, sigma, store = keep) {
  const weights = gaussianWeights(sigma);
  return blurPass(blurPass(src, w, h, weights, 1, 0, store), w, h, weights, 0, 1, store);
}

/** Rec. 709 luminance weights (the Sobel pass works on luminance). */
const LUMA = Object.freeze([0.2126, 0.7152, 0.0722]);

/**
 * Sobel edges: |∇Y| / 4 of the luminance (1 for a unit step), in rgb, alpha 1, through `store`.
 * @param {ArrayLike<number>} src @param {number} w @param {number} h
 * @param {(v: number) => number} [store]
 */
export function sobel(src, w, h, store = keep) {
  const Y = (/** @type {number} */ x, /** @type {number} */ y) => {
    const o = (Math.min(h - 1, Math.max(0, y)) * w + Math.min(w - 1, Math.max(0, x))) * 4;
    return LUMA[0] * src[o] + LUMA[1] * src[o + 1] + LUMA[2] * src[o + 2];
  };
  const out = new Float64Array(w * h * 4);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const gx =
        Y(x + 1, y - 1) +
        2 * Y(x + 1, y) +
        Y(x + 1, y + 1) -
        (Y(x - 1, y - 1) + 2 * Y(x - 1, y) + Y(x - 1, y + 1));
      const gy =
        Y(x - 1, y + 1) +
        2 * Y(x, y + 1) +
        Y(x + 1, y + 1) -
        (Y(x - 1, y - 1) + 2 * Y(x, y - 1) + Y(x + 1, y - 1));
      const m = store(Math.hypot(gx, gy) / 4);
      const o = (y * w + x) * 4;
      out[o] = out[o + 1] = out[o + 2] = m;
      out[o + 3] = store(1);
    }
  }
  return out;
}

/** The largest |a − b| over all channels. @param {ArrayLike<number>} a @param {ArrayLike<number>} b */
export function maxDifference(a, b) {
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/**
 * The error of 8-bit image `b` against `a` over the colour channels (alpha left out: JPEG has
 * none), in levels: root mean square, maximum, and PSNR in dB (Infinity when identical).
 * @param {ArrayLike<number>} a @param {ArrayLike<number>} b
 */
export function byteError(a, b) {
  let sum = 0;
  let max = 0;
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a[i + c] - b[i + c]);
      sum += d * d;
      if (d > max) max = d;
      n++;
    }
  }
  const rmse = n ? Math.sqrt(sum / n) : 0;
  return { rmse, max, psnr: rmse === 0 ? Infinity : 20 * Math.log10(255 / rmse) };
}
