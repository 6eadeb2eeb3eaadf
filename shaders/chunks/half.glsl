// Emulated mediump: IEEE binary16 rounding of a highp value, the same algorithm as
// src/shading/half.js. Round to nearest, ties to even; 11 significant bits; subnormals down to
// 2^-24; held at +-65504 past the largest half (a phone may give Inf there). This renderer
// computes mediump in fp32, so a phone's fp16 arithmetic is shown by rounding the results of the
// lighting's steps to half (EMULATE_MEDIUMP in blinn_phong.glsl).
float toHalf(float x) {
  float a = abs(x);
  if (a < 2.9802322e-8) return 0.0 * x;           // under half of the smallest subnormal
  const float MIN_NORMAL = 6.1035156e-5;           // 2^-14
  float step = a < MIN_NORMAL ? 5.9604645e-8 : exp2(floor(log2(a)) - 10.0);
  if (a >= MIN_NORMAL) {
    // log2 may be one off next to a power of two: the exponent from the value itself.
    if (a / step >= 2048.0) step *= 2.0;
    else if (a / step < 1024.0) step *= 0.5;
  }
  float q = a / step;
  float r = floor(q + 0.5);
  if (r - q == 0.5 && mod(r, 2.0) == 1.0) r -= 1.0;  // a tie: to the even neighbour
  return sign(x) * min(r * step, 65504.0);
}
vec3 toHalf(vec3 v) { return vec3(toHalf(v.x), toHalf(v.y), toHalf(v.z)); }
