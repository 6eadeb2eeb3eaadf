#version 300 es
// A correct solution written differently: the view ray not made unit before reflecting, R made
// unit after. reflect(d, N) = d - 2 (N·d) N is linear in d, so reflect(|d| I, N) = |d| R: the
// same direction (and texture() on a cube map reads only the direction). The normal must be
// unit: the formula is not linear in N.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 d = worldPosition - cameraPosition;
  vec3 N = dot(worldNormal, worldNormal) > 1e-12 ? normalize(worldNormal) : -d;
  vec3 r = reflect(d, N);
  vec3 R = dot(r, r) > 1e-24 ? normalize(r) : N;
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
