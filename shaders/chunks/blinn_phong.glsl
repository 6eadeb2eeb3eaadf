// Blinn-Phong for one light: slides "Modelo Blinn-Phong" and "Atenuação por distância".
//   L = kd Id max(0, l.n) + ks Is max(0, n.h)^beta + ka Ia,   h = (l + v) / |l + v|
//   attenuation = 1 / (a + b d + c d^2) on diffuse and specular (Angel's convention).
// N, L, E need not be unit: they are normalised here. Same math and guards as
// src/shading/blinnPhong.js (zero vectors, light on the surface, l = -v, shininess 0).
const float BP_EPS = 1e-6;
const float BP_MIN_DENOM = 1e-4;
const float BP_TINY = 1e-30;

vec3 bpSafeNormalize(vec3 v, vec3 fallback, out float len) {
  len = length(v);
  return len > BP_EPS ? v / len : fallback;
}

// w: the light's w (1 point, 0 directional). att: (a, b, c).
vec3 blinnPhong(vec3 N, vec3 L, vec3 E, float w,
                vec4 ambientProduct, vec4 diffuseProduct, vec4 specularProduct,
                float shininess, vec3 att) {
  float lenE, lenN, dist;
  vec3 e = bpSafeNormalize(E, vec3(0.0, 0.0, 1.0), lenE);
  vec3 n = bpSafeNormalize(N, e, lenN);
  vec3 l = bpSafeNormalize(L, n, dist);

  float NdotL = dot(n, l);
  float Kd = max(NdotL, 0.0);

  vec3 h = l + e;
  float lenH = length(h);
  float NdotH = lenH > BP_EPS ? clamp(dot(n, h) / lenH, 0.0, 1.0) : 0.0;
  // The highlight is cut on the unlit side; pow never sees a zero base.
  float Ks = NdotL > 0.0 ? pow(max(NdotH, BP_TINY), shininess) : 0.0;

  float d = dist > BP_EPS ? dist : 0.0;
  float attenuation = w == 0.0 ? 1.0 : 1.0 / max(att.x + att.y * d + att.z * d * d, BP_MIN_DENOM);

  return ambientProduct.rgb + attenuation * (Kd * diffuseProduct.rgb + Ks * specularProduct.rgb);
}
