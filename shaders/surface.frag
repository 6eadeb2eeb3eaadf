// Per-fragment Blinn-Phong for the geometry pages, with two optional features:
//   DOUBLE_SIDED  back faces are lit with the normal turned towards the viewer (Klein bottle);
//   TWO_TONE      back faces get their own colour (gl_FrontFacing), to show orientation.
precision highp float;

uniform vec4 ambientProduct;
uniform vec4 diffuseProduct;
uniform vec4 specularProduct;
#ifdef TWO_TONE
uniform vec4 backAmbientProduct;
uniform vec4 backDiffuseProduct;
#endif
uniform float shininess;
uniform vec4 lightPosition;
uniform vec3 attenuation;

varying vec3 N, L, E;

#include <blinn_phong>

void main()
{
  vec3 n = N;
  vec4 ambient = ambientProduct;
  vec4 diffuse = diffuseProduct;
#if defined(DOUBLE_SIDED) || defined(TWO_TONE)
  if (!gl_FrontFacing) {
    n = -n;
#ifdef TWO_TONE
    ambient = backAmbientProduct;
    diffuse = backDiffuseProduct;
#endif
  }
#endif
  gl_FragColor = vec4(blinnPhong(n, L, E, lightPosition.w, ambient, diffuse, specularProduct,
                                 shininess, attenuation), 1.0);
}
