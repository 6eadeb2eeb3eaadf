// Blinn-Phong for one light: slides "Modelo Blinn-Phong" and "Atenuação por distância".
//   L = kd Id max(0, l.n) + ks Is max(0, n.h)^beta + ka Ia,   h = (l + v) / |l + v|
//   attenuation = 1 / (a + b d + c d^2) on diffuse and specular (Angel's convention), or with
//   ATTENUATE_AMBIENT on the ambient term too (classic OpenGL's fixed function: the slide leaves
//   it open).
// Same math and guards as src/shading/blinnPhong.js: zero vectors, light on the surface,
// l = -v, shininess 0 (x^0 = 1, pow never sees a zero base), n.h <= 0 (no highlight at any
// shininess above 0), a = b = c = 0 (floored denominator).
// EMULATE_MEDIUMP: each step's result rounded to half (chunks/half.glsl), as a phone computing
// mediump in fp16 would; off, BP_H is nothing.
#ifdef EMULATE_MEDIUMP
#include <half>
#define BP_H(x) toHalf(x)
#else
#define BP_H(x) (x)
#endif
const float BP_EPS = 1e-6;
const float BP_EPS2 = 1e-12;     // BP_EPS squared: lengths are compared squared
const float BP_MIN_DENOM = 1e-4;

// v / |v|, or `fallback` when |v| <= BP_EPS.
vec3 bpSafeNormalize(vec3 v, vec3 fallback) {
  float len2 = dot(v, v);
  return len2 > BP_EPS2 ? v * inversesqrt(len2) : fallback;
}

// One light, given the unit normal n and unit eye vector e (normalise them once for all lights).
// L: surface to light (unnormalised); w: the light's w (1 point, 0 directional); att: (a, b, c).
vec3 blinnPhongUnit(vec3 n, vec3 e, vec3 L, float w,
                    vec4 ambientProduct, vec4 diffuseProduct, vec4 specularProduct,
                    float shininess, vec3 att) {
  float len2 = dot(L, L);
  bool onSurface = len2 <= BP_EPS2;
  vec3 l = BP_H(onSurface ? n : L * inversesqrt(len2));

  float NdotL = BP_H(dot(n, l));
  float Kd = max(NdotL, 0.0);

  vec3 h = BP_H(l + e);
  float h2 = dot(h, h);
  float NdotH = BP_H(h2 > BP_EPS2 ? min(dot(n, h) * inversesqrt(h2), 1.0) : 0.0);
  // max(n.h, 0)^shininess, cut on the unlit side. No highlight where n.h <= 0 at any shininess
  // above 0 (a tiny exponent must not lift max(n.h, tiny)^s to ~1 there); shininess 0 is the
  // limit x^0 = 1 (constant specular), never pow(0, 0), which GLSL leaves undefined.
  float Ks = BP_H(NdotL <= 0.0 ? 0.0
                : shininess == 0.0 ? 1.0
                : NdotH > 0.0 ? pow(NdotH, shininess) : 0.0);

  float attenuation = 1.0;
#ifndef NO_ATTENUATION
  // NO_ATTENUATION: the scene's lights all have a = 1, b = c = 0, where this is exactly 1.
  if (w != 0.0) {
    float d = onSurface ? 0.0 : sqrt(len2);
    attenuation = 1.0 / max(att.x + att.y * d + att.z * d * d, BP_MIN_DENOM);
  }
#endif
#ifdef ATTENUATE_AMBIENT
  return BP_H(attenuation * (ambientProduct.rgb + Kd * diffuseProduct.rgb + Ks * specularProduct.rgb));
#else
  return BP_H(ambientProduct.rgb + attenuation * (Kd * diffuseProduct.rgb + Ks * specularProduct.rgb));
#endif
}

// The full model for one light from unnormalised N, L, E (as the lecture's shaders pass them).
vec3 blinnPhong(vec3 N, vec3 L, vec3 E, float w,
                vec4 ambientProduct, vec4 diffuseProduct, vec4 specularProduct,
                float shininess, vec3 att) {
  vec3 e = BP_H(bpSafeNormalize(BP_H(E), vec3(0.0, 0.0, 1.0)));
  vec3 n = BP_H(bpSafeNormalize(BP_H(N), e));
  return blinnPhongUnit(n, e, L, w, ambientProduct, diffuseProduct, specularProduct, shininess, att);
}
