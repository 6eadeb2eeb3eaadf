/**
 * Screenshot comparison thresholds, in one place.
 *
 * SwiftShader's output is bit-identical across launches on one machine, so these are tight: a 10%
 * change of one lighting term (ambient, diffuse or specular) must fail, and
 * tests/screens/stability.test.js checks that it does, on each renderer.
 * - pixelThreshold: pixelmatch's per-pixel YIQ threshold (0..1). 0.005 flags a change of about one
 *   8-bit level in luma; pixelmatch's default 0.1 (and the 5% image tolerance once used by a
 *   well-known project) would let real shader changes through.
 * - maxDiffRatio: the share of pixels allowed to differ (rounding at triangle edges across CPUs).
 */
export const THRESHOLDS = Object.freeze({
  pixelThreshold: 0.005,
  maxDiffRatio: 0.0005,
  includeAA: true,
});
