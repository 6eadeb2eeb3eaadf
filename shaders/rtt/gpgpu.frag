#version 300 es
// GPGPU (slide "Renderizar em textura"): the lecture's Blinn-Phong equation for a grid of
// inputs, one per pixel, into a float target that is read back and compared with the float64
// reference (src/shading/gpgpu.js: the same inputs, the same model as src/shading/blinnPhong.js).
precision highp float;

#include <blinn_phong>

uniform vec2 resolution;  // the grid (multiples of 4)
uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;
uniform vec4 specularProduct;

out vec4 fragColor;

void main()
{
  vec2 block = resolution / 4.0;
  vec2 p = floor(gl_FragCoord.xy);
  vec2 b2 = floor(p / block);
  float b = b2.x + 4.0 * b2.y;
  vec2 uv = (p - b2 * block + 0.5) / block;
  float cz = 1.0 - 2.0 * uv.x;
  float s = sqrt(max(0.0, 1.0 - cz * cz));
  float phi = 6.283185307179586 * uv.y;
  vec3 N = vec3(s * cos(phi), s * sin(phi), cz);
  float a = 6.283185307179586 * b / 16.0;
  vec3 L = vec3(cos(a), sin(a), 0.6);
  float shininess = exp2(10.0 * b / 15.0);
  vec3 c = blinnPhong(N, L, vec3(0.0, 0.0, 1.0), 0.0, ambientProduct, diffuseProduct,
                      specularProduct, shininess, vec3(1.0, 0.0, 0.0));
  fragColor = vec4(c, 1.0);
}
