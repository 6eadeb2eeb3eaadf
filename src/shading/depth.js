/**
 * Depth-buffer arithmetic (slides "Buffer", "Onde estão estes buffers?"): where an eye distance
 * lands in a [0, 1] depth buffer under a perspective projection, and how far apart two surfaces
 * must be for the buffer to tell them apart. Pure functions of numbers, float64.
 *
 * Conventions: eye distance d > 0 (the eye looks down −z, d = −z_eye), near n and far f with
 * 0 < n < f; window depth w in [0, 1] as glDepthRange(0, 1) gives it. Extremes: d at or below 0
 * has no depth (returns NaN from windowDepth, stated); d = n gives 0 (1 reversed), d = f gives 1
 * (0 reversed); the resolution grows as d², and is infinite for a 0-bit buffer.
 */

/**
 * Window depth of eye distance d: w = f/(f − n) · (1 − n/d). Reversed Z (a 32-bit float buffer
 * with clip control "zero to one" and the depth test GREATER) stores 1 − w instead, where float
 * spacing is finest near 0, that is far away.
 * @param {number} d @param {number} n @param {number} f @param {boolean} [reversed]
 */
export function windowDepth(d, n, f, reversed = false) {
  if (!(d > 0)) return NaN;
  const w = (f / (f - n)) * (1 - n / d);
  return reversed ? (n / (f - n)) * (f / d - 1) : w;
}

/**
 * The eye distance of a window depth (the inverse of windowDepth; "linearised depth").
 * @param {number} w @param {number} n @param {number} f @param {boolean} [reversed]
 */
export function eyeDistance(w, n, f, reversed = false) {
  const x = reversed ? 1 - w : w;
  return (n * f) / (f - x * (f - n));
}

/** |dw/dd| at eye distance d: n f / ((f − n) d²). @param {number} d @param {number} n @param {number} f */
export function depthSlope(d, n, f) {
  return (n * f) / ((f - n) * d * d);
}

/**
 * The spacing of float32 values at x (one unit in the last place; x > 0).
 * @param {number} x
 */
export function ulp32(x) {
  if (!(x > 0)) return 2 ** -149;
  const e = Math.max(-126, Math.floor(Math.log2(x)));
  return 2 ** (e - 23);
}

/**
 * @typedef {'d16'|'d24'|'d24s8'|'d32f'} DepthKind
 */

/**
 * The smallest eye-space separation a depth buffer resolves at distance d: one step of the
 * buffer over the slope of w. Fixed point of b bits: Δz ≈ d²(f − n)/(f n 2^b) (the textbook
 * formula, for b = 24); 32-bit float: the float spacing at the stored value (reversed or not).
 * @param {number} d @param {number} n @param {number} f @param {DepthKind} format
 * @param {boolean} [reversed]  float only
 */
export function depthResolution(d, n, f, format, reversed = false) {
  const step =
    format === 'd32f' ? ulp32(windowDepth(d, n, f, reversed)) : 2 ** -(format === 'd16' ? 16 : 24);
  return step / depthSlope(d, n, f);
}
