// Per-vertex (Gouraud) Blinn-Phong: the lecture's "Shaders de tonalização por vértice", corrected.
// The colour is computed at each vertex and interpolated (varying fColor).
attribute vec4 vPosition;
attribute vec3 vNormal;

varying vec4 fColor;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;   // inverse transpose of the model-view's upper 3x3
uniform vec4 lightPosition;  // eye coordinates; w = 0: direction towards the light
uniform vec3 attenuation;    // a, b, c
uniform float shininess;

#include <blinn_phong>

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  // Surface to light, and surface to eye (the eye is at the origin).
  vec3 L = lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - pos;
  vec3 E = -pos;
  vec3 N = normalMatrix * vNormal;

  fColor = vec4(blinnPhong(N, L, E, lightPosition.w, ambientProduct, diffuseProduct,
                           specularProduct, shininess, attenuation), 1.0);
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
