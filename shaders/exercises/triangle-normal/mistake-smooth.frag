#version 300 es
// Known mistake (with mistake-smooth.vert): the interpolated vertex direction made unit at each
// fragment and lit: a smooth sphere, not the faceted one the face normals give.
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;

in vec3 N;
in vec3 L;

out vec4 fragColor;

void main()
{
  vec3 l = normalize(L);
  float kd = max(dot(l, normalize(N)), 0.0);
  fragColor = vec4((ambientProduct + kd * diffuseProduct).rgb, 1.0);
}
