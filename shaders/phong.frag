// Per-fragment (Phong) shading: Blinn-Phong evaluated at every fragment.
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;
uniform vec4 specularProduct;
uniform float shininess;
uniform vec4 lightPosition;
uniform vec3 attenuation;

varying vec3 N, L, E;

#include <blinn_phong>

void main()
{
  gl_FragColor = vec4(blinnPhong(N, L, E, lightPosition.w, ambientProduct, diffuseProduct,
                                 specularProduct, shininess, attenuation), 1.0);
}
