#version 300 es
// The environment behind everything: the cube map in the direction of each pixel's view ray
// (world space), for the page's views and for each face of the dynamic cube map.
precision highp float;

uniform samplerCube environment;
uniform mat3 cameraRotation;  // eye to world
uniform vec2 spread;          // tan(fovy / 2) · aspect, tan(fovy / 2)

in vec2 ndc;
out vec4 fragColor;

void main()
{
  vec3 d = cameraRotation * vec3(ndc * spread, -1.0);
  fragColor = vec4(texture(environment, d).rgb, 1.0);
}
