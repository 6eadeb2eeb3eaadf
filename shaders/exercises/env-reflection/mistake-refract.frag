#version 300 es
// Known mistake: refract in place of reflect (from air into glass, n1/n2 = 1/1.5): the ray goes
// on into the sphere, bent, and the sphere shows the environment behind it, like a glass ball,
// instead of the one in front of it.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 V = normalize(cameraPosition - worldPosition);
  vec3 N = normalize(worldNormal);
  vec3 R = refract(-V, N, 1.0 / 1.5);
  fragColor = vec4(texture(environment, R).rgb, 1.0);
}
