#version 300 es
// Exercise: the triangle normal (slide "Normal de um triângulo"), the fragment shader.
// TODO: light the face with its normal N (already unit, one value for the whole triangle):
//   I = ka Ia + kd Id max(0, l·n),  l = L / |L|,  n = N
// (ambientProduct = ka Ia, diffuseProduct = kd Id). Each triangle then shows one flat colour
// (the light direction still changes a little across a face under a point light).
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;

flat in vec3 N;
in vec3 L;

out vec4 fragColor;

void main()
{
  fragColor = vec4(ambientProduct.rgb, 1.0); // TODO: + the diffuse term
}
