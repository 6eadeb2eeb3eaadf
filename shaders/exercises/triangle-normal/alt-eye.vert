#version 300 es
// A correct solution written differently: the corners taken to eye coordinates first and the
// edges crossed there (the model-view is a rotation and a translation: the cross product of the
// transformed edges is the transformed cross product), normalised by hand.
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
  vec3 e0 = (modelViewMatrix * vec4(p0, 1.0)).xyz;
  vec3 e1 = (modelViewMatrix * vec4(p1, 1.0)).xyz;
  vec3 e2 = (modelViewMatrix * vec4(p2, 1.0)).xyz;
  vec3 c = cross(e1 - e0, e2 - e0);
  float len = sqrt(dot(c, c));
  N = len > 1e-12 ? c / len : vec3(0.0);
  L = lightPosition.xyz - lightPosition.w * pos;
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
