#version 300 es
// Solution: Lambert and ambient with the face's normal (slide "Normal de um triângulo"):
// I = ka Ia + kd Id max(0, l·n), n the triangle's unit normal, the same over the whole face.
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;

flat in vec3 N;
in vec3 L;

out vec4 fragColor;

void main()
{
  vec3 l = normalize(L);
  float kd = max(dot(l, N), 0.0);
  fragColor = vec4((ambientProduct + kd * diffuseProduct).rgb, 1.0);
}
