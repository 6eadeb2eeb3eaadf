#version 300 es
// A correct solution written differently: the edges from p1, cross(p2 - p1, p0 - p1) (a cyclic
// turn of the same triangle: the same direction), made unit in model coordinates, before the
// normal matrix (a rotation here: the length stays 1).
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
  vec3 c = cross(p2 - p1, p0 - p1);
  float len2 = dot(c, c);
  N = len2 > 1e-24 ? normalMatrix * (c * inversesqrt(len2)) : vec3(0.0);
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
