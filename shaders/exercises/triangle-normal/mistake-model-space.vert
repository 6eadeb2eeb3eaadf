#version 300 es
// Known mistake: the normal left in model coordinates (no normalMatrix) while the light is in
// eye coordinates: l·n compares vectors of two frames, and the lighting turns with the camera.
precision highp float;

in vec4 vPosition;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform highp sampler2D corners;

flat out vec3 N;
out vec3 L;

vec3 corner(int k)
{
  return texelFetch(corners, ivec2(3 * (gl_VertexID / 3) + k, 0), 0).xyz;
}

void main()
{
  vec3 p0 = corner(0), p1 = corner(1), p2 = corner(2);
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  vec3 c = cross(p1 - p0, p2 - p0);
  float len = length(c);
  N = len > 1e-12 ? c / len : vec3(0.0);
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
