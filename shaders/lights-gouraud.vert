// Per-vertex (Gouraud) Blinn-Phong with NUM_LIGHTS lights (a #define: the shader loops over exactly
// the lights in use). Slide "Modelo Blinn-Phong": contributions of all sources are added.
attribute vec4 vPosition;
attribute vec3 vNormal;

varying vec4 fColor;

uniform mat4 modelViewMatrix;
uniform mat4 modelViewProjectionMatrix;  // projection * model-view, once on the CPU
uniform mat3 normalMatrix;
uniform vec4 lightPosition[NUM_LIGHTS];
uniform vec4 ambientProduct[NUM_LIGHTS];
uniform vec4 diffuseProduct[NUM_LIGHTS];
uniform vec4 specularProduct[NUM_LIGHTS];
uniform vec3 attenuation[NUM_LIGHTS];
uniform float shininess;

#include <blinn_phong>

// L = light - pos for a point light (w = 1), the direction itself for w = 0: no branch.
#define LIGHT(i) color += blinnPhongUnit(n, e, \
    lightPosition[i].xyz - pos * lightPosition[i].w, \
    lightPosition[i].w, ambientProduct[i], diffuseProduct[i], specularProduct[i], shininess, \
    attenuation[i]);

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  // n and e do not depend on the light: normalised once.
  vec3 e = bpSafeNormalize(-pos, vec3(0.0, 0.0, 1.0));
  vec3 n = bpSafeNormalize(normalMatrix * vNormal, e);
  vec3 color = vec3(0.0);
  // One block per light in use, with constant indices (unrolled by the preprocessor).
  LIGHT(0)
#if NUM_LIGHTS > 1
  LIGHT(1)
#endif
#if NUM_LIGHTS > 2
  LIGHT(2)
#endif
#if NUM_LIGHTS > 3
  LIGHT(3)
#endif
  fColor = vec4(color, 1.0);
  gl_Position = modelViewProjectionMatrix * vPosition;
}
