#version 300 es
// Known mistake: the normal used as the lookup direction instead of the reflected ray. The
// picture does not depend on where the eye is: the sphere looks painted with the environment
// (a diffuse, "irradiance"-like lookup), not mirrored.
precision highp float;

uniform samplerCube environment;
uniform vec3 cameraPosition;  // world

in vec3 worldPosition;
in vec3 worldNormal;
out vec4 fragColor;

void main()
{
  vec3 N = normalize(worldNormal);
  fragColor = vec4(texture(environment, N).rgb, 1.0);
}
