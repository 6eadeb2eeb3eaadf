#version 300 es
// Known mistake: the interpolated normal used as it comes. It is unit at the vertices only;
// inside a triangle it is shorter, and reflect(I, N) = I - 2 (N·I) N assumes |N| = 1: with
// |N| < 1 the ray bends too little, and the reflection slides inside each triangle.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 V = normalize(cameraPosition - worldPosition);
  vec3 R = reflect(-V, worldNormal);
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
