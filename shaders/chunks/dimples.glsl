// The height field of the bump-mapping and orange pages, on the unit sphere (src/shading/
// dimples.js is its float64 twin): h̃(p) = cos(k x) cos(k y) cos(k z), a 3-D field read on the
// surface, so it has no seam and no pole artefact; its gradient is analytic. The sphere's point
// at (u, v): θ = π v from +z, φ = 2π u (geometry/sphere.js, the ellipsoid of surfaces.js).
const float DIMPLE_K = 12.0;

vec3 spherePoint(vec2 t) {
  float theta = 3.141592653589793 * t.y;
  float phi = 6.283185307179586 * t.x;
  return vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
}

float dimples(vec3 p) {
  return cos(DIMPLE_K * p.x) * cos(DIMPLE_K * p.y) * cos(DIMPLE_K * p.z);
}

vec3 dimplesGradient(vec3 p) {
  vec3 c = cos(DIMPLE_K * p);
  vec3 s = sin(DIMPLE_K * p);
  return -DIMPLE_K * vec3(s.x * c.y * c.z, c.x * s.y * c.z, c.x * c.y * s.z);
}
