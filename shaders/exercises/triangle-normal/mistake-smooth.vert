#version 300 es
// Known mistake: the vertex's own direction from the centre (its position: on the unit sphere,
// the surface's normal there) used instead of the face's normal, and interpolated: the sphere
// looks smooth, not faceted.
precision highp float;

in vec4 vPosition;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform highp sampler2D corners;

out vec3 N;
out vec3 L;

vec3 corner(int k)
{
  return texelFetch(corners, ivec2(3 * (gl_VertexID / 3) + k, 0), 0).xyz;
}

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  N = normalMatrix * vPosition.xyz;
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
