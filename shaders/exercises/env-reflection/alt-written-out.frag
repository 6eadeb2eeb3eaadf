#version 300 es
// A correct solution written differently: the incident ray I (from the eye to the surface) made
// unit with inversesqrt, the normal by division by its length, and reflect() written out,
// R = I - 2 (N·I) N.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 d = worldPosition - cameraPosition;
  vec3 I = d * inversesqrt(max(dot(d, d), 1e-24));
  float len = length(worldNormal);
  vec3 N = len > 1e-6 ? worldNormal / len : -I;
  vec3 R = I - 2.0 * dot(N, I) * N;
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
