#version 300 es
// A correct solution written differently: the textbook's eye-space reflection, mended. R is
// computed from the eye-space position and normal (the eye at the origin) and then turned back
// to world coordinates before the lookup: the view matrix is a rotation and a translation, so
// the inverse of its 3 × 3 is its transpose.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

uniform mat4 viewMatrix;

void main()
{
  mat3 rotation = mat3(viewMatrix);
  vec3 p = (viewMatrix * vec4(worldPosition, 1.0)).xyz;
  vec3 n = normalize(rotation * worldNormal);
  vec3 Reye = reflect(normalize(p), n);
  vec3 R = transpose(rotation) * Reye;
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
