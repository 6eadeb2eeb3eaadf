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
  vec3 N = normalMatrix * vNormal;
  vec3 color = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; i++) {
    vec3 L = lightPosition[i].w == 0.0 ? lightPosition[i].xyz : lightPosition[i].xyz - pos;
    color += blinnPhong(N, L, -pos, lightPosition[i].w, ambientProduct[i], diffuseProduct[i],
                        specularProduct[i], shininess, attenuation[i]);
  }
  fColor = vec4(color, 1.0);
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
