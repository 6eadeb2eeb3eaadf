// Fresnel reflectance from index n1 into n2 at incidence cos θi (src/shading/fresnel.js, the
// same formulas): the exact equations for unpolarised light, and Schlick's approximation with
// the transmitted angle when leaving a denser medium; past the critical angle both are 1 (total
// internal reflection).
float fresnelExact(float ci, float n1, float n2) {
  float c = clamp(ci, 0.0, 1.0);
  float s2 = (n1 / n2) * (n1 / n2) * (1.0 - c * c);
  if (s2 >= 1.0) return 1.0;
  float ct = sqrt(1.0 - s2);
  float rs = (n1 * c - n2 * ct) / (n1 * c + n2 * ct);
  float rp = (n2 * c - n1 * ct) / (n2 * c + n1 * ct);
  return 0.5 * (rs * rs + rp * rp);
}

float fresnelSchlick(float ci, float n1, float n2) {
  float r0 = (n1 - n2) / (n1 + n2);
  r0 *= r0;
  float c = clamp(ci, 0.0, 1.0);
  if (n1 > n2) {
    float s2 = (n1 / n2) * (n1 / n2) * (1.0 - c * c);
    if (s2 >= 1.0) return 1.0;
    c = sqrt(1.0 - s2);
  }
  float m = 1.0 - c;
  return r0 + (1.0 - r0) * m * m * m * m * m;  // no pow: pow(0, y) is left undefined by GLSL ES
}
