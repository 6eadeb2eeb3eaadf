// Slide "Processo de tonalização", second way: the light's parameters are uniforms and the vertex
// shader computes the colour of its vertex (the site's Blinn-Phong, the same math as the
// application's in the first way). localViewer 0: the distant viewer of classic OpenGL's
// default, E = (0, 0, 1); 1: E = -pos.
attribute vec4 vPosition;
attribute vec3 vNormal;

varying vec4 fColor;

uniform vec4 ambientProduct, diffuseProduct, specularProduct;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;
uniform vec4 lightPosition;
uniform vec3 attenuation;
uniform float shininess;
uniform float localViewer;

#include <blinn_phong>

void main()
{
  vec3 pos = (modelViewMatrix * vPosition).xyz;
  vec3 L = lightPosition.w == 0.0 ? lightPosition.xyz : lightPosition.xyz - pos;
  vec3 E = localViewer > 0.5 ? -pos : vec3(0.0, 0.0, 1.0);
  fColor = vec4(blinnPhong(normalMatrix * vNormal, L, E, lightPosition.w, ambientProduct,
                           diffuseProduct, specularProduct, shininess, attenuation), 1.0);
  gl_Position = projectionMatrix * vec4(pos, 1.0);
}
