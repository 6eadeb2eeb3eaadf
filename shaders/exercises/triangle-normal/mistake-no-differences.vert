#version 300 es
// Known mistake: cross(p1, p2), the corners' positions crossed instead of two edges: that is
// the normal of the plane through the origin, p1 and p2, nearly tangent to the sphere, not the
// triangle's.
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
  vec3 c = cross(p1, p2);
  vec3 n = normalMatrix * c;
  float len = length(n);
  N = len > 1e-12 ? n / len : vec3(0.0);
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
