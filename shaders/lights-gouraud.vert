// Per-vertex (Gouraud) Blinn-Phong with NUM_LIGHTS lights (a #define: the shader loops over exactly
// the lights in use). Slide "Modelo Blinn-Phong": contributions of all sources are added.
attribute vec4 vPosition;
attribute vec3 vNormal;

varying vec4 fColor;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition[NUM_LIGHTS];
uniform vec4 ambientProduct[NUM_LIGHTS];
uniform vec4 diffuseProduct[NUM_LIGHTS];
uniform vec4 specularProduct[NUM_LIGHTS];
uniform vec3 attenuation[NUM_LIGHTS];
uniform float shininess;

#include <blinn_phong>

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  // n and e do not depend on the light: normalised once.
  vec3 e = bpSafeNormalize(-pos, vec3(0.0, 0.0, 1.0));
  vec3 n = bpSafeNormalize(normalMatrix * vNormal, e);
  vec3 color = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; i++) {
    vec3 L = lightPosition[i].w == 0.0 ? lightPosition[i].xyz : lightPosition[i].xyz - pos;
    color += blinnPhongUnit(n, e, L, lightPosition[i].w, ambientProduct[i], diffuseProduct[i],
                            specularProduct[i], shininess, attenuation[i]);
  }
  fColor = vec4(color, 1.0);
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
