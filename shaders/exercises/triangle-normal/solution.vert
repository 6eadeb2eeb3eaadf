#version 300 es
// Solution: the triangle normal (slide "Normal de um triângulo"), from the corners as stored.
// The exercise sphere (src/exercises/harness.js, exerciseSphere: tessellate of ellipsoid(1, 1, 1))
// stores every triangle counter-clockwise seen from outside, so (p1 - p0) x (p2 - p0) points
// away from the centre (measured: all 120 non-degenerate triangles of segments = 12). The
// slide's (p2 - p0) x (p1 - p0) is the same normal when p0, p1, p2 are verts[0..2] of its tables
// (tInd[0] = 0, 2, 1); with the corners in stored order it points inwards (src/pages/orientation.js,
// src/geometry/normals.js). The 24 pole triangles have two equal corners: zero area, they
// rasterise nothing, and the guard keeps their normal finite anyway (0: ambient only).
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
  vec3 n = normalMatrix * c;
  float len = length(n);
  N = len > 1e-12 ? n / len : vec3(0.0);
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
