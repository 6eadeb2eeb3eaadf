#version 300 es
// A correct solution written differently (with alt-unflat.vert): the face's normal arrives
// interpolated (the same at the three corners) and not unit; it is made unit here, guarded, and
// the terms are summed in another order.
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;

in vec3 N;
in vec3 L;

out vec4 fragColor;

void main()
{
  float len = length(N);
  vec3 n = len > 1e-12 ? N / len : vec3(0.0);
  vec3 l = L * inversesqrt(dot(L, L));
  vec3 color = diffuseProduct.rgb * max(dot(n, l), 0.0) + ambientProduct.rgb;
  fragColor = vec4(color, 1.0);
}
