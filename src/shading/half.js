/**
 * IEEE binary16 ("half", what a phone's GPU often computes `mediump` in) rounding of a number,
 * for emulating mediump where the renderer computes it in fp32 (SwiftShader, llvmpipe): the same
 * algorithm as shaders/chunks/half.glsl. Round to nearest, ties to even; 11 significant bits;
 * subnormals down to 2^-24; magnitudes past the largest half (65504) are held at ±65504 rather
 * than made infinite (a phone may give Inf there; the emulation keeps the picture finite and says
 * so), and NaN stays NaN.
 */
export const HALF_MAX = 65504;
const MIN_NORMAL = 2 ** -14;
const SUB_STEP = 2 ** -24;

/** Nearest integer, ties to even. @param {number} x */
function roundEven(x) {
  const r = Math.round(x);
  return Math.abs(x % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r;
}

/** @param {number} x @returns {number} */
export function toHalf(x) {
  if (!Number.isFinite(x)) return Number.isNaN(x) ? x : Math.sign(x) * HALF_MAX;
  const a = Math.abs(x);
  if (a === 0) return x;
  let step;
  if (a < MIN_NORMAL) step = SUB_STEP;
  else step = 2 ** (Math.floor(Math.log2(a)) - 10);
  // log2 can be one off right at a power of two: fix the exponent from the value itself.
  if (a >= MIN_NORMAL && a / step >= 2048) step *= 2;
  else if (a >= MIN_NORMAL && a / step < 1024) step /= 2;
  const r = roundEven(a / step) * step;
  return Math.sign(x) * Math.min(r, HALF_MAX);
}
